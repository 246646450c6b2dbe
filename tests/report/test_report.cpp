// write_report on a real batch: figures, the paper's tables, failed runs, determinism.
#include "spinpdr/report/report.h"

#include <gtest/gtest.h>
#include <mrpt/system/string_utils.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

#include "report_fixture.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/render/image.h"
#include "test_support.h"

namespace spinpdr::report {
namespace {

namespace fs = std::filesystem;
using test::ReportBatch;

render::RenderOptions small() {
  render::RenderOptions o;
  o.width_px = 640;
  o.height_px = 480;
  return o;
}

std::string fixed(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(Report, RealBatchFiguresTablesAndFailedRun) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  const auto r = write_report(out, small());
  EXPECT_EQ(r.runs_ok, 2);
  EXPECT_EQ(r.runs_failed, 1);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  // map, its overview, heading, heading error, steps, spin for each good run; no particle
  // filter ran.
  ASSERT_EQ(r.figures.size(), 12u);
  for (const char* run : {"loop_a", "loop_b"})
    for (const char* fig : {"fig_map.png", "fig_heading.png", "fig_heading_error.png",
                            "fig_steps.png", "fig_spin.png"}) {
      const std::string path = out + "/" + run + "/" + fig;
      ASSERT_TRUE(fs::exists(path)) << path;
      const auto img = render::decode_png(test::read_bytes(path));
      EXPECT_EQ(img.width_px, 640);
      EXPECT_EQ(img.height_px, 480);
    }
  // The overview of every track is half the size, but no smaller than a figure can be.
  const auto overview = render::decode_png(test::read_bytes(out + "/loop_a/fig_map_all.png"));
  EXPECT_EQ(overview.width_px, 480);
  EXPECT_EQ(overview.height_px, 320);
  EXPECT_FALSE(fs::exists(out + "/broken"));

  const std::string html = test::read_bytes(out + "/report.html");
  const std::string md = test::read_bytes(out + "/report.md");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0), 0u);
  EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
  EXPECT_NE(html.find("<title>spinpdr report: batch</title>"), std::string::npos);
  EXPECT_EQ(occurrences(html, "<img "), 12u);
  EXPECT_EQ(occurrences(html, "src=\"data:image/png;base64,"), 12u);
  EXPECT_EQ(occurrences(html, " alt=\"loop_"), 12u);
  EXPECT_EQ(html.find("src=\"loop_"), std::string::npos);  // self-contained: nothing linked
  // The failed run is listed with its error, escaped, and without figures.
  EXPECT_NE(html.find("error: /data/broken.rawlog: not an MRPT rawlog &lt;truncated&gt;"),
            std::string::npos);
  EXPECT_NE(md.find("**error:** /data/broken.rawlog: not an MRPT rawlog <truncated>"),
            std::string::npos);
  EXPECT_EQ(html.find("alt=\"broken"), std::string::npos);
  EXPECT_NE(md.find("![loop_a: Tracks of spincal, "), std::string::npos);
  EXPECT_NE(md.find("](loop_b/fig_spin.png)"), std::string::npos);

  // The first embedded image is loop_a's map, byte for byte.
  const auto start = html.find("base64,") + 7;
  std::vector<std::uint8_t> bytes;
  ASSERT_TRUE(mrpt::system::decodeBase64(html.substr(start, html.find('"', start) - start), bytes));
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), test::read_bytes(out + "/loop_a/fig_map.png"));

  // Table 2 and Table 3 rows, cell by cell from metrics.json, one column per algorithm.
  const auto m = ReportBatch::get().metrics("loop_a");
  std::string t2 = "| loop_a |", t3 = "| loop_a | " + fixed(m["walked_distance_m"], 1) + " |",
              header = "| run |";
  for (const auto& [name, a] : m["algorithms"].items()) {
    header += " " + name + " |";
    t2 += " " + fixed(a["heading_vs_reference_rad"].get<double>() * 180.0 / M_PI, 2) + " |";
    t3 += " " + fixed(a["closure_error_m"], 2) + " m (" + fixed(a["closure_pct"], 2) + " %) |";
  }
  EXPECT_NE(md.find(header + "\n"), std::string::npos) << header;
  EXPECT_NE(md.find(t2 + "\n"), std::string::npos) << t2 << "\n" << md;
  EXPECT_NE(md.find(t3 + "\n"), std::string::npos) << t3;
  EXPECT_NE(md.find("| broken | error |"), std::string::npos);
  // spincal is the reference: its own difference is zero.
  EXPECT_NE(md.find("| loop_a | 0.00 |"), std::string::npos);
  EXPECT_NE(html.find("<th scope=\"col\">mahony</th>"), std::string::npos);
}

