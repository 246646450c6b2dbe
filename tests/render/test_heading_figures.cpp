// Algorithm styles across figures.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "pixels.h"
#include "spinpdr/render/figures.h"

namespace spinpdr::render {
namespace {

Rgb colour_of(const std::string& algorithm) {
  return algorithm_style(algorithm).colour;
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
}

}  // namespace
}  // namespace spinpdr::render
