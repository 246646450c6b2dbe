// spinpdr run end to end on the committed real Xsens walk (no spin) and on bad input.
#include "spinpdr/pipeline/run.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/import.h"
#include "spinpdr/io/rawlog_writer.h"
#include "spinpdr/io/text_files.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kXsens =
    std::string(SPINPDR_SOURCE_DIR) + "/rawlogs/xsens_k_calibration_test1.rawlog";

RunConfig config_for(const test::TempDir& dir, const std::string& body) {
  test::write_bytes(dir.file("run.ini"), body);
  return RunConfig::load(config::Ini::load(dir.file("run.ini")));
}

// The committed simulated loop (a chest sensor, x up and z forward) run with `algorithms`.
auto run_committed_loop(const test::TempDir& dir, const std::string& algorithms) {
  return run(config_for(dir, "[input]\nrawlog = " + std::string(SPINPDR_SOURCE_DIR) +
                                 "/rawlogs/paper_loop150.rawlog\n[sensor]\nup_axis = +x\n"
                                 "forward_axis = +z\n[heading]\nalgorithms = " +
                                 algorithms + "\n"),
             dir.file("out"));
}

TEST(Run, RealXsensWalkWithoutSpinRunsMagneticAndReportsSpincal) {
  // [spin_calibration] fallback = none: spincal without its spin cannot run, as the paper's
  // method. (By default it falls back: RealXsensWalkWithoutSpinFallsBackAndSaysWhy.)
  test::TempDir dir;
  const auto cfg = config_for(dir, "[input]\nrawlog = " + kXsens +
                                       "\n[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                       "[spin_calibration]\nfallback = none\n"
                                       "[heading]\nalgorithms = spincal, magnetic\n");
  const auto out = run(cfg, dir.file("out"));
  const auto m = eval::to_json(out.metrics);
  EXPECT_EQ(m["run"], "xsens_k_calibration_test1");
  EXPECT_EQ(m["samples"], 1821);
  // A straight walk of 28 steps; the paper's detector finds them all on this chest recording.
  EXPECT_EQ(m["steps"]["detected"], 28);
  EXPECT_EQ(m["algorithms"]["spincal"]["status"], "error");
  EXPECT_NE(m["algorithms"]["spincal"]["error"].get<std::string>().find("spin"), std::string::npos);
  EXPECT_TRUE(m["algorithms"]["spincal"]["closure_pct"].is_null());
  EXPECT_EQ(m["algorithms"]["magnetic"]["status"], "ok");
  EXPECT_EQ(m["algorithms"]["magnetic"]["distance_source"], "estimated");
  EXPECT_TRUE(m["algorithms"]["magnetic"]["ate_rmse_m"].is_null());  // no ground truth
  bool warned = false;
  for (const auto& w : out.warnings)
    warned = warned || w.find("spincal cannot run") != std::string::npos;
  EXPECT_TRUE(warned);

  const auto run_dir = std::filesystem::path(out.out_dir);
  for (const char* f : {"metrics.json", "steps.csv", "track_magnetic.txt", "track_magnetic.tum",
                        "heading_magnetic.txt"})
    EXPECT_TRUE(std::filesystem::exists(run_dir / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(run_dir / "track_spincal.txt"));
  const auto track = io::read_track((run_dir / "track_magnetic.txt").string());
  EXPECT_EQ(track.size(), 29u);  // the start pose and one per step
  // The walk is straight: the track's end lies within 30 deg of its mean heading's line.
  const double dx = track.back().pose.x(), dy = track.back().pose.y();
  EXPECT_GT(std::hypot(dx, dy), 0.8 * m["algorithms"]["magnetic"]["distance_m"].get<double>());
}

TEST(Run, UnreadableRawlogAndBadConfigAreErrors) {
  test::TempDir dir;
  test::write_bytes(dir.file("text.rawlog"), "not a rawlog\n");
  const auto cfg = config_for(dir, "[input]\nrawlog = text.rawlog\n");
  EXPECT_THROW(run(cfg, dir.file("out")), core::IoError);
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\n[heading]\nalgorithms = spinkal\n"),
               config::ConfigError);
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\n[step_detektion]\n"),
               config::ConfigError);
  EXPECT_THROW(config_for(dir, "[sensor]\nup_axis = +x\n"), config::ConfigError);  // no rawlog
}