// The caption of the figure of `file` in report.md, or "" when there is none.
std::string caption_of(const std::string& md, const std::string& file) {
  const auto link = md.find("](" + file + ")\n\n");
  if (link == std::string::npos) return "";
  const auto start = link + file.size() + 5;
  return md.substr(start, md.find('\n', start) - start);
}

TEST(Report, HeadingErrorFigureBesideTheHeadingOneSaysItIsAgainstTheTruth) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto o = small();
  o.figures = {"heading", "spin"};
  const auto r = write_report(out, o);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  // In report order: heading, then its error figure, then the spin figure.
  ASSERT_EQ(r.figures.size(), 6u);
  EXPECT_EQ(r.figures[0], out + "/loop_a/fig_heading.png");
  EXPECT_EQ(r.figures[1], out + "/loop_a/fig_heading_error.png");
  const std::string md = test::read_bytes(out + "/report.md");
  const std::string caption = caption_of(md, "loop_a/fig_heading_error.png");
  EXPECT_NE(caption.find("minus the ground truth's, wrapped to (-180, 180] deg"), std::string::npos)
      << md;
  EXPECT_NE(caption_of(md, "loop_a/fig_heading.png").find("ground truth in black"),
            std::string::npos)
      << md;
  const std::string html = test::read_bytes(out + "/report.html");
  EXPECT_NE(html.find("<figcaption>Heading error against time: each algorithm&#39;s heading minus "
                      "the ground truth&#39;s"),
            std::string::npos);
}

TEST(Report, WithoutGroundTruthTheHeadingErrorIsAgainstTheReferenceAlgorithm) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_a");
  m["ground_truth"] = nullptr;
  test::write_bytes(out + "/loop_a/metrics.json", m.dump(2));
  auto o = small();
  o.figures = {"heading"};
  const auto r = write_report(out, o);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  const std::string md = test::read_bytes(out + "/report.md");
  const std::string caption = caption_of(md, "loop_a/fig_heading_error.png");
  // paper_chest.ini: [heading] reference = spincal.
  EXPECT_NE(caption.find("minus spincal's, the run's reference algorithm"), std::string::npos)
      << md;
  EXPECT_EQ(caption_of(md, "loop_a/fig_heading.png").find("ground truth"), std::string::npos);
  EXPECT_NE(caption_of(md, "loop_b/fig_heading_error.png").find("the ground truth's"),
            std::string::npos);
  // Without a reference heading either, a note instead of the figure.
  m["algorithms"]["spincal"]["status"] = "error";
  m["algorithms"]["spincal"]["error"] = "no fit";
  for (auto& [name, a] : m["algorithms"].items()) a["heading_vs_reference_rad"] = nullptr;
  test::write_bytes(out + "/loop_a/metrics.json", m.dump(2));
  const auto r2 = write_report(out, o);
  // (the first report's PNG stays on disk; the page no longer shows it)
  EXPECT_EQ(caption_of(test::read_bytes(out + "/report.md"), "loop_a/fig_heading_error.png"), "");
  ASSERT_EQ(r2.warnings.size(), 1u);
  EXPECT_NE(r2.warnings[0].find("loop_a: heading error figure: no ground truth"), std::string::npos)
      << r2.warnings[0];
}

TEST(Report, SameBatchSameBytes) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  write_report(out, small());
  const std::string html = test::read_bytes(out + "/report.html");
  const std::string png = test::read_bytes(out + "/loop_b/fig_heading.png");
  write_report(out, small());
  EXPECT_EQ(test::read_bytes(out + "/report.html"), html);
  EXPECT_EQ(test::read_bytes(out + "/loop_b/fig_heading.png"), png);
  // loop_a and loop_b are the same walk: their figures differ only in the title.
  EXPECT_NE(test::read_bytes(out + "/loop_a/fig_heading.png"), png);
}

TEST(Report, FigureSelectionAndSize) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto o = small();
  o.figures = {"spin"};
  o.width_px = 500;
  const auto r = write_report(out, o);
  ASSERT_EQ(r.figures.size(), 2u);
  EXPECT_EQ(render::decode_png(test::read_bytes(r.figures[0])).width_px, 500);
  EXPECT_FALSE(fs::exists(out + "/loop_a/fig_map.png"));
}

