#pragma once
// Whether the magnetic field turns with the gyro while walking, and the warning when it does
// not: the headings that follow the field sample by sample turn wherever it does.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/pdr/fused.h"

namespace spinpdr::pipeline {

/// Below this share of the walk's magnetometer samples turning with the gyro, the field is
/// more often wrong than right about the walk's turns. Not fitted: a majority. Measured as
/// spincal's walk_field_turn_ok_pct (`spinpdr run`, metrics.json): 100 % on the simulated walks
/// without steel (paper_loop150, office_floorplan, start_stop, building_walk), 88 % on
/// indoor_mild, 42 % on indoor_disturbed, 32 % on building_walk_steel, 33-43 % on the six IPIN
/// phone trials (config_ini/real/ipin2023.ini), where spincal closes 61-99 % off.
constexpr double kFieldTurnWarning_pct = 50.0;

/// How many of the walk's magnetometer headings passed fused's turn gate ([fused]
/// turn_window_s, max_turn_mismatch_deg: the field's turn within that of the gyro's).
struct FieldTurnShare {
  std::uint64_t samples = 0;
  double turn_ok_pct = 0.0;
};

/// Counts fused's turn gate over the walk (from walk_start_s on). `fused` is the run's fused
/// estimator when it runs (not owned; its lane feeds it), else null, and `own` one built for
/// the check alone, which add() feeds.
class FieldTurnCheck {
 public:
  FieldTurnCheck(const pdr::FusedHeading* fused, std::unique_ptr<pdr::FusedHeading> own,
                 double walk_start_s);
  /// Every sample of the second pass, before the lanes take it.
  void add(const pdr::BodySample& sample);
  /// nullopt when no magnetometer sample gave a heading while walking.
  std::optional<FieldTurnShare> walk_share() const;

 private:
  struct Counts {
    std::uint64_t samples = 0, turn_ok = 0;
  };
  Counts counts() const;

  const pdr::FusedHeading* fused_;
  std::unique_ptr<pdr::FusedHeading> own_;
  double walk_start_s_;
  std::optional<Counts> at_walk_start_;
};

/// When share.turn_ok_pct is under kFieldTurnWarning_pct: which of the run's algorithms
/// (`follows_field`: those that ran, AlgorithmInfo::follows_field) turn with the field, and
/// whether the particle filter constrains one of them (`filtered`: the algorithms it filters,
/// empty when it is off), with what holds the gyro's turns instead. nullopt when the field
/// turns with the gyro, or no algorithm follows it.
std::optional<std::string> field_turn_warning(const FieldTurnShare& share,
                                              const std::vector<std::string>& follows_field,
                                              const std::vector<std::string>& filtered);

}  // namespace spinpdr::pipeline
