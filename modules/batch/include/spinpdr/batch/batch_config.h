#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/pipeline/run_config.h"
#include "spinpdr/render/options.h"

namespace spinpdr::batch {

/// A command-line override `section.key=value`, applied to every run.
struct SetOverride {
  std::string section;
  std::string key;
  std::string value;
  std::string text;  ///< as typed, for messages ("--set step_length.k=0.1")
};

/// Parses "section.key=value"; throws config::ConfigError "--set TEXT: expected
/// section.key=value" otherwise.
SetOverride parse_set(const std::string& text);

/// Parses each of `texts` (parse_set) and sets it in `ini`, in order: a single INI's --set
/// options (spinpdr sim, sim_study). Throws parse_set's error for the first malformed one.
void apply_sets(config::Ini& ini, const std::vector<std::string>& texts);

/// One run of a batch: its name (its folder under OUT), its single-run INI, resolved, and
/// what was loaded from that INI, once.
struct RunSpec {
  std::string name;
  config::Ini ini;               ///< defaults < global sections < [run.NAME] < --set; for --dry-run
  pipeline::RunConfig config;    ///< loaded from `ini`, named `name`
  render::RenderOptions render;  ///< its [render]
};

/// A batch INI resolved into runs, in batch order.
struct BatchSpec {
  std::string config_path;  ///< the batch INI as given
  std::vector<RunSpec> runs;
  /// `[batch] skip_missing = true`: a run whose input file does not exist is skipped
  /// (recorded with status "skipped"), not failed. For batches over data that may be absent.
  bool skip_missing = false;
};

/// Reads a batch INI. The sections of the single-run format (pipeline::known_sections()) apply
/// to every run; `[batch] runs = a, b` names runs defined by `[run.a]`, `[run.b]` sections, or
/// `[batch] rawlogs = GLOB` (relative to the INI) makes one run per matching file, sorted by
/// path, named after the file's stem (a `[run.STEM]` section may then override that run). In a
/// `[run.NAME]` section every key is `section.key = value`. An INI without [batch] is a batch
/// of one run named by RunConfig (the rawlog's stem). `sets` override every run.
/// `[batch] skip_missing = true|false` (default false) sets BatchSpec::skip_missing.
///
/// Every run's RunConfig and RenderOptions are loaded here, so that a typo anywhere fails
/// before anything runs:
/// unknown sections and keys, malformed values, duplicate run names, a [run.NAME] no run uses
/// and a glob matching nothing throw config::ConfigError "file:line: ..." with the nearest name.
BatchSpec load_batch(const std::string& path, const std::vector<SetOverride>& sets = {});

/// The input file a run reads (`input.source` when given, else `input.rawlog`) when it does
/// not exist: "input.source PATH does not exist" (PATH lexically normalised); empty when it
/// exists.
std::string missing_input(const pipeline::RunConfig& cfg);

/// `section.key = value  ; origin` for every key a run sets, in section order, for --dry-run.
/// Keys it does not set keep the defaults documented in config_ini/demo.ini.
std::string describe_run(const RunSpec& spec);

/// Which runs a shard runs: those whose batch index i has i mod count == index.
struct Shard {
  int index = 0;
  int count = 1;
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "K/N" with 0 <= K < N; throws config::ConfigError "--shard TEXT: ...".
Shard parse_shard(const std::string& text);

/// The batch indices of the runs `shard` selects out of `n_runs` (all of them without one).
std::vector<std::size_t> shard_indices(std::size_t n_runs, const std::optional<Shard>& shard);

}  // namespace spinpdr::batch