TEST(Report, MapLoaderGetsTheMetricsPath) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_a");
  m["map"] = "/maps/floor.yaml";
  test::write_bytes(out + "/loop_a/metrics.json", m.dump(2));
  ReportOptions o;
  o.render = small();
  o.render.figures = {"map"};
  std::vector<std::string> asked;
  o.map_loader = [&](const std::string& path) -> std::optional<mrpt::maps::COccupancyGridMap2D> {
    asked.push_back(path);
    mrpt::maps::COccupancyGridMap2D grid(-200.0f, 200.0f, -200.0f, 200.0f, 1.0f);
    grid.fill(0.0f);  // all occupied: the plot's background turns black
    return grid;
  };
  const auto r = write_report(out, o);
  ASSERT_EQ(asked, std::vector<std::string>{"/maps/floor.yaml"});
  const std::string html = test::read_bytes(out + "/report.html");
  EXPECT_NE(html.find("(on the map)"), std::string::npos);
  EXPECT_NE(html.find("(metric grid)"), std::string::npos);  // loop_b has no map
  const auto img = render::decode_png(test::read_bytes(out + "/loop_a/fig_map.png"));
  EXPECT_EQ(img.at(100, 60), (render::Rgb{0, 0, 0}));  // just inside the plot's top left
  const auto plain = render::decode_png(test::read_bytes(out + "/loop_b/fig_map.png"));
  EXPECT_EQ(plain.at(100, 60), (render::Rgb{255, 255, 255}));

  // Without a loader the map is not loaded at all, and the run is still drawn.
  o.map_loader = nullptr;
  EXPECT_EQ(write_report(out, o).figures.size(), 4u);  // map and overview per run
}

TEST(Report, ParticleSnapshotsBecomeAFigure) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  std::ostringstream p;
  // The format the particle stage writes (modules/pipeline/src/particle_stage.cpp).
  p << "# snapshot t_s x_m y_m phi_rad weight\n" << std::setprecision(12);
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 50; ++i)
      p << k << ' ' << 1700000010.0 + 10 * k << ' ' << 5 * k + 0.02 * i << ' ' << 0.01 * i
        << " 0 0.02\n";
  test::write_bytes(out + "/loop_a/particles_spincal.txt", p.str());
  test::write_bytes(out + "/loop_b/particles_spincal.txt", "0 1 2 3 4 5\n0 1 2 x 4 5\n");
  auto o = small();
  o.figures = {"particles"};
  const auto r = write_report(out, o);
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_TRUE(fs::exists(out + "/loop_a/fig_particles_spincal.png"));
  ASSERT_EQ(r.warnings.size(), 1u);
  // A malformed file is named with its line, and the report is still written.
  EXPECT_NE(r.warnings[0].find("loop_b/particles_spincal.txt:2"), std::string::npos)
      << r.warnings[0];
  EXPECT_NE(test::read_bytes(out + "/report.html").find("particles_spincal.txt:2"),
            std::string::npos);
}

TEST(Report, MissingRunFilesAreWarningsNotFailures) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  fs::remove(out + "/loop_b/step_signal.txt");
  fs::remove_all(out + "/loop_a");
  const auto r = write_report(out, small());
  EXPECT_EQ(r.figures.size(), 5u);  // loop_b without its step figure
  std::string all;
  for (const auto& w : r.warnings) all += w + "\n";
  EXPECT_NE(all.find("loop_a/metrics.json: cannot be opened"), std::string::npos) << all;
  EXPECT_NE(all.find("loop_b/step_signal.txt: cannot be opened"), std::string::npos) << all;
}

TEST(Report, AMetricsFileOfAnotherSchemaIsNamedWithItsKey) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_a");
  m.erase("walk_start_s");
  test::write_bytes(out + "/loop_a/metrics.json", m.dump(2));
  const auto r = write_report(out, small());
  std::string all;
  for (const auto& w : r.warnings) all += w + "\n";
  EXPECT_NE(all.find("loop_a/metrics.json: \"walk_start_s\" is missing"), std::string::npos) << all;
  EXPECT_NE(all.find("another spinpdr version"), std::string::npos) << all;
  // The other run is drawn and its tables filled; loop_a's cells say nothing was read.
  const std::string md = test::read_bytes(out + "/report.md");
  EXPECT_TRUE(fs::exists(out + "/loop_b/fig_map.png"));
  EXPECT_FALSE(fs::exists(out + "/loop_a/fig_map.png"));
  EXPECT_NE(md.find("| loop_b |"), std::string::npos) << md;
}

