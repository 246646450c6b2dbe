#pragma once
// A real batch for the report tests: the committed paper_loop150 rawlog run twice through
// pipeline::run with config_ini/paper_chest.ini (as runs loop_a and loop_b), and a failed run.
#include <nlohmann/json.hpp>

#include <string>

#include "test_support.h"

namespace spinpdr::test {

class ReportBatch {
 public:
  /// The shared batch (made once per process; about a second).
  static const ReportBatch& get();
  std::string out() const { return dir_.file("out"); }
  /// A copy of the batch's output folder in a fresh folder, for tests that change files.
  std::string copy_to(const TempDir& dir) const;
  nlohmann::ordered_json metrics(const std::string& run) const;

 private:
  ReportBatch();
  TempDir dir_;
};

/// summary.json as the batch runner writes it: loop_a and loop_b ok, "broken" failed.
std::string summary_json();

}  // namespace spinpdr::test