TEST(Run, Spincal3dAndFusedSectionsAreValidatedAtLoad) {
  test::TempDir dir;
  const auto cfg = config_for(dir,
                              "[input]\nrawlog = a.rawlog\n[heading]\n"
                              "algorithms = spincal3d, fused\n[spincal3d]\nwindow = motion\n"
                              "[fused]\nmax_dip_deviation_deg = 8\n[walk_start]\nmin_steps = 10\n");
  EXPECT_EQ(cfg.heading.algorithms,
            (std::vector<Algorithm>{Algorithm::spincal3d, Algorithm::fused}));
  // A typo in a section fails at load, even when its algorithm is not listed.
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\n[fused]\nmax_dip_deviaton_deg = 8\n"),
               config::ConfigError);
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\n[spincal3d]\nwindow = tumble\n"),
               config::ConfigError);
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\n[walk_start]\nmax_gap_s = -1\n"),
               config::ConfigError);
}

TEST(Run, SmoothedAndGriddedAreValidatedAtLoadAndCannotBeTheReference) {
  test::TempDir dir;
  for (const char* bad : {"[smoothed]\nhuber = 8\n", "[smoothed]\nstanding_ratio = 1.5\n",
                          "[gridded]\ndirections = 6\n", "[gridded]\nmax_error = 5\n"})
    EXPECT_THROW(config_for(dir, std::string("[input]\nrawlog = a.rawlog\n") + bad),
                 config::ConfigError)
        << bad;
  // The reference is compared with sample by sample; a batch method knows its heading at the
  // end.
  for (const std::string name : {"smoothed", "gridded"}) {
    try {
      config_for(dir, "[input]\nrawlog = a.rawlog\n[heading]\nreference = " + name + "\n");
      ADD_FAILURE() << "reference = " << name << " was accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_NE(
          std::string(e.what()).find("run.ini:4: [heading] reference: " + name + " is a batch"),
          std::string::npos)
          << e.what();
    }
  }
}

// A batch method's rebuilt track keeps the steps of `other`'s: their count and lengths.
void expect_same_steps(const nlohmann::ordered_json& algorithms, const std::string& batch,
                       const std::string& other) {
  ASSERT_EQ(algorithms[batch]["status"], "ok");
  EXPECT_EQ(algorithms[batch]["steps"], algorithms[other]["steps"]);
  EXPECT_NEAR(algorithms[batch]["distance_m"].get<double>(),
              algorithms[other]["distance_m"].get<double>(), 1e-9);
}

TEST(Run, SmoothedRebuildsTheSameStepsAlongItsCorrectedHeading) {
  // The committed simulated loop: smoothed's track has fused's steps (the same count and
  // lengths: the loop never stands, so no step is left out as standing) and its heading file
  // the corrected heading, which the track's poses carry.
  test::TempDir dir;
  const auto out = run_committed_loop(dir, "fused, smoothed");
  const auto m = eval::to_json(out.metrics)["algorithms"];
  expect_same_steps(m, "smoothed", "fused");
  ASSERT_EQ(m["smoothed"]["status"], "ok");
  EXPECT_EQ(m["smoothed"]["standing_steps_dropped"], 0);
  EXPECT_TRUE(m["smoothed"]["diagnostics"].contains("offset_deg"));
  EXPECT_TRUE(m["smoothed"]["heading_rmse_rad"].is_number());  // against the loop's truth
  const auto track = io::read_track(out.out_dir + "/track_smoothed.txt");
  ASSERT_EQ(track.size(), m["smoothed"]["steps"].get<std::size_t>() + 1);
  // Each step's pose faces the corrected heading of its samples: within a few degrees of the
  // heading file's row nearest its time (the pose takes the step's mean heading; rows are 10 Hz).
  std::ifstream rows(out.out_dir + "/heading_smoothed.txt");
  std::string header;
  std::getline(rows, header);
  std::vector<std::pair<double, double>> psi;
  for (double t, p; rows >> t >> p;) psi.emplace_back(t, p);
  ASSERT_FALSE(psi.empty());
  double worst = 0.0;
  for (std::size_t k = 1; k < track.size(); ++k) {
    const double mid = 0.5 * (track[k - 1].t_s + track[k].t_s);
    const auto row = std::lower_bound(psi.begin(), psi.end(), std::make_pair(mid, -10.0));
    if (row == psi.end()) continue;
    worst = std::max(worst, std::abs(std::remainder(track[k].pose.phi() - row->second, 2 * M_PI)));
  }
  EXPECT_LT(worst, 10.0 * M_PI / 180.0);  // a chest sensor's sway within a step: a few degrees
}