TEST(Report, AnOpenWalkShowsNoClosureButItsFinalError) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_b");
  m["closed"] = false;
  m["closed_why"] = "[evaluation] closed = false";
  m["algorithms"]["spincal"]["final_error_m"] = 1.25;
  test::write_bytes(out + "/loop_b/metrics.json", m.dump(2));
  auto o = small();
  o.figures = {"map"};
  write_report(out, o);
  const std::string md = test::read_bytes(out + "/report.md");
  const auto row = md.find("| loop_b | ", md.find("Table 3"));
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_NE(line.find("n/a (not a loop); final 1.25 m"), std::string::npos) << line;
  EXPECT_EQ(line.find(" m ("), std::string::npos) << line;  // no closure figure at all
}

TEST(Report, EachRunShowsItsWarningsAndWhyAnAlgorithmGaveNoTrack) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_a");
  m["warnings"] = {"loop_a: gravity lies along +y (90 deg from up_axis = +x): write up_axis = +y"};
  m["algorithms"]["magnetic"]["status"] = "error";
  m["algorithms"]["magnetic"]["error"] = "no heading <estimate>";
  test::write_bytes(out + "/loop_a/metrics.json", m.dump(2));
  auto o = small();
  o.figures = {"map"};
  write_report(out, o);
  const std::string md = test::read_bytes(out + "/report.md");
  EXPECT_NE(md.find("- loop_a: gravity lies along +y"), std::string::npos) << md;
  EXPECT_NE(md.find("- magnetic gave no track: no heading <estimate>"), std::string::npos) << md;
  const std::string html = test::read_bytes(out + "/report.html");
  EXPECT_NE(html.find("<li>magnetic gave no track: no heading &lt;estimate&gt;</li>"),
            std::string::npos);
}

// A walk with a ground truth: the map figure is fitted to the reference and the two best by
// ATE, says so, and an overview holds every track.
TEST(Report, TheMapFigureShowsTheReferenceAndTheBestTracks) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto o = small();
  o.figures = {"map"};
  write_report(out, o);
  const auto m = eval::run_metrics_from_json(ReportBatch::get().metrics("loop_a"), "m");
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [name, a] : m.algorithms)
    if (a.ok && name != "truth" && a.ate_rmse_m) ranked.emplace_back(*a.ate_rmse_m, name);
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> best;
  for (const auto& [v, n] : ranked)
    if (n != "spincal" && best.size() < 2) best.push_back(n);
  const std::string md = test::read_bytes(out + "/report.md");
  const std::string caption = "Tracks of spincal, " + best[0] + " and " + best[1] +
                              " (the reference and the best by ATE), ground truth in black";
  EXPECT_NE(md.find(caption), std::string::npos) << caption << "\n" << md;
  EXPECT_NE(md.find("](loop_a/fig_map_all.png)\n\nOverview: every algorithm's track"),
            std::string::npos);
  // Chosen by [render] map_algorithms instead.
  o.map_algorithms = {"fused", "madgwick"};
  write_report(out, o);
  EXPECT_NE(test::read_bytes(out + "/report.md")
                .find("Tracks of fused and madgwick ([render] map_algorithms)"),
            std::string::npos);
  // With every track listed, the overview would repeat the figure: there is none. With one
  // of them swapped for an algorithm the run did not run (as many names), there is again.
  std::vector<std::string> every;
  for (const auto& [name, a] : m.algorithms)
    if (a.ok) every.push_back(name);
  o.map_algorithms = every;
  write_report(out, o);
  EXPECT_EQ(test::read_bytes(out + "/report.md").find("fig_map_all.png"), std::string::npos);
  ASSERT_EQ(eval::find(m.algorithms, "gridded"), nullptr);  // paper_chest.ini does not run it
  o.map_algorithms.back() = "gridded";
  write_report(out, o);
  EXPECT_NE(test::read_bytes(out + "/report.md").find("](loop_a/fig_map_all.png)"),
            std::string::npos);
}

// Table 1 first: a row per run, from its metrics.json; the failed run says so and no more.
TEST(Report, Table1ListsTheRunsWithTheirRecordingTruthAndReference) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  write_report(out, small());
  const std::string md = test::read_bytes(out + "/report.md");
  const auto m = ReportBatch::get().metrics("loop_a");
  const auto t1 = md.find("## Table 1: the runs");
  ASSERT_NE(t1, std::string::npos) << md;
  EXPECT_LT(t1, md.find("## Table 2")) << "the overview comes first";
  EXPECT_NE(md.find("| run | status | recording | duration [s] | walked [m] | loop | truth | "
                    "reference | warnings |"),
            std::string::npos)
      << md;
  const std::string row = "| loop_a | ok | " +
                          fs::path(m["rawlog"].get<std::string>()).filename().string() + " | " +
                          fixed(m["duration_s"], 1) + " | " + fixed(m["walked_distance_m"], 1) +
                          " (ground truth) | yes | ground truth | spincal | " +
                          std::to_string(m["warnings"].size()) + " |";
  EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  EXPECT_NE(md.find("| broken | error | - |"), std::string::npos) << md;
}

