// Algorithm styles across figures, the unwrapped heading figure and the heading-error figure.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "pixels.h"
#include "spinpdr/render/figures.h"

namespace spinpdr::render {
namespace {

// At 800 x 600 (small()) the plot is x 90..575, y 50..540.
constexpr int kPlotLeft_px = 90, kPlotTop_px = 50, kPlotHeight_px = 490;

Rgb colour_of(const std::string& algorithm) {
  return algorithm_style(algorithm).colour;
}

// The first and last row of colour c in column x inside the plot; (-1, -1) when none.
std::pair<int, int> rows_of(const Image& img, Rgb c, int x) {
  int lo = -1, hi = -1;
  for (int y = kPlotTop_px + 1; y < kPlotTop_px + kPlotHeight_px - 1; ++y)
    if (img.at(x, y) == c) {
      if (lo < 0) lo = y;
      hi = y;
    }
  return {lo, hi};
}

double mid_row(const Image& img, Rgb c, int x) {
  const auto [lo, hi] = rows_of(img, c, x);
  return lo < 0 ? NAN : 0.5 * (lo + hi);
}

// Heading of degrees deg(t) for t in [0, 60) s at 10 Hz, wrapped to (-pi, pi] as files hold it.
template <typename F>
Series series(const std::string& name, F deg) {
  Series s;
  s.name = name;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.1 * i;
    s.t_s.push_back(t);
    s.values.push_back(std::remainder(deg(t) * M_PI / 180.0, 2.0 * M_PI));
  }
  return s;
}

// Where colour c's line begins and ends: the columns of a series' first and last sample,
// whatever the time axis's range; column(t) of the 0..59.9 s of series().
struct Span {
  int first = -1, last = -1;
  int column(double t_s) const {
    return first + static_cast<int>(std::lround((last - first) * t_s / 59.9));
  }
};
Span span_of(const Image& img, Rgb c) {
  Span s;
  for (int x = kPlotLeft_px + 1; x < kPlotEnd_px; ++x)
    if (rows_of(img, c, x).first >= 0) {
      if (s.first < 0) s.first = x;
      s.last = x;
    }
  return s;
}

TEST(AlgorithmStyle, SameColourInFiguresWithOtherSetsOfTracks) {
  MapFigure alone, crowded;
  alone.tracks.push_back({"spincal", square()});
  crowded.tracks.push_back({"magnetic", square(30.0)});
  crowded.tracks.push_back({"rotvec", square(15.0)});
  crowded.tracks.push_back({"spincal", square()});
  const auto o = small();
  for (const MapFigure* f : {&alone, &crowded}) {
    const Image img = render_map(*f, o);
    const auto p = map_projection(*f, o);
    for (double x : {3.0, 4.5, 6.0})
      EXPECT_TRUE(colour_near(img, p.x_px(x), p.y_px(10.0), colour_of("spincal")))
          << f->tracks.size() << " tracks, x " << x;
  }
  HeadingFigure h1, h2;
  h1.headings_rad.push_back(series("spincal", [](double t) { return t; }));
  h2.headings_rad.push_back(series("magnetic", [](double t) { return 90.0 - t; }));
  h2.headings_rad.push_back(series("spincal", [](double t) { return t; }));
  EXPECT_GT(count(render_heading(h1, o), colour_of("spincal"), kPlotEnd_px), 300u);
  EXPECT_GT(count(render_heading(h2, o), colour_of("spincal"), kPlotEnd_px), 300u);
}

TEST(AlgorithmStyle, RenderAlgorithmsChoosesWhatIsDrawn) {
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  f.tracks.push_back({"magnetic", square(15.0)});
  HeadingFigure h;
  h.headings_rad.push_back(series("spincal", [](double t) { return t; }));
  h.headings_rad.push_back(series("magnetic", [](double t) { return 90.0 - t; }));
  auto o = small();
  EXPECT_GT(count(render_map(f, o), colour_of("magnetic"), kPlotEnd_px), 100u);
  EXPECT_GT(count(render_heading(h, o), colour_of("magnetic"), kPlotEnd_px), 100u);
  o.algorithms = {"spincal"};
  EXPECT_EQ(count(render_map(f, o), colour_of("magnetic")), 0u);
  EXPECT_EQ(count(render_heading(h, o), colour_of("magnetic")), 0u);
  EXPECT_GT(count(render_heading(h, o), colour_of("spincal"), kPlotEnd_px), 300u);
}

TEST(AlgorithmStyle, DrawnInTheFixedOrderNotTheGivenOne) {
  // magnetic before spincal whatever the order given: on one track, spincal hides magnetic.
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  f.tracks.push_back({"magnetic", square()});
  HeadingFigure h;
  h.headings_rad.push_back(series("spincal", [](double t) { return t; }));
  h.headings_rad.push_back(series("magnetic", [](double t) { return t; }));
  const auto o = small();
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  for (double x : {3.0, 4.5, 6.0}) {
    EXPECT_TRUE(colour_near(img, p.x_px(x), p.y_px(10.0), colour_of("spincal"))) << x;
    EXPECT_FALSE(colour_near(img, p.x_px(x), p.y_px(10.0), colour_of("magnetic"))) << x;
  }
  EXPECT_EQ(count(render_heading(h, o), colour_of("magnetic"), kPlotEnd_px), 0u);
}

TEST(AlgorithmStyle, GroundTruthBlackOnTopOfAnAlgorithmOnIt) {
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  f.ground_truth = square();
  const auto o = small();
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  for (double x : {3.0, 4.5, 6.0}) {
    EXPECT_TRUE(colour_near(img, p.x_px(x), p.y_px(10.0), kTruthColour)) << x;
    EXPECT_FALSE(colour_near(img, p.x_px(x), p.y_px(10.0), colour_of("spincal"))) << x;
  }
  HeadingFigure h;
  h.headings_rad.push_back(series("spincal", [](double t) { return 2.0 * t; }));
  h.truth_rad = series("truth", [](double t) { return 2.0 * t; });
  const Image heading = render_heading(h, o);
  EXPECT_EQ(count(heading, colour_of("spincal"), kPlotEnd_px), 0u);
  EXPECT_GT(count(heading, colour_of("spincal")), 0u);  // in the legend
}

TEST(HeadingFigure, UnwrappedThroughPlusMinus180OnTheDataRange) {
  // 150 to 210 deg: the file holds it as 150..180, then -180..-150.
  HeadingFigure h;
  h.headings_rad.push_back(series("spincal", [](double t) { return 150.0 + t; }));
  const Image img = render_heading(h, small());
  const Rgb c = colour_of("spincal");
  const Span span = span_of(img, c);
  ASSERT_GT(span.last - span.first, 200);
  // No jump: in every column the line spans a few pixels, never the plot's height.
  int top = 1 << 30, bottom = -1;
  for (int x = span.first; x <= span.last; ++x) {
    const auto [lo, hi] = rows_of(img, c, x);
    EXPECT_GE(lo, 0) << "column " << x;  // and no break
    EXPECT_LT(hi - lo, 20) << "column " << x;
    top = std::min(top, lo);
    bottom = std::max(bottom, hi);
  }
  // The y range is the data's (not a fixed -200..200, where 60 deg would be 15 % of it)...
  EXPECT_GT(bottom - top, 0.6 * kPlotHeight_px);
  // ... and 180 deg is half way between 150 and 210, not at the range's end.
  EXPECT_NEAR(mid_row(img, c, span.column(30.0)),
              0.5 * (mid_row(img, c, span.column(1.0)) + mid_row(img, c, span.column(59.0))), 5.0);
}

TEST(HeadingFigure, SeriesStartNearTheTruthSoThatTenDegreesLookTen) {
  // The truth holds 175 deg, then turns to 115; spincal reads 10 deg more: 185, which its file
  // holds as -175. Drawn from -175 it would be 350 deg below the truth.
  const auto truth = [](double t) { return t < 20.0 ? 175.0 : 175.0 - 1.5 * (t - 20.0); };
  HeadingFigure h;
  h.truth_rad = series("truth", truth);
  h.headings_rad.push_back(series("spincal", [&](double t) { return truth(t) + 10.0; }));
  const Image img = render_heading(h, small());
  const Span span = span_of(img, colour_of("spincal"));
  for (double t : {5.0, 30.0, 55.0}) {
    const int x = span.column(t);
    const double gap = mid_row(img, kTruthColour, x) - mid_row(img, colour_of("spincal"), x);
    EXPECT_GT(gap, 0.0) << t;  // above the truth
    EXPECT_LT(gap, 0.25 * kPlotHeight_px) << t;
  }
  // Without truth, the same against the reference algorithm.
  HeadingFigure r;
  r.reference = "spincal";
  r.headings_rad.push_back(series("spincal", truth));
  r.headings_rad.push_back(series("fused", [&](double t) { return truth(t) + 10.0; }));
  const Image img2 = render_heading(r, small());
  const int x = span_of(img2, colour_of("fused")).column(5.0);
  const double gap = mid_row(img2, colour_of("spincal"), x) - mid_row(img2, colour_of("fused"), x);
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.25 * kPlotHeight_px);
}

