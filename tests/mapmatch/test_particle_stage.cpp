// The filter as a stage of `spinpdr run`: its files, its metrics, [perturb], and config checks,
// on the committed demo walk inside a plain 100 m square room.
#include "spinpdr/pipeline/particle_stage.h"

#include <gtest/gtest.h>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kSource = SPINPDR_SOURCE_DIR;

// 200 x 200 m of free floor (0.2 m pixels) centred on the origin, walled by the map's edge
// (the demo loop spans 49 x 35 m from the origin).
std::string write_room(const test::TempDir& dir) {
  std::string pgm = "P5\n1000 1000\n255\n";
  pgm.append(1000 * 1000, static_cast<char>(255));
  test::write_bytes(dir.file("room.pgm"), pgm);
  test::write_bytes(dir.file("room.ini"),
                    "[map]\nimage = room.pgm\nresolution_m = 0.2\norigin_x_m = -100\norigin_y_m = "
                    "-100\n");
  return dir.file("room.ini");
}

config::Ini demo_ini(const std::string& extra) {
  auto ini =
      config::Ini::parse(test::read_bytes(kSource + "/config_ini/paper_chest.ini") + "\n" + extra,
                         "paper_chest.ini", kSource + "/config_ini");
  ini.set("heading", "algorithms", "spincal, magnetic", "test");
  return ini;
}

TEST(ParticleStage, WritesTracksSnapshotsAndMetrics) {
  test::TempDir dir;
  const auto map = write_room(dir);
  const auto cfg =
      RunConfig::load(demo_ini("[particle_filter]\nenabled = true\nmap = " + map +
                               "\nparticles = 300\nstart_x_m = 0\nstart_y_m = 0\nsnapshots = 3\n"
                               "[perturb]\nheading_bias_deg = 5\nstep_scale = 1.08\n"));
  const auto out = run(cfg, dir.file("out"));
  const auto m = eval::to_json(out.metrics);
  EXPECT_EQ(m["map"], map);
  EXPECT_EQ(m["perturb"]["heading_bias_deg"], 5.0);
  EXPECT_EQ(m["perturb"]["step_scale"], 1.08);
  // Where the unconstrained tracks were placed for their wall count (and the map figure).
  EXPECT_EQ(m["map_start"]["x_m"], 0.0);
  EXPECT_EQ(m["map_start"]["y_m"], 0.0);
  EXPECT_EQ(m["map_start"]["heading_offset_deg"], 0.0);
  const auto& a = m["algorithms"];
  // The default algorithm is the heading reference (spincal); magnetic runs unconstrained.
  ASSERT_TRUE(a.contains("spincal_pf"));
  ASSERT_TRUE(a.contains("spincal_pf_smooth"));
  EXPECT_FALSE(a.contains("magnetic_pf"));
  for (const char* name : {"spincal", "magnetic", "spincal_pf", "spincal_pf_smooth"}) {
    // An open room: nothing to cross, and every track's ATE is a number.
    EXPECT_EQ(a[name]["wall_crossings"], 0) << name;
    EXPECT_TRUE(a[name]["ate_rmse_m"].is_number()) << name;
  }
  // The same metric keys as the unconstrained tracks (plus the filter's own), but for the
  // estimator's own: its frame and its counts.
  for (const auto& [key, value] : a["spincal"].items())
    if (key != "aligned_to" && key != "diagnostics") {
      EXPECT_TRUE(a["spincal_pf"].contains(key)) << key;
    }
  EXPECT_EQ(a["spincal_pf"]["reseeds"], 0);
  EXPECT_EQ(a["spincal_pf"]["steps"], a["spincal"]["steps"]);
  for (const char* f : {"track_spincal_pf.txt", "track_spincal_pf_smooth.txt"})
    EXPECT_EQ(io::read_track(out.out_dir + "/" + f).size(),
              a["spincal"]["steps"].get<std::size_t>() + 1);
  // Three snapshots of 300 particles, numbered 0..2, weights summing to 1 in each.
  std::ifstream in(out.out_dir + "/particles_spincal.txt");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "# snapshot t_s x_m y_m phi_rad weight");
  int snapshot = 0, lines = 0;
  double t = 0, x = 0, y = 0, phi = 0, w = 0, wsum[3] = {0, 0, 0};
  double t_last = 0.0;
  while (in >> snapshot >> t >> x >> y >> phi >> w) {
    ASSERT_GE(snapshot, 0);
    ASSERT_LT(snapshot, 3);
    wsum[snapshot] += w;
    ++lines;
    t_last = t;
  }
  EXPECT_EQ(lines, 900);
  // The last snapshot is taken after the last step, at its time (to the millisecond).
  EXPECT_NEAR(t_last, io::read_track(out.out_dir + "/track_spincal_pf.txt").back().t_s, 1e-3);
  for (const double s : wsum) EXPECT_NEAR(s, 1.0, 1e-4);
}

