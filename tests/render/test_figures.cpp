#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cmath>

#include "pixels.h"
#include "spinpdr/render/figures.h"
#include "test_support.h"

namespace spinpdr::render {
namespace {

TEST(MapFigure, TrackColourAtProjectedPointsBackgroundElsewhere) {
  MapFigure f;
  f.title = "square";
  f.tracks.push_back({"spincal", square()});
  const auto o = small();
  const Image img = render_map(f, o);
  ASSERT_EQ(img.width_px, 800);
  ASSERT_EQ(img.height_px, 600);
  const auto p = map_projection(f, o);
  // Mid-edge points, away from the start circle and the end square.
  int hits = 0, tried = 0;
  for (const auto& pose : f.tracks[0].track) {
    const double x = pose.pose.x(), y = pose.pose.y();
    const bool near_corner = std::hypot(x, y) < 2.0 || std::hypot(x - 10, y) < 1.0 ||
                             std::hypot(x - 10, y - 10) < 1.0 || std::hypot(x, y - 10) < 1.0;
    if (near_corner) continue;
    ++tried;
    hits += colour_near(img, p.x_px(x), p.y_px(y), algorithm_style("spincal").colour);
  }
  EXPECT_EQ(hits, tried);
  EXPECT_GT(tried, 50);
  // Inside the square, off the grid lines (which sit on whole multiples of the tick
  // spacing) and 2 m from the track: white background.
  for (const auto& [x, y] : {std::pair{3.3, 6.7}, {6.7, 3.3}, {7.7, 7.7}})
    EXPECT_EQ(img.at(static_cast<int>(p.x_px(x)), static_cast<int>(p.y_px(y))),
              (Rgb{255, 255, 255}))
        << x << ", " << y;
}

TEST(MapFigure, GroundTruthBlackAndSecondTrackInItsOwnColour) {
  MapFigure f;
  f.ground_truth = square();
  f.tracks.push_back({"spincal", square(30.0)});
  f.tracks.push_back({"fused", square(15.0)});
  const Rgb spincal = algorithm_style("spincal").colour, fused = algorithm_style("fused").colour;
  const auto o = small();
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  // Points on the top edges (y = 10), between the corners.
  for (double x : {3.0, 4.5, 6.0}) {
    EXPECT_TRUE(colour_near(img, p.x_px(x), p.y_px(10.0), Rgb{0, 0, 0})) << x;
    EXPECT_TRUE(colour_near(img, p.x_px(x + 30.0), p.y_px(10.0), spincal)) << x;
    EXPECT_TRUE(colour_near(img, p.x_px(x + 15.0), p.y_px(10.0), fused)) << x;
    EXPECT_FALSE(colour_near(img, p.x_px(x + 15.0), p.y_px(10.0), spincal)) << x;
  }
  EXPECT_NE(spincal, fused);
}

TEST(MapFigure, OccupancyGridUnderTheTrack) {
  // Free space with a wall (occupied) along x = 5 m, y 2..8 m.
  mrpt::maps::COccupancyGridMap2D grid(-5.0f, 15.0f, -5.0f, 15.0f, 0.1f);
  grid.fill(1.0f);
  for (double y = 2.0; y <= 8.0; y += 0.05)
    for (double x = 4.8; x <= 5.2; x += 0.05) grid.setPos(x, y, 0.0f);
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  f.map = &grid;
  const auto o = small();
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  EXPECT_EQ(img.at(static_cast<int>(p.x_px(5.0)), static_cast<int>(p.y_px(5.0))), (Rgb{0, 0, 0}));
  EXPECT_EQ(img.at(static_cast<int>(p.x_px(2.3)), static_cast<int>(p.y_px(6.7))),
            (Rgb{255, 255, 255}));
  EXPECT_TRUE(colour_near(img, p.x_px(5.0), p.y_px(10.0), algorithm_style("spincal").colour));
}

TEST(MapFigure, WaypointErrorVectorsInTheTrackColour) {
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  const Rgb spincal = algorithm_style("spincal").colour;
  // Surveyed at (5, 4) at t = 5 s, where the track is at (5, 0): a 4 m error vector.
  f.waypoints.push_back({5.0, 5.0, 4.0, 0});
  const auto o = small();
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  EXPECT_TRUE(colour_near(img, p.x_px(5.0), p.y_px(2.0), spincal));
  MapFigure without = f;
  without.waypoints.clear();
  EXPECT_FALSE(colour_near(render_map(without, o), p.x_px(5.0), p.y_px(2.0), spincal));
}

// A walk's map figure with a focus is fitted to its truth: a track 200 m off does not shrink
// the walk; it is cut at the edge, with a diamond of its colour where it leaves.
TEST(MapFigure, TheViewFollowsTheFocusAndAWanderingTrackIsCutWithAMarker) {
  MapFigure f;
  f.ground_truth = square();
  f.tracks.push_back({"gridded", square(0.5)});
  core::Track away;  // east along y = 5 from the square's middle, 200 m
  for (int i = 0; i <= 400; ++i) away.push_back({0.5 * i, {5.0 + 0.5 * i, 5.0, 0.0}});
  f.tracks.push_back({"magnetic", away});
  const auto o = small();
  const auto wide = map_projection(f, o);
  f.focus = {"gridded", "magnetic"};
  const auto fitted = map_projection(f, o);
  EXPECT_GT(fitted.px_per_m, 10.0 * wide.px_per_m);  // the square fills the view again
  const Image img = render_map(f, o);
  const Rgb magnetic = algorithm_style("magnetic").colour;
  // Its diamond sits on the right edge of the plot, at y = 5: search the last 12 px inside.
  const double y = fitted.y_px(5.0);
  int found = 0;
  const double right_m = (img.width_px - 1 - fitted.px0) / fitted.px_per_m + fitted.x0_m;
  for (double x_m = 10.0; x_m < right_m; x_m += 0.05)
    found += colour_near(img, fitted.x_px(x_m), y - 5.0, magnetic) &&
             colour_near(img, fitted.x_px(x_m), y + 5.0, magnetic);
  EXPECT_GT(found, 0) << "no diamond (a patch of the track's colour above and below the line)";
  // A track not in focus is not drawn; without focus the figure shows the whole 200 m.
  f.focus = {"gridded"};
  const Image alone = render_map(f, o);
  int left = 0;
  for (double x_m = 10.0; x_m < right_m; x_m += 0.05)
    left += colour_near(alone, fitted.x_px(x_m), y, magnetic);
  EXPECT_EQ(left, 0);
  MapFigure plain = f;
  plain.focus.clear();
  const Image all = render_map(plain, o);
  const auto p = map_projection(plain, o);
  EXPECT_TRUE(colour_near(all, p.x_px(205.0), p.y_px(5.0), magnetic));
}

TEST(MapFigure, TheLegendShowsTheExitMarkerOnlyWhenATrackLeavesTheViewAndCountsThem) {
  // Two figures alike but for magnetic's track: 200 m east out of the view, or round the
  // square inside it. The legend's marker is the only grey (150, 150, 150) diamond there is.
  const auto grey = [](const Image& img) {
    int n = 0;
    for (int y = 0; y < img.height_px; ++y)
      for (int x = 0; x < img.width_px; ++x) n += img.at(x, y) == Rgb{150, 150, 150};
    return n;
  };
  MapFigure leaves;
  leaves.ground_truth = square();
  leaves.tracks.push_back({"gridded", square(0.5)});
  core::Track away;
  for (int i = 0; i <= 400; ++i) away.push_back({0.5 * i, {5.0 + 0.5 * i, 5.0, 0.0}});
  leaves.tracks.push_back({"magnetic", away});
  leaves.focus = {"gridded", "magnetic"};
  MapFigure stays = leaves;
  stays.tracks[1].track = square(1.0);
  const auto o = small();
  // A filled diamond of radius 7 px is about 100 px.
  std::size_t n_leaves = 9, n_stays = 9;
  EXPECT_GT(grey(render_map(leaves, o, &n_leaves)), grey(render_map(stays, o, &n_stays)) + 50);
  // What the report's caption is written from.
  EXPECT_EQ(n_leaves, 1u);
  EXPECT_EQ(n_stays, 0u);
}

TEST(MapFigure, ALongLegendFitsASmallFigure) {
  // Eleven tracks, the truth, the start and the ends on a 480 x 320 overview: at 24 px a line
  // the ends' grey square (the last line) would fall below the figure; closer lines fit it.
  MapFigure f;
  f.ground_truth = square();
  for (const char* n : {"spincal", "magnetic", "rotvec", "heuristic", "madgwick", "mahony",
                        "spincal3d", "fused", "smoothed", "gridded", "live"})
    f.tracks.push_back({n, square(0.1)});
  RenderOptions o = small();
  o.width_px = 480;
  o.height_px = 320;
  const Image img = render_map(f, o);
  const auto p = map_projection(f, o);
  int grey = 0;  // in the legend, right of the plot
  for (int y = 0; y < img.height_px; ++y)
    for (int x = p.px0 + static_cast<int>(p.px_per_m * 10.0) + 20; x < img.width_px; ++x)
      grey += img.at(x, y) == Rgb{150, 150, 150};
  EXPECT_GT(grey, 50) << "the ends' 10 x 10 px square";
  // The longest label, "ends (track colour)", would pass the right edge at the plot's text
  // size; at a smaller one no text reaches the last 3 columns.
  int dark = 0;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = img.width_px - 3; x < img.width_px; ++x) {
      const Rgb c = img.at(x, y);
      dark += c.r < 128 && c.g < 128 && c.b < 128;
    }
  EXPECT_EQ(dark, 0) << "a legend label is cut at the figure's right edge";
}

TEST(MapFigure, WaypointErrorsOfOneTrackOnly) {
  MapFigure f;
  f.tracks.push_back({"spincal", square()});
  f.tracks.push_back({"fused", square(0.2)});
  f.waypoints.push_back({5.0, 5.0, 4.0, 0});  // 4 m north of both tracks at t = 5 s
  f.waypoint_errors_for = "fused";
  const auto o = small();
  const auto p = map_projection(f, o);
  const Image img = render_map(f, o);
  // fused is at (5.2, 0) then: its error line passes (5.1, 2); spincal's would pass (5, 2).
  EXPECT_TRUE(colour_near(img, p.x_px(5.1), p.y_px(2.0), algorithm_style("fused").colour));
  EXPECT_FALSE(colour_near(img, p.x_px(5.0), p.y_px(2.0), algorithm_style("spincal").colour));
  f.waypoint_errors_for = "";  // none
  const Image none = render_map(f, o);
  EXPECT_FALSE(colour_near(none, p.x_px(5.1), p.y_px(2.0), algorithm_style("fused").colour));
}

TEST(Png, SameInputSameBytesOtherInputOtherBytes) {
  MapFigure f;
  f.title = "determinism";
  f.tracks.push_back({"a", square()});
  f.ground_truth = square(0.5);
  const auto o = small();
  const std::string a = encode_png(render_map(f, o)), b = encode_png(render_map(f, o));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  f.tracks[0].track.back().pose.x_incr(0.5);
  EXPECT_NE(encode_png(render_map(f, o)), a);
  // The bytes decode back to the pixels.
  const Image img = render_map(f, o);
  EXPECT_EQ(decode_png(encode_png(img)).rgb, img.rgb);
  test::TempDir dir;
  write_png(dir.file("x.png"), img);
  EXPECT_EQ(test::read_bytes(dir.file("x.png")), encode_png(img));
}

TEST(HeadingFigure, EverySeriesDrawnInItsColour) {
  HeadingFigure f;
  f.t0_s = 100.0;
  const std::vector<std::string> names = {"spincal", "magnetic", "fused"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    Series s;
    s.name = names[k];
    for (int i = 0; i < 1000; ++i) {
      s.t_s.push_back(100.0 + 0.1 * i);
      s.values.push_back(0.01 * i + 0.5 * k);  // ramps that wrap past 180 deg
    }
    f.headings_rad.push_back(s);
  }
  const Image img = render_heading(f, small());
  for (const auto& n : names)
    EXPECT_GT(count(img, algorithm_style(n).colour, kPlotEnd_px), 300u) << n;
  EXPECT_EQ(count(img, algorithm_style("smoothed").colour), 0u);
  EXPECT_EQ(encode_png(img), encode_png(render_heading(f, small())));
}

TEST(StepSignalFigure, PeaksAndThresholdOnlyWhenGiven) {
  StepSignalFigure f;
  for (int i = 0; i < 2000; ++i) {
    const double t = 0.01 * i;
    f.t_s.push_back(t);
    f.acc_lp_mps2.push_back(9.81 + 3.0 * std::sin(2.0 * M_PI * 1.8 * t));
    f.threshold_mps2.push_back(11.0);
  }
  const Rgb signal = okabe_ito()[1], peak = okabe_ito()[0];
  const Image without = render_step_signal(f, small());
  EXPECT_GT(count(without, signal), 1000u);
  EXPECT_EQ(count(without, peak, kPlotEnd_px), 0u);
  for (int k = 0; k < 36; ++k) {
    f.peak_t_s.push_back((k + 0.25) / 1.8);
    f.peak_mps2.push_back(12.81);
  }
  const Image with = render_step_signal(f, small());
  // 36 filled dots of radius 5: about 36 * 60 pixels of exactly the peak colour, inner parts.
  EXPECT_GT(count(with, peak, kPlotEnd_px), 36u * 30u);
  // The window cuts peaks outside it.
  f.from_s = 0.0;
  f.to_s = 5.0;
  EXPECT_LT(count(render_step_signal(f, small()), peak, kPlotEnd_px),
            count(with, peak, kPlotEnd_px) / 3);
}

TEST(SpinFieldFigure, EllipseAndCircleWhenFitted) {
  SpinFieldFigure f;
  const Eigen::Vector2d centre(8.0, -15.0);
  for (int k = 0; k < 720; ++k) {
    const double a = k * M_PI / 180.0;
    f.raw_uT.push_back(centre + Eigen::Vector2d(30.0 * std::cos(a), 20.0 * std::sin(a)));
  }
  const Rgb fit = okabe_ito()[0], ring = okabe_ito()[1];
  EXPECT_EQ(count(render_spin_field(f, small()), fit, kPlotEnd_px), 0u);
  f.fitted = true;
  f.centre_uT = centre;
  f.A_per_uT2 << 1.0 / 900.0, 0.0, 0.0, 1.0 / 400.0;
  f.radius_uT = std::sqrt(600.0);
  f.soft_iron << f.radius_uT / 30.0, 0.0, 0.0, f.radius_uT / 20.0;
  const Image img = render_spin_field(f, small());
  EXPECT_GT(count(img, fit), 200u);
  EXPECT_GT(count(img, ring), 200u);
}

TEST(ParticleFigure, SnapshotsPickedEvenlyAndDrawn) {
  std::vector<ParticleSnapshot> all;
  for (int k = 0; k < 10; ++k) {
    ParticleSnapshot s{static_cast<double>(k), {}};
    for (int i = 0; i < 200; ++i)
      s.particles.push_back({2.0 * k + 0.01 * i, 0.005 * i, 0.0, 1.0 / 200});
    all.push_back(s);
  }
  const auto picked = pick_snapshots(all, 4);
  ASSERT_EQ(picked.size(), 4u);
  EXPECT_DOUBLE_EQ(picked.front().t_s, 0.0);
  EXPECT_DOUBLE_EQ(picked[1].t_s, 3.0);
  EXPECT_DOUBLE_EQ(picked.back().t_s, 9.0);
  EXPECT_EQ(pick_snapshots(all, 20).size(), 10u);
  ParticleFigure f;
  f.snapshots = picked;
  f.track = square();
  const Image img = render_particles(f, small());
  for (std::size_t k = 0; k < 4; ++k) EXPECT_GT(count(img, series_colour(k)), 50u) << k;
}

}  // namespace
}  // namespace spinpdr::render