TEST(HeadingError, WrappedDifferenceAtTheHeadingsTimes) {
  Series ref{
      "truth",
      {0.0, 1.0, 2.0, 5.0},
      {-179.0 * M_PI / 180.0, 179.0 * M_PI / 180.0, 179.0 * M_PI / 180.0, 179.0 * M_PI / 180.0}};
  Series h{
      "spincal", {-1.0, 0.5, 1.5, 3.0}, {0.0, 178.0 * M_PI / 180.0, -179.0 * M_PI / 180.0, 0.0}};
  const Series e = heading_error(h, ref);
  ASSERT_EQ(e.values.size(), 4u);
  EXPECT_TRUE(std::isnan(e.values[0]));  // before the reference starts
  // At 0.5 s the reference is 180 (half way from -179 to 179 the short way): 178 - 180.
  EXPECT_NEAR(e.values[1] * 180.0 / M_PI, -2.0, 1e-9);
  EXPECT_NEAR(e.values[2] * 180.0 / M_PI, 2.0, 1e-9);  // -179 - 179 wrapped
  EXPECT_TRUE(std::isnan(e.values[3]));                // in a 3 s gap of the reference
  EXPECT_EQ(e.name, "spincal");
}

TEST(HeadingErrorFigure, ErrorsAgainstTheTruthAreFlatLinesAtTheirOffsets) {
  const auto truth = [](double t) { return 160.0 + 1.5 * t; };  // through 180 deg
  HeadingErrorFigure f;
  f.reference_rad = series("truth", truth);
  f.reference_label = "ground truth";
  f.headings_rad.push_back(series("spincal", [&](double t) { return truth(t) + 20.0; }));
  f.headings_rad.push_back(series("fused", [&](double t) { return truth(t) + 5.0; }));
  f.headings_rad.push_back(series("smoothed", [&](double t) { return truth(t) - 10.0; }));
  const Image img = render_heading_error(f, small());
  const Rgb a = colour_of("spincal"), b = colour_of("fused"), c = colour_of("smoothed");
  const Span span = span_of(img, a);
  for (const Rgb colour : {a, b, c}) {
    // Flat: the error, not the heading, which turns by 90 deg.
    EXPECT_NEAR(mid_row(img, colour, span.column(5.0)), mid_row(img, colour, span.column(55.0)),
                2.0);
  }
  const int x = span.column(30.0);
  const double ra = mid_row(img, a, x), rb = mid_row(img, b, x), rc = mid_row(img, c, x);
  ASSERT_TRUE(ra < rb && rb < rc) << ra << " " << rb << " " << rc;
  EXPECT_NEAR((rc - ra) / (rc - rb), 30.0 / 15.0, 0.1);  // +20, +5 and -10 on one linear axis
  // Against an algorithm, its own (zero) line is left out.
  f.reference_rad = f.headings_rad[1];
  f.reference_label = "fused";
  EXPECT_EQ(count(render_heading_error(f, small()), b), 0u);
}

}  // namespace
}  // namespace spinpdr::render