// The filter's own confidence: a line per step beside the mean track, and converged_step in
// metrics.json for both filter tracks, the first step from which the file's flag stays 1.
TEST(ParticleStage, WritesTheFiltersOwnConfidence) {
  test::TempDir dir;
  const auto map = write_room(dir);
  const auto cfg = RunConfig::load(
      demo_ini("[particle_filter]\nenabled = true\nmap = " + map +
               "\nparticles = 300\nstart_x_m = 0\nstart_y_m = 0\nconverged_spread_m = 1.5\n"
               // The noise the figures below were measured with (the defaults before issue 24).
               "heading_sigma_deg = 2\nlength_sigma = 0.05\nbias_walk_deg = 0.2\n"
               "scale_walk = 0.003\n"));
  const auto out = run(cfg, dir.file("out"));
  const auto a = eval::to_json(out.metrics)["algorithms"];
  std::ifstream in(out.out_dir + "/track_spincal_pf.confidence.txt");
  ASSERT_TRUE(in);
  std::string line;
  std::vector<int> flags;
  std::size_t expected_step = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    // Tokens, not >> double: the second mode's columns may be nan.
    std::istringstream f(line);
    std::vector<std::string> tok{std::istream_iterator<std::string>(f), {}};
    ASSERT_EQ(tok.size(), 17u) << line;
    const auto step = std::stoul(tok[1]), particles = std::stoul(tok[2]),
               modes = std::stoul(tok[3]);
    const double w = std::stod(tok[4]);
    const int converged = std::stoi(tok[12]);
    // The PDR's errors as the cloud sees them: finite, with spreads, at every step (the start's
    // are the priors').
    for (std::size_t c = 13; c < 17; ++c) EXPECT_TRUE(std::isfinite(std::stod(tok[c]))) << line;
    EXPECT_GT(std::stod(tok[13]), 0.0) << line;
    EXPECT_GT(std::stod(tok[14]), 0.0) << line;
    EXPECT_GT(std::stod(tok[16]), 0.0) << line;
    EXPECT_EQ(step, expected_step++);
    EXPECT_EQ(particles, 300u);
    EXPECT_GE(modes, 1u);
    EXPECT_GT(w, 0.0);
    flags.push_back(converged);
  }
  ASSERT_EQ(flags.size(), a["spincal"]["steps"].get<std::size_t>() + 1);
  EXPECT_EQ(flags.front(), 1);  // 0.5 m around the start: one tight mode
  // Open floor corrects nothing: the cloud spreads past 1.5 m (2.6 m at the end of the loop)
  // and the filter says so.
  EXPECT_EQ(flags.back(), 0);
  for (const char* name : {"spincal_pf", "spincal_pf_smooth"}) {
    ASSERT_TRUE(a[name].contains("converged_step")) << name;
    EXPECT_TRUE(a[name]["converged_step"].is_null()) << name;
    // Not converged at the end: no figure that looks like a calibration.
    for (const char* key : {"pdr_step_scale", "pdr_step_scale_sd", "pdr_heading_bias_deg",
                            "pdr_heading_bias_sd_deg"}) {
      ASSERT_TRUE(a[name].contains(key)) << name << " " << key;
      EXPECT_TRUE(a[name][key].is_null()) << name << " " << key;
    }
  }
  EXPECT_FALSE(a["spincal"].contains("converged_step"));
}

