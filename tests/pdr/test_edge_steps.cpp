// Edge steps of walking bouts: the batch bound (bound_edge_steps_m) and its streaming form
// (EdgeStepBounder), which must agree step for step.
#include "spinpdr/pdr/edge_steps.h"

#include <gtest/gtest.h>

#include <random>

#include "spinpdr/pdr/step_length.h"

namespace spinpdr::pdr {
namespace {

// Steps every period_s from t0_s with these lengths.
void add_bout(std::vector<double>& t, std::vector<double>& l, double t0_s, double period_s,
              const std::vector<double>& lengths) {
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    t.push_back(t0_s + period_s * static_cast<double>(i));
    l.push_back(lengths[i]);
  }
}

// Every step through the streaming bounder, sampled at 100 Hz in between as the pipeline
// does, then flushed; lengths by step number, and the most steps it held at once.
std::vector<double> stream(const std::vector<double>& t, const std::vector<double>& l,
                           std::size_t* most_pending = nullptr) {
  EdgeStepBounder b;
  std::vector<double> out(t.size(), -1.0);
  const auto take = [&](const std::vector<EdgeStepBounder::Final>& f) {
    for (const auto& s : f) {
      EXPECT_LT(out[s.index], 0.0) << "step " << s.index << " handed out twice";
      out[s.index] = s.length_m;
    }
  };
  std::size_t most = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0)
      for (double u = t[i - 1] + 0.01; u < t[i]; u += 0.01) take(b.advance(u));
    take(b.add(t[i], l[i]));
    most = std::max(most, b.pending());
  }
  take(b.flush());
  EXPECT_EQ(b.pending(), 0u);
  if (most_pending) *most_pending = most;
  return out;
}

TEST(EdgeSteps, CapsTheFirstAndLastStepOfEachBoutAtTheirNeighboursMedian) {
  std::vector<double> t, l;
  add_bout(t, l, 0.0, 0.6, {1.2, 0.60, 0.64, 0.58, 0.62, 0.66, 0.61, 1.33});
  add_bout(t, l, 10.0, 0.6, {0.9, 0.70, 0.72, 0.68, 0.71, 1.1});
  const auto b = bound_edge_steps_m(t, l);
  ASSERT_EQ(b.size(), l.size());
  EXPECT_DOUBLE_EQ(b[0], 0.60);   // median of 0.60, 0.64, 0.58
  EXPECT_DOUBLE_EQ(b[7], 0.62);   // median of 0.62, 0.66, 0.61
  EXPECT_DOUBLE_EQ(b[8], 0.70);   // median of 0.70, 0.72, 0.68
  EXPECT_DOUBLE_EQ(b[13], 0.71);  // median of 0.72, 0.68, 0.71
  for (std::size_t i : {1, 2, 3, 4, 5, 6, 9, 10, 11, 12}) EXPECT_EQ(b[i], l[i]) << i;
  EXPECT_EQ(stream(t, l), b);
}

TEST(EdgeSteps, OnlyCapsNeverLengthens) {
  std::vector<double> t, l;
  add_bout(t, l, 0.0, 0.5, {0.3, 0.7, 0.7, 0.7, 0.35});  // short edges stay short
  EXPECT_EQ(bound_edge_steps_m(t, l), l);
  EXPECT_EQ(stream(t, l), l);
}

TEST(EdgeSteps, ShortBouts) {
  std::vector<double> t, l;
  add_bout(t, l, 0.0, 0.5, {1.5});             // one step: no neighbours, kept
  add_bout(t, l, 5.0, 0.5, {1.0, 0.6});        // two: each capped at the other
  add_bout(t, l, 10.0, 0.5, {1.0, 0.6, 0.9});  // three: the other edge is one of two
  add_bout(t, l, 20.0, 0.5, {1.4});
  const auto b = bound_edge_steps_m(t, l);
  const std::vector<double> expected = {1.5, 0.6, 0.6, 0.75, 0.6, 0.8, 1.4};
  ASSERT_EQ(b.size(), expected.size());
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], expected[i], 1e-12) << i;
  EXPECT_EQ(stream(t, l), b);
  EXPECT_TRUE(bound_edge_steps_m({}, {}).empty());
  EXPECT_THROW(bound_edge_steps_m({0.0}, {}), std::invalid_argument);
}

TEST(EdgeSteps, TheBoutGapSeparatesBouts) {
  EdgeStepParams p;
  std::vector<double> t, l;
  // 1.9 s apart: one bout of four, so only steps 0 and 3 are edges.
  add_bout(t, l, 0.0, 1.9, {1.0, 0.6, 0.6, 1.0});
  EXPECT_EQ(bound_edge_steps_m(t, l, p), (std::vector<double>{0.6, 0.6, 0.6, 0.6}));
  // 2.1 s apart: four bouts of one step each, all kept.
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 2.1 * static_cast<double>(i);
  EXPECT_EQ(bound_edge_steps_m(t, l, p), l);
  EXPECT_EQ(stream(t, l), l);
}

TEST(EdgeSteps, BothStepModels) {
  // A bout whose first and last step carry the acceleration of starting and stopping: the
  // |a| range is 1.8 times that of the walking steps in between.
  std::vector<StepEvent> events;
  for (int i = 0; i < 10; ++i) {
    const double range = (i == 0 || i == 9) ? 9.0 : 5.0 + 0.1 * (i % 3);
    events.push_back({0.55 * i, 9.8 + 0.6 * range, 9.8 - 0.4 * range});
  }
  for (const StepModel model : {StepModel::linear, StepModel::weinberg}) {
    StepLengthParams params;
    params.model = model;
    params.k = 0.12;
    params.weinberg_k = 0.45;
    std::vector<double> t, raw;
    for (const auto& e : events) {
      t.push_back(e.t_s);
      raw.push_back(step_length_m(params, e));
    }
    const auto b = bound_edge_steps_m(t, raw);
    EXPECT_GT(raw[0], raw[1] * 1.1) << to_string(model);
    EXPECT_DOUBLE_EQ(b[0], edge_cap_m({raw[1], raw[2], raw[3]})) << to_string(model);
    EXPECT_DOUBLE_EQ(b[9], edge_cap_m({raw[6], raw[7], raw[8]})) << to_string(model);
    for (std::size_t i = 1; i < 9; ++i) EXPECT_EQ(b[i], raw[i]) << to_string(model) << " " << i;
    EXPECT_EQ(stream(t, raw), b) << to_string(model);
  }
}

TEST(EdgeSteps, StreamingAgreesWithTheBatchBoundWithBoundedDelay) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.45, 0.8), len(0.4, 1.4);
  std::uniform_int_distribution<int> bout(1, 9);
  std::vector<double> t, l;
  double now = 0.0;
  for (int b = 0; b < 40; ++b) {
    for (int i = bout(rng); i > 0; --i) {
      now += gap(rng);
      t.push_back(now);
      l.push_back(len(rng));
    }
    now += 2.0 + gap(rng);  // standing
  }
  std::size_t most = 0;
  EXPECT_EQ(stream(t, l, &most), bound_edge_steps_m(t, l));
  // A bout's first step waits for three more, and the two after it wait with it.
  EXPECT_LE(most, 3u);
}

}  // namespace
}  // namespace spinpdr::pdr