// metrics.json says which methods could run live: the streaming estimators (final at each
// sample, delay 0) and not the batch ones, which need the whole walk.
TEST(Run, EveryAlgorithmSaysWhetherItIsCausalAndItsDelay) {
  test::TempDir dir;
  const auto out = run_committed_loop(dir, "spincal, fused, smoothed, gridded, truth");
  for (const auto& [name, a] : out.metrics.algorithms) {
    const bool batch = name == "smoothed" || name == "gridded" || name == "truth";
    EXPECT_EQ(a.causal, !batch) << name;
    EXPECT_EQ(a.delay_s.has_value(), !batch) << name;
    if (a.delay_s) {
      EXPECT_EQ(*a.delay_s, 0.0) << name;
    }
  }
  const auto j = eval::to_json(out.metrics)["algorithms"];
  EXPECT_EQ(j["fused"]["causal"], true);
  EXPECT_TRUE(j["gridded"]["delay_s"].is_null());
}

TEST(Run, GriddedPutsTheLoopsStraightLegsOnTheGridAndLeavesItsSlantedOnes) {
  // The committed simulated loop runs east, north, then two legs slanted 26 and 19 deg off the
  // grid, then south: gridded is smoothed with the legs along the grid snapped onto it.
  test::TempDir dir;
  const auto out = run_committed_loop(dir, "smoothed, gridded");
  const auto m = eval::to_json(out.metrics)["algorithms"];
  expect_same_steps(m, "gridded", "smoothed");
  ASSERT_EQ(m["gridded"]["status"], "ok");
  const auto& d = m["gridded"]["diagnostics"];
  EXPECT_EQ(d["offset_deg"], m["smoothed"]["diagnostics"]["offset_deg"]);
  // The grid is the loop's (0 deg) within smoothed's heading error (an RMSE of 4 deg here).
  const double grid = d["grid_deg"].get<double>() * M_PI / 180.0;
  EXPECT_LT(std::abs(grid), 5.0 * M_PI / 180.0);
  // The slanted legs are about a third of the walk: their straight steps stay off the grid.
  const auto snapped = d["snapped_steps"].get<std::size_t>();
  EXPECT_GT(snapped, d["straight_steps"].get<std::size_t>() / 2);
  EXPECT_LT(snapped, d["straight_steps"].get<std::size_t>() * 9 / 10);
  // Each snapped step's pose heads exactly along the grid.
  const auto track = io::read_track(out.out_dir + "/track_gridded.txt");
  std::size_t on_grid = 0;
  for (std::size_t k = 1; k < track.size(); ++k)
    on_grid += std::abs(std::remainder(track[k].pose.phi() - grid, M_PI / 2)) < 1e-6;
  EXPECT_GE(on_grid, snapped);
  EXPECT_LT(on_grid, snapped + 5);
}