// A cloud that settles on errors beyond its priors is not called converged, and the run says
// why. Made certain here without walls: priors of nothing (no spread, no random walk) at a scale
// of 1, with scale_min at 1.3, so that every particle's scale is clamped to 1.3; the open floor
// is one mode, and converged_spread_m 1000 lets the cloud settle. Without the clamp the same
// cloud is converged and reads the PDR's steps as they are.
TEST(ParticleStage, ACloudSettledBeyondItsPriorsIsNotConvergedAndSaysWhy) {
  test::TempDir dir;
  const auto map = write_room(dir);
  const std::string filter = "[particle_filter]\nenabled = true\nmap = " + map +
                             "\nparticles = 300\nstart_x_m = 0\nstart_y_m = 0\n"
                             "converged_spread_m = 1000\nscale_spread = 0\nscale_walk = 0\n"
                             "bias_spread_deg = 0\nbias_walk_deg = 0\n";
  const auto plain = run(RunConfig::load(demo_ini(filter)), dir.file("plain"));
  const auto p = eval::to_json(plain.metrics)["algorithms"]["spincal_pf"];
  EXPECT_TRUE(p["converged_step"].is_number());
  ASSERT_TRUE(p["pdr_step_scale"].is_number());
  EXPECT_NEAR(p["pdr_step_scale"].get<double>(), 1.0, 1e-9);
  EXPECT_EQ(test::joined_lines(plain.warnings).find("not called converged"), std::string::npos);

  const auto clamped =
      run(RunConfig::load(demo_ini(filter + "scale_min = 1.3\n")), dir.file("clamped"));
  const auto c = eval::to_json(clamped.metrics)["algorithms"];
  for (const char* name : {"spincal_pf", "spincal_pf_smooth"}) {
    EXPECT_TRUE(c[name]["converged_step"].is_null()) << name;
    EXPECT_TRUE(c[name]["pdr_step_scale"].is_null()) << name;
  }
  const auto w = test::joined_lines(clamped.warnings);
  EXPECT_NE(w.find("particle filter on spincal: the cloud settled in one place, but on PDR's "
                   "steps 23.1 % too short (pdr_step_scale 0.769)"),
            std::string::npos)
      << w;
  EXPECT_NE(w.find("not called converged"), std::string::npos) << w;
  EXPECT_NE(w.find("wrong place"), std::string::npos) << w;
}

TEST(ParticleStage, PerturbScalesAndTurnsTheUnconstrainedTrack) {
  test::TempDir dir;
  const auto plain = eval::to_json(run(RunConfig::load(demo_ini("")), dir.file("a")).metrics);
  const auto perturbed = eval::to_json(run(RunConfig::load(demo_ini("[perturb]\nstep_scale = 1.1\n"
                                                                    "heading_bias_deg = 10\n")),
                                           dir.file("b"))
                                           .metrics);
  EXPECT_FALSE(plain.contains("perturb"));
  EXPECT_FALSE(plain.contains("map"));
  const double d0 = plain["algorithms"]["spincal"]["distance_m"];
  const double d1 = perturbed["algorithms"]["spincal"]["distance_m"];
  EXPECT_NEAR(d1 / d0, 1.1, 1e-9);
  // A constant heading bias turns the whole track rigidly, which keeps its closure error; the
  // scale stretches it by 1.1. The heading estimates themselves are not perturbed.
  EXPECT_NEAR(perturbed["algorithms"]["spincal"]["closure_error_m"].get<double>(),
              1.1 * plain["algorithms"]["spincal"]["closure_error_m"].get<double>(), 1e-6);
  EXPECT_EQ(perturbed["algorithms"]["spincal"]["heading_rmse_rad"],
            plain["algorithms"]["spincal"]["heading_rmse_rad"]);
}

TEST(ParticleStage, RejectsAlgorithmsThatDoNotRun) {
  test::TempDir dir;
  const auto map = write_room(dir);
  for (const std::string bad : {"algorithms = madgwick", "mag_algorithm = mahony"}) {
    try {
      RunConfig::load(demo_ini("[particle_filter]\nenabled = true\nmap = " + map +
                               "\nstart_x_m = 0\nstart_y_m = 0\n" + bad + "\n"));
      ADD_FAILURE() << bad;
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("is not in [heading] algorithms"), std::string::npos)
          << e.what();
    }
  }
  try {
    RunConfig::load(demo_ini("[particle_filter]\nenabled = true\nmap = " + map + "\n"));
    ADD_FAILURE() << "init = pose without a start";
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("start_x_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RunConfig::load(demo_ini("[particle_filter]\nparticels = 5\n")),
               config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pipeline
