#include "spinpdr/render/palette.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace spinpdr::render {
namespace {

const std::vector<std::string> kPipelineNames = {"spincal",  "magnetic", "rotvec",    "heuristic",
                                                 "madgwick", "mahony",   "spincal3d", "fused",
                                                 "smoothed", "gridded",  "live",      "truth"};

TEST(Palette, EveryPipelineAlgorithmHasItsOwnStyleAndColour) {
  for (const auto& n : kPipelineNames) EXPECT_EQ(base_algorithm(n), n) << n;
  EXPECT_EQ(styled_algorithms().size(), kPipelineNames.size());
  for (std::size_t i = 0; i < kPipelineNames.size(); ++i)
    for (std::size_t j = i + 1; j < kPipelineNames.size(); ++j) {
      const auto a = algorithm_style(kPipelineNames[i]), b = algorithm_style(kPipelineNames[j]);
      EXPECT_NE(a, b) << kPipelineNames[i] << " " << kPipelineNames[j];
      // Stricter: not even the hue is shared (truth's black is the ground truth's too, told
      // apart by its dashes).
      EXPECT_NE(a.colour, b.colour) << kPipelineNames[i] << " " << kPipelineNames[j];
    }
  // Black solid is the ground truth's alone.
  for (const auto& n : kPipelineNames)
    EXPECT_NE(algorithm_style(n), (SeriesStyle{kTruthColour, LineStyle::solid})) << n;
}

TEST(Palette, FallbacksAreDeterministicAndNeverLookLikeAStyledAlgorithm) {
  const std::vector<std::string> others = {
      "spincal_pf", "spincal_pf_smooth", "fused_pf",          "mystery",     "x",   "",
      "magnetic2",  "rotvec_pf",         "gridded_pf_smooth", "madgwick_v2", "ekf", "ukf"};
  for (const auto& o : others) {
    EXPECT_EQ(algorithm_style(o), algorithm_style(std::string(o))) << o;
    EXPECT_NE(algorithm_style(o).colour, kTruthColour) << o;
    for (const auto& n : kPipelineNames) EXPECT_NE(algorithm_style(o), algorithm_style(n)) << o;
  }
  // The particle filter's tracks keep their algorithm's colour, each with its own pattern.
  EXPECT_EQ(algorithm_style("spincal_pf").colour, algorithm_style("spincal").colour);
  EXPECT_NE(algorithm_style("spincal_pf"), algorithm_style("spincal_pf_smooth"));
  EXPECT_EQ(base_algorithm("spincal3d_pf"), "spincal3d");
  EXPECT_EQ(base_algorithm("magnetic2"), "");
}

TEST(Palette, DrawingOrderIsFixedWhateverTheGivenOrder) {
  const std::vector<std::string> given = {"truth",    "smoothed",   "mystery", "spincal",
                                          "magnetic", "spincal_pf", "madgwick"};
  std::vector<std::string> drawn;
  for (const std::size_t i : drawing_order(given)) drawn.push_back(given[i]);
  EXPECT_EQ(drawn, (std::vector<std::string>{"magnetic", "madgwick", "spincal", "spincal_pf",
                                             "smoothed", "mystery", "truth"}));
  std::vector<std::string> reversed(given.rbegin(), given.rend()), again;
  for (const std::size_t i : drawing_order(reversed)) again.push_back(reversed[i]);
  EXPECT_EQ(again, drawn);
}

}  // namespace
}  // namespace spinpdr::render