TEST(Run, RealXsensWalkWithoutSpinFallsBackAndSaysWhy) {
  // No spin and no calibration motion: the 3-D fit of the still seconds before walking fails,
  // and every method still gives a track, each saying which calibration it took, the run
  // saying why.
  test::TempDir dir;
  const auto out = run(config_for(dir, "[input]\nrawlog = " + kXsens +
                                           "\n[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                           "[heading]\nalgorithms = spincal, magnetic, "
                                           "spincal3d, fused, smoothed, gridded\n"),
                       dir.file("out"));
  for (const auto& [name, a] : out.metrics.algorithms) {
    EXPECT_TRUE(a.ok) << name << ": " << a.error.value_or("");
    ASSERT_TRUE(a.calibration) << name;
  }
  const auto calibration = [&](const char* a) {
    return *eval::find(out.metrics.algorithms, a)->calibration;
  };
  EXPECT_EQ(calibration("magnetic"), "none (the raw field)");
  // The sensor's own calibration, as there is no 3-D fit to take the horizontal part of.
  EXPECT_EQ(calibration("spincal"), "fallback: factory");
  for (const char* a : {"spincal3d", "fused", "smoothed", "gridded"})
    EXPECT_EQ(calibration(a), "factory") << a;
  EXPECT_EQ(out.metrics.calibration_3d["fallback_from"].get<std::string>().rfind(
                "before_walk window: ellipsoid fit", 0),
            0u)
      << out.metrics.calibration_3d.dump();
  std::string all;
  for (const auto& w : out.warnings) all += w + "\n";
  EXPECT_NE(all.find("spincal: no spin found"), std::string::npos) << all;
  EXPECT_NE(all.find("3-D calibration: before_walk window: ellipsoid fit: the points are planar"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("use the sensor's own calibration"), std::string::npos) << all;
}

TEST(Run, RealXsensWalkRunsSpincal3dFromItsFirstSeconds) {
  // No spin and no calibration motion: spincal3d fits the samples before walking, a few still
  // seconds, which are no ellipsoid: with fallback = none it reports why rather than guessing.
  test::TempDir dir;
  const auto cfg = config_for(dir, "[input]\nrawlog = " + kXsens +
                                       "\n[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                       "[spincal3d]\nfallback = none\n"
                                       "[heading]\nalgorithms = magnetic, spincal3d, fused\n");
  const auto out = run(cfg, dir.file("out"));
  const auto m = eval::to_json(out.metrics);
  EXPECT_EQ(m["calibration_3d"]["source"], "before_walk");
  EXPECT_EQ(m["algorithms"]["spincal3d"]["status"], "error");
  EXPECT_EQ(m["algorithms"]["fused"]["status"], "error");
  EXPECT_EQ(m["walk_start_source"], "walking_bout");
  EXPECT_EQ(m["steps"]["detected"], 28);  // all 28 steps are in the walk
}

TEST(Run, FactoryFallbackRunsFusedOnTheXsensOwnCalibrationAndItsGateSeesTheDisturbance) {
  // The Xsens field comes calibrated by the device (1.0 = the field at its calibration); this
  // walk's norm wanders between 0.3 and 3.1 of nominal (datasets README). With fallback =
  // factory fused runs on it, and its gate must turn most of it away rather than trust it.
  test::TempDir dir;
  const auto cfg = config_for(dir, "[input]\nrawlog = " + kXsens +
                                       "\n[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                       "[spincal3d]\nfallback = factory\n"
                                       "[heading]\nalgorithms = magnetic, spincal3d, fused\n");
  const auto out = run(cfg, dir.file("out"));
  const auto m = eval::to_json(out.metrics);
  EXPECT_EQ(m["calibration_3d"]["source"], "factory");
  EXPECT_EQ(m["calibration_3d"]["status"], "ok");
  ASSERT_EQ(m["algorithms"]["fused"]["status"], "ok");
  EXPECT_EQ(m["algorithms"]["spincal3d"]["status"], "ok");
  const auto& d = m["algorithms"]["fused"]["diagnostics"];
  EXPECT_EQ(d["mag_samples"], 1821);
  EXPECT_LT(d["mag_used_pct"].get<double>(), 50.0);
}

TEST(Run, FlatSpinThenWalkGivesSpincal3dTheSpinsEllipseAndStartsTheWalkAfterIt) {
  // A level sensor (x up, z forward, as the paper's chest mount) spins 4 turns in 16 s, stands
  // 4 s, then walks east for 30 s with 1.8 steps/s. A flat spin is no ellipsoid: spincal3d
  // takes the spin's ellipse with the up axis passed through, and heads east like spincal.
  test::TempDir dir;
  {
    io::RawlogWriter w(dir.file("spin.rawlog"));
    const double field_h_uT = 20.0, field_up_uT = -35.0;  // north and down
    const Eigen::Vector2d hard_iron_uT(8.0, -5.0);        // forward, left
    for (int i = 0; i < 5000; ++i) {
      const double t = i * 0.01;
      const double rate = t < 16.0 ? 2.0 * M_PI * 4.0 / 16.0 : 0.0;
      const double psi = t < 16.0 ? rate * t : 0.0;  // 4 turns end facing east again
      core::ImuSample s;
      s.t_s = 1000.0 + t;
      s.has_acc = s.has_gyr = s.has_mag = true;
      const double bounce = t >= 20.0 ? 3.0 * std::sin(2.0 * M_PI * 1.8 * (t - 20.0)) : 0.0;
      // Sensor axes: x up, z forward; body left = up x forward = sensor -y.
      s.acc_mps2 = {9.81 + bounce, 0.0, 0.0};
      s.gyr_radps = {rate, 0.0, 0.0};
      const double m_forward = field_h_uT * std::sin(psi), m_left = field_h_uT * std::cos(psi);
      s.mag_uT = {field_up_uT, -(m_left + hard_iron_uT.y()), m_forward + hard_iron_uT.x()};
      w.write(s);
    }
    w.commit();
  }
  const auto cfg = config_for(dir,
                              "[input]\nrawlog = spin.rawlog\n[sensor]\nup_axis = +x\n"
                              "forward_axis = +z\n[heading]\nalgorithms = spincal, spincal3d\n");
  const auto out = run(cfg, dir.file("out"));
  const auto m = eval::to_json(out.metrics);
  EXPECT_EQ(m["calibration_3d"]["source"], "spin_2d");
  EXPECT_EQ(m["walk_start_source"], "walking_bout");
  const double walk_s = m["walk_start_s"].get<double>() - m["t0_s"].get<double>();
  EXPECT_GT(walk_s, 19.0);
  EXPECT_LT(walk_s, 21.0);
  for (const char* a : {"spincal", "spincal3d"}) {
    ASSERT_EQ(m["algorithms"][a]["status"], "ok") << a;
    const auto track = io::read_track(
        (std::filesystem::path(out.out_dir) / ("track_" + std::string(a) + ".txt")).string());
    // Due east: the ellipse fit removes the hard iron exactly on noise-free data.
    EXPECT_NEAR(std::atan2(track.back().pose.y(), track.back().pose.x()), 0.0, 0.01) << a;
  }
}

TEST(Run, AccelerometerOnlyRecordingIsAStepsOnlyRun) {
  test::TempDir dir;
  {
    io::RawlogWriter w(dir.file("acc.rawlog"));
    for (int i = 0; i < 1000; ++i) {
      core::ImuSample s;
      s.t_s = 100.0 + i * 0.01;
      s.has_acc = true;
      s.acc_mps2 = {0.0, 0.0, 9.81 + 3.0 * std::sin(2.0 * M_PI * 1.8 * s.t_s)};
      w.write(s);
    }
    w.commit();
  }
  const auto cfg = config_for(dir, "[input]\nrawlog = acc.rawlog\n[heading]\nalgorithms =\n");
  const auto out = run(cfg, dir.file("out"));
  EXPECT_GT(eval::to_json(out.metrics)["steps"]["detected"].get<int>(), 15);
  EXPECT_TRUE(eval::to_json(out.metrics)["algorithms"].empty());
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out.out_dir) / "steps.csv"));
}

