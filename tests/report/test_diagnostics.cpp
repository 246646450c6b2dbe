// The run's diagnostics files (the pipeline hook for the report's figures) against the run.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "report_fixture.h"
#include "test_support.h"

namespace spinpdr::report {
namespace {

using test::ReportBatch;

std::vector<std::vector<double>> rows(const std::string& path, char sep = ' ',
                                      bool header = false) {
  std::istringstream in(test::read_bytes(path));
  std::vector<std::vector<double>> out;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    if ((header && first) || line.empty() || line[0] == '#') {
      first = false;
      continue;
    }
    first = false;
    for (char& c : line)
      if (c == sep) c = ' ';
    std::istringstream l(line);
    std::vector<double> r;
    double v;
    while (l >> v) r.push_back(v);
    out.push_back(r);
  }
  return out;
}

TEST(Diagnostics, StepSignalIsWhatTheDetectorSaw) {
  const auto& b = ReportBatch::get();
  const auto m = b.metrics("loop_a");
  const auto d = m["diagnostics"];
  const auto signal = rows(b.out() + "/loop_a/step_signal.txt");
  // The simulated walk has an accelerometer in every sample: the file holds every one from
  // the first ([output] step_signal_walk_s, default 60 s, into the walk), none skipped.
  EXPECT_EQ(d["step_signal_rows"].get<std::size_t>(), signal.size());
  ASSERT_GT(signal.size(), 100u);
  EXPECT_LT(signal.size(), m["samples"].get<std::size_t>());
  const double end_s = m["walk_start_s"].get<double>() + 60.0;
  EXPECT_EQ(signal.front()[0], m["t0_s"].get<double>());
  EXPECT_LE(signal.back()[0], end_s);
  EXPECT_GT(signal.back()[0], end_s - 0.05);  // within a few 100 Hz samples of the end
  for (std::size_t i = 1; i < signal.size(); ++i)
    ASSERT_LT(signal[i][0] - signal[i - 1][0], 0.015) << "a sample missing at row " << i;
  EXPECT_EQ(d["step_threshold"]["method"], "paper");
  std::map<double, double> by_t;
  for (const auto& r : signal) {
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[2], 11.0);  // the paper's fixed threshold
    by_t[r[0]] = r[1];
  }
  // Every detected step's peak is the low-passed |a| at its time, as printed (15 digits).
  const auto steps = rows(b.out() + "/loop_a/steps.csv", ',', true);
  ASSERT_EQ(steps.size(), m["steps"]["detected"].get<std::size_t>());
  std::size_t in_file = 0;
  for (const auto& s : steps) {
    if (s[0] > end_s) continue;
    ++in_file;
    const auto it = by_t.find(s[0]);
    ASSERT_NE(it, by_t.end()) << s[0];
    EXPECT_NEAR(it->second, s[2], 1e-12 * s[2]);
    EXPECT_GT(it->second, 11.0);
  }
  EXPECT_GT(in_file, 50u);  // a minute of walking at about 2 steps/s
}

TEST(Diagnostics, SpinFieldIsWhatTheEllipseWasFittedTo) {
  const auto& b = ReportBatch::get();
  const auto m = b.metrics("loop_a");
  const auto& cal = m["calibration"];
  ASSERT_EQ(cal["status"], "ok");
  const auto field = rows(b.out() + "/loop_a/spin_field.txt");
  EXPECT_EQ(field.size(), cal["points"].get<std::size_t>());
  const double t0 = m["t0_s"].get<double>();
  for (const auto& r : field) {
    EXPECT_GE(r[0] - t0, cal["window_s"][0].get<double>() - 1e-9);
    EXPECT_LE(r[0] - t0, cal["window_s"][1].get<double>() + 1e-9);
  }
  // The points lie on the fitted ellipse (X - X0)^T A (X - X0) = 1 up to the fit's residual:
  // the mean of the quadratic form is 1 within 5 %.
  Eigen::Matrix2d A;
  A << cal["A"][0][0], cal["A"][0][1], cal["A"][1][0], cal["A"][1][1];
  const Eigen::Vector2d c(cal["center"][0].get<double>(), cal["center"][1].get<double>());
  double sum = 0.0;
  for (const auto& r : field) {
    const Eigen::Vector2d x = Eigen::Vector2d(r[1], r[2]) - c;
    sum += x.dot(A * x);
  }
  EXPECT_NEAR(sum / field.size(), 1.0, 0.05);
  // soft_iron = radius A^(1/2) (magcal's definition), recorded for the figure.
  const auto& s = m["diagnostics"]["spin_soft_iron"];
  const Eigen::Matrix2d expected = cal["radius"].get<double>() *
                                   Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(A).operatorSqrt();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(s[i][j].get<double>(), expected(i, j), 1e-6);
}

}  // namespace
}  // namespace spinpdr::report