// Each run's own table: every algorithm with its status, steps, distance, closure and ATE,
// and no column that no algorithm has a figure in.
TEST(Report, EachRunHasATableOfEveryAlgorithm) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_b");
  m["algorithms"]["magnetic"]["status"] = "error";
  m["algorithms"]["magnetic"]["error"] = "no heading";
  test::write_bytes(out + "/loop_b/metrics.json", m.dump(2));
  auto o = small();
  o.figures = {"map"};
  write_report(out, o);
  const std::string md = test::read_bytes(out + "/report.md");
  const auto at = md.find("### loop_b");
  ASSERT_NE(at, std::string::npos);
  const std::string run = md.substr(at);
  EXPECT_NE(run.find("| algorithm | status | steps | distance [m] | closure | ATE [m] | "
                     "final error [m] | calibration |"),
            std::string::npos)
      << run;
  EXPECT_EQ(run.find("waypoint p75"), std::string::npos) << "no waypoints in this run";
  const auto& a = m["algorithms"]["spincal"];
  const std::string spincal = "| spincal | ok | " + std::to_string(a["steps"].get<int>()) + " | " +
                              fixed(a["distance_m"], 1) + " | " + fixed(a["closure_error_m"], 2) +
                              " m (" + fixed(a["closure_pct"], 2) + " %) | " +
                              fixed(a["ate_rmse_m"], 2) + " | ";
  EXPECT_NE(run.find(spincal), std::string::npos) << spincal << "\n" << run;
  EXPECT_NE(run.find("| magnetic | error | "), std::string::npos) << run;
  const std::string html = test::read_bytes(out + "/report.html");
  EXPECT_NE(html.find("<figcaption>loop_b: every algorithm</figcaption>\n<div class=\"wide\">"),
            std::string::npos);
}

// Table 2 is empty for a run whose reference gave no track: the note under it says why.
TEST(Report, Table2SaysWhyARunHasNoHeadingDifferences) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  auto m = ReportBatch::get().metrics("loop_b");
  m["algorithms"]["spincal"]["status"] = "error";
  m["algorithms"]["spincal"]["error"] = "no spin found";
  for (auto& [name, a] : m["algorithms"].items()) a["heading_vs_reference_rad"] = nullptr;
  test::write_bytes(out + "/loop_b/metrics.json", m.dump(2));
  auto a_only = ReportBatch::get().metrics("loop_a");
  a_only["heading_reference"] = nullptr;
  test::write_bytes(out + "/loop_a/metrics.json", a_only.dump(2));
  auto o = small();
  o.figures = {"map"};
  write_report(out, o);
  const std::string md = test::read_bytes(out + "/report.md");
  const auto t2 = md.find("## Table 2");
  const auto t3 = md.find("## Table 3");
  ASSERT_LT(t2, t3);
  const std::string table2 = md.substr(t2, t3 - t2);
  EXPECT_NE(table2.find("- loop_b: the reference, spincal, gave no track (no spin found)"),
            std::string::npos)
      << table2;
  EXPECT_NE(table2.find("- loop_a: the reference algorithm ([heading] reference) was not run"),
            std::string::npos)
      << table2;
}

TEST(Report, WithoutSummaryEveryRunFolderIsReported) {
  test::TempDir dir;
  const std::string out = ReportBatch::get().copy_to(dir);
  fs::remove(out + "/summary.json");
  const auto r = write_report(out, small());
  EXPECT_EQ(r.runs_ok, 2);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("summary.json: not found"), std::string::npos);
}

TEST(Report, BadSummaryNamesTheFile) {
  test::TempDir dir;
  test::write_bytes(dir.file("summary.json"), "{\"runs\": [ {\"name\": \"a\" ");
  try {
    write_report(dir.path().string(), small());
    FAIL() << "no error";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: not valid JSON"), std::string::npos)
        << e.what();
  }
  test::write_bytes(dir.file("summary.json"), "{\"batch\": {}}");
  EXPECT_THROW(write_report(dir.path().string(), small()), core::IoError);
  EXPECT_THROW(write_report(dir.file("nothing"), small()), core::IoError);
}

}  // namespace
}  // namespace spinpdr::report