TEST(Run, WaypointsBesideTheRawlogAreEvaluated) {
  // A real IPIN trial: the importer writes its surveyed points beside the rawlog, where the
  // run finds them.
  const auto data = test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  test::TempDir dir;
  io::run_import(io::ImportFormat::kIpin,
                 data + "/ipin2023-t3/IPIN2023_T3_TrainingTrial21_repetition01.txt",
                 dir.file("walk.rawlog"), {});
  const auto cfg = config_for(dir,
                              "[input]\nrawlog = walk.rawlog\n[sensor]\nup_axis = +z\n"
                              "forward_axis = +y\n[heading]\nalgorithms = magnetic\n");
  EXPECT_EQ(cfg.input.waypoints, dir.file("walk_waypoints.txt"));
  const auto m = eval::to_json(run(cfg, dir.file("out")).metrics)["algorithms"]["magnetic"];
  ASSERT_TRUE(m["waypoint_max_m"].is_number()) << m.dump();
  for (const char* k : {"waypoint_mean_m", "waypoint_p75_m", "waypoint_aligned_mean_m",
                        "waypoint_aligned_p75_m", "waypoint_aligned_max_m"})
    ASSERT_TRUE(m[k].is_number()) << k;
  EXPECT_LE(m["waypoint_mean_m"].get<double>(), m["waypoint_max_m"].get<double>());
  EXPECT_LE(m["waypoint_p75_m"].get<double>(), m["waypoint_max_m"].get<double>());
  EXPECT_GT(m["waypoint_max_m"].get<double>(), 0.0);
  EXPECT_EQ(m["distance_source"], "waypoints");
}

TEST(Run, SourceIsImportedOnceAndCachedInTheOutputFolder) {
  test::TempDir dir;
  const std::string excerpt =
      std::string(SPINPDR_SOURCE_DIR) + "/tests/data/oxford_hand_excerpt.csv";
  const auto cfg = config_for(
      dir, "[input]\nsource = " + excerpt + "\nimporter = oxford\n[heading]\nalgorithms =\n");
  EXPECT_EQ(cfg.name, "oxford_hand_excerpt");
  const auto first = run(cfg, dir.file("out"));
  const auto cached = std::filesystem::path(first.out_dir) / "oxford_hand_excerpt.rawlog";
  ASSERT_TRUE(std::filesystem::exists(cached));
  EXPECT_TRUE(std::filesystem::exists(first.out_dir + "/oxford_hand_excerpt_steps.txt"));
  EXPECT_FALSE(
      eval::to_json(first.metrics)["steps"]["true"].is_null());  // the importer's true steps found
  const auto stamp = std::filesystem::last_write_time(cached);
  const auto second = run(cfg, dir.file("out"));
  EXPECT_EQ(std::filesystem::last_write_time(cached), stamp) << "imported again";
  EXPECT_EQ(eval::to_json(second.metrics)["steps"], eval::to_json(first.metrics)["steps"]);
  EXPECT_THROW(config_for(dir, "[input]\nsource = x.csv\n"), config::ConfigError);
  EXPECT_THROW(config_for(dir, "[input]\nrawlog = a.rawlog\nsource = x.csv\nimporter = csv\n"),
               config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pipeline
