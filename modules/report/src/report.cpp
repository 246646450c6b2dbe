#include "spinpdr/report/report.h"

#include <algorithm>
#include <atomic>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include <Eigen/Eigenvalues>

#include "report_data.h"
#include "run_files.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/render/figures.h"

namespace spinpdr::report {
namespace {

// Rows of a track or a heading file that a figure reads at most (every k-th beyond): about
// 20 a pixel column, several hours of steps, and a report's memory that does not grow with
// the walk.
constexpr std::size_t kFigureRows = 20000;

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using detail::Batch;
using detail::RunEntry;

Json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::IoError(path, "cannot be opened");
  try {
    return Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw core::IoError(path, std::string("not valid JSON: ") + e.what());
  }
}

std::string string_or(const Json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// The runs of summary.json, or every sub-folder with a metrics.json when there is none.
Batch read_batch(const std::string& out, std::vector<std::string>& warnings) {
  Batch b;
  b.title = "spinpdr report: " + fs::path(out).lexically_normal().filename().string();
  const std::string summary = (fs::path(out) / "summary.json").string();
  if (!fs::exists(summary)) {
    warnings.push_back(summary + ": not found; reporting every " + out + "/*/metrics.json");
    std::vector<std::string> dirs;
    for (const auto& e : fs::directory_iterator(out))
      if (e.is_directory() && fs::exists(e.path() / "metrics.json"))
        dirs.push_back(e.path().filename().string());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& d : dirs) b.runs.push_back({d, d, "ok", "", std::nullopt, {}, {}});
    return b;
  }
  const Json j = read_json(summary);
  if (!j.is_object() || !j.contains("runs") || !j["runs"].is_array())
    throw core::IoError(summary, "has no \"runs\" array");
  if (j.contains("batch")) b.info = j["batch"];
  // Named after the batch's INI rather than the folder, so that a batch run in one go and
  // the merge of its shards give the same report.
  if (b.info.is_object() && b.info.contains("config") && b.info["config"].is_string())
    b.title = "spinpdr report: " + fs::path(b.info["config"].get<std::string>()).stem().string();
  for (std::size_t i = 0; i < j["runs"].size(); ++i) {
    const Json& r = j["runs"][i];
    if (!r.is_object() || !r.contains("name") || !r["name"].is_string())
      throw core::IoError(summary, "runs[" + std::to_string(i) + "] has no \"name\"");
    RunEntry e;
    e.name = r["name"].get<std::string>();
    e.dir = string_or(r, "dir", e.name);
    e.status = string_or(r, "status", "error");
    e.error = string_or(r, "error", e.status == "ok" ? "" : "no error recorded");
    b.runs.push_back(std::move(e));
  }
  return b;
}

class RunFigures {
 public:
  RunFigures(RunEntry& run, const std::string& out, const ReportOptions& options)
      : run_(run), out_(out), dir_((fs::path(out) / run.dir).string()), options_(options) {}
  void render_all();

 private:
  /// What one figure task makes: its figures and its notes, merged into run_ in task order.
  struct Made {
    std::vector<detail::FigureFile> figures;
    std::vector<std::string> notes;
  };
  std::string path(const std::string& file) const { return (fs::path(dir_) / file).string(); }
  bool exists(const std::string& file) const { return fs::exists(path(file)); }
  void add(Made& made, const std::string& file, const std::string& caption,
           const render::Image& image) const;
  /// Runs one figure; a missing or malformed input becomes a note, not a failed report.
  template <typename F>
  static void guarded(std::vector<std::string>& notes, const char* what, F&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      notes.push_back(std::string(what) + ": " + e.what());
    }
  }
  // Each reads the run's files and the members below, and changes nothing but `made`: the
  // figures are drawn at the same time.
  void map_figure(Made& made) const;
  void map_with_focus(Made& made, render::MapFigure& f, const detail::MapFocus& focus,
                      const std::string& grid) const;
  void heading_figure(Made& made) const;
  /// Drawn with the heading figure, from the headings it read.
  void heading_error_figure(Made& made, const render::HeadingFigure& heading) const;
  /// The ground truth's heading, or nothing when the run has no ground truth.
  std::optional<render::Series> truth_heading() const;
  void steps_figure(Made& made) const;
  void spin_figure(Made& made) const;
  void particle_figures(Made& made) const;

  RunEntry& run_;
  std::string out_, dir_;
  const ReportOptions& options_;
  std::vector<detail::AlgorithmStatus> algorithms_;
  std::optional<mrpt::maps::COccupancyGridMap2D> map_;
  double t0_s_ = 0.0, walk_start_s_ = 0.0;
};

void RunFigures::add(Made& made, const std::string& file, const std::string& caption,
                     const render::Image& image) const {
  detail::FigureFile f;
  f.file = (fs::path(run_.dir) / file).generic_string();
  f.caption = caption;
  f.alt = run_.name + ": " + caption;
  f.png = render::encode_png(image);
  f.width_px = image.width_px;
  f.height_px = image.height_px;
  io::write_file_atomically(path(file), f.png);
  made.figures.push_back(std::move(f));
}

// Runs every task, up to one a core at a time; what each makes goes to its own slot, so the
// result does not depend on which thread ran what, or when.
template <typename Task, typename Slot>
void run_tasks(const std::vector<Task>& tasks, std::vector<Slot>& slots) {
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(tasks.size());
  const auto work = [&] {
    for (std::size_t i; (i = next++) < tasks.size();) {
      try {
        tasks[i](slots[i]);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads =
      std::min<std::size_t>(tasks.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

void RunFigures::render_all() {
  // Strict: a metrics.json of another schema (an older spinpdr) is named with the key that
  // differs rather than drawn from guessed defaults.
  const std::string file = path("metrics.json");
  const Json j = read_json(file);
  try {
    run_.metrics = eval::run_metrics_from_json(j, file);
  } catch (const core::IoError& e) {
    throw core::IoError(file, std::string(e.what()).substr(file.size() + 2) +
                                  " (written by another spinpdr version?)");
  }
  const eval::RunMetrics& m = *run_.metrics;
  t0_s_ = m.t0_s;
  walk_start_s_ = m.walk_start_s;
  algorithms_ = detail::algorithms_of(m);
  const std::string map_path = string_or(m.particle, "map", "");
  if (!map_path.empty() && options_.map_loader) {
    guarded(run_.notes, "map", [&] {
      map_ = options_.map_loader(map_path);
      if (!map_) run_.notes.push_back(map_path + ": the map could not be loaded");
    });
  }
  // In the order of the report; the map, the largest, starts first.
  using Task = std::function<void(Made&)>;
  std::vector<Task> tasks;
  const auto figure = [&](const char* name, const char* what,
                          void (RunFigures::*draw)(Made&) const) {
    if (options_.render.enabled(name))
      tasks.push_back([this, what, draw](Made& made) {
        guarded(made.notes, what, [&] { (this->*draw)(made); });
      });
  };
  figure("map", "map figure", &RunFigures::map_figure);
  figure("heading", "heading figure", &RunFigures::heading_figure);
  figure("steps", "step figure", &RunFigures::steps_figure);
  figure("spin", "spin figure", &RunFigures::spin_figure);
  figure("particles", "particle figure", &RunFigures::particle_figures);
  std::vector<Made> made(tasks.size());
  run_tasks(tasks, made);
  for (auto& one : made) {
    for (auto& f : one.figures) run_.figures.push_back(std::move(f));
    for (auto& n : one.notes) run_.notes.push_back(std::move(n));
  }
}

void RunFigures::map_figure(Made& made) const {
  render::MapFigure f;
  f.title = run_.name + ": tracks";
  f.map = map_ ? &*map_ : nullptr;
  for (const auto& a : algorithms_)
    if (a.ok && options_.render.draws(a.name) && exists("track_" + a.name + ".txt")) {
      auto track = detail::read_track_thinned(path("track_" + a.name + ".txt"), kFigureRows);
      if (f.map) track = detail::placed_for_map(*run_.metrics, a.name, std::move(track));
      f.tracks.push_back({a.name, std::move(track)});
    }
  const std::string truth = run_.metrics->ground_truth.value_or("");
  if (!truth.empty()) {
    // The tracks start with the walk; so does the truth drawn beside them. At most 10 poses
    // a second: a 100 Hz truth of a long walk is not read into memory whole for a drawing.
    // Gathered in a deque, copied once: a growing vector was a tenth of this figure's time.
    io::TrackReader reader(truth);
    std::deque<core::TimedPose> walking;
    for (core::TimedPose p; reader.next(p);)
      if (p.t_s >= walk_start_s_ && (walking.empty() || p.t_s >= walking.back().t_s + 0.1))
        walking.push_back(p);
    f.ground_truth = core::Track(walking.begin(), walking.end());
  }
  const std::string waypoints = run_.metrics->waypoints.value_or("");
  if (!waypoints.empty()) f.waypoints = io::read_waypoints(waypoints);
  const auto focus =
      detail::map_focus(*run_.metrics, options_.render.map_algorithms,
                        [this](const std::string& n) { return options_.render.draws(n); });
  const std::string grid = f.map ? "on the map" : "metric grid";
  if (focus.algorithms.empty()) {
    add(made, "fig_map.png",
        "Tracks of every algorithm" + std::string(truth.empty() ? "" : ", ground truth in black") +
            (f.waypoints.empty() ? "" : ", waypoints with each track's error") + " (" + grid + ")",
        render::render_map(f, options_.render));
    return;
  }
  map_with_focus(made, f, focus, grid);
}

// What the map's caption says of the tracks cut at the view's edge: nothing when none is.
std::string exits_caption(std::size_t leaving) {
  if (leaving == 0) return "";
  if (leaving == 1) return "; the track that leaves the view ends in a diamond at its edge";
  return "; the " + std::to_string(leaving) +
         " tracks that leave the view end in diamonds at its edge";
}

// The figure a reader looks at to see where they walked: fitted to the truth and the tracks
// worth looking at, with one track's waypoint errors; every track in a small overview.
// `f` is drawn twice, with the focus and then as the overview, not copied: its tracks and
// ground truth are the run's largest reads.
void RunFigures::map_with_focus(Made& made, render::MapFigure& f, const detail::MapFocus& focus,
                                const std::string& grid) const {
  const std::string names = config::listed(focus.algorithms);
  const bool configured = !options_.render.map_algorithms.empty();
  // The overview would repeat the figure when every track is in focus anyway.
  const bool all_in = std::all_of(f.tracks.begin(), f.tracks.end(), [&](const auto& t) {
    return std::find(focus.algorithms.begin(), focus.algorithms.end(), t.name) !=
           focus.algorithms.end();
  });
  f.focus = focus.algorithms;
  f.waypoint_errors_for = f.waypoints.empty() ? "" : focus.best;
  std::size_t leaving = 0;
  const render::Image image = render::render_map(f, options_.render, &leaving);
  add(made, "fig_map.png",
      "Tracks of " + names +
          (configured ? " ([render] map_algorithms)"
                      : " (the reference and the best by " + focus.metric + ")") +
          (f.ground_truth ? ", ground truth in black" : "") +
          (f.waypoints.empty() || focus.best.empty()
               ? ""
               : ", waypoints with " + focus.best + "'s error") +
          exits_caption(leaving) + " (" + grid + ")",
      image);
  if (all_in) return;
  f.focus.clear();
  f.waypoint_errors_for = "";
  f.title = run_.name + ": every track";
  render::RenderOptions small = options_.render;
  small.width_px = std::max(480, options_.render.width_px / 2);
  small.height_px = std::max(320, options_.render.height_px / 2);
  add(made, "fig_map_all.png", "Overview: every algorithm's track (" + grid + ")",
      render::render_map(f, small));
}

std::optional<render::Series> RunFigures::truth_heading() const {
  const std::string truth = run_.metrics->ground_truth.value_or("");
  if (truth.empty()) return std::nullopt;
  // The `truth` algorithm's heading file is the ground truth's heading at the run's sample
  // times, in the run's folder; without it, the heading column of the ground truth itself.
  const auto* m = eval::find(run_.metrics->algorithms, "truth");
  if (m && m->ok && exists("heading_truth.txt")) {
    auto c = detail::read_columns_thinned(path("heading_truth.txt"), 2, kFigureRows);
    return render::Series{"truth", std::move(c[0]), std::move(c[1])};
  }
  render::Series s{"truth", {}, {}};
  for (const auto& p : detail::read_track_thinned(truth, kFigureRows)) {
    s.t_s.push_back(p.t_s);
    s.values.push_back(p.pose.phi());
  }
  return s;
}

void RunFigures::heading_figure(Made& made) const {
  render::HeadingFigure f;
  f.title = run_.name + ": heading";
  f.t0_s = t0_s_;
  f.truth_rad = truth_heading();
  // Without truth, the errors are against the reference algorithm: read even when not drawn.
  const std::string reference = f.truth_rad ? "" : detail::reference_algorithm(*run_.metrics);
  f.reference = reference;
  for (const auto& a : algorithms_) {
    if (!a.ok || !exists("heading_" + a.name + ".txt")) continue;
    if (!options_.render.draws(a.name) && a.name != reference) continue;
    if (f.truth_rad && a.name == "truth") continue;  // the ground truth's heading itself
    auto c = detail::read_columns_thinned(path("heading_" + a.name + ".txt"), 2, kFigureRows);
    f.headings_rad.push_back({a.name, std::move(c[0]), std::move(c[1])});
  }
  add(made, "fig_heading.png",
      "Heading against time of every algorithm, unwrapped" +
          std::string(f.truth_rad ? ", ground truth in black" : "") + " (the paper's Fig. 10)",
      render::render_heading(f, options_.render));
  heading_error_figure(made, f);
}

void RunFigures::heading_error_figure(Made& made, const render::HeadingFigure& heading) const {
  render::HeadingErrorFigure f;
  f.t0_s = t0_s_;
  f.headings_rad = heading.headings_rad;
  std::string against;
  if (heading.truth_rad) {
    f.reference_rad = *heading.truth_rad;
    f.reference_label = "ground truth";
    against = "the ground truth's";
  } else {
    const auto it = std::find_if(f.headings_rad.begin(), f.headings_rad.end(),
                                 [&](const auto& s) { return s.name == heading.reference; });
    if (heading.reference.empty() || it == f.headings_rad.end()) {
      made.notes.push_back(
          "heading error figure: no ground truth and no heading of the reference algorithm");
      return;
    }
    f.reference_rad = *it;
    f.reference_label = heading.reference;
    against = heading.reference + "'s, the run's reference algorithm ([heading] reference; " +
              "the run has no ground truth)";
  }
  f.title = run_.name + ": heading error against " + f.reference_label;
  add(made, "fig_heading_error.png",
      "Heading error against time: each algorithm's heading minus " + against +
          ", wrapped to (-180, 180] deg (the paper's Table 2 as a plot)",
      render::render_heading_error(f, options_.render));
}

void RunFigures::steps_figure(Made& made) const {
  render::StepSignalFigure f;
  f.title = run_.name + ": step detection";
  auto s = detail::read_columns(path("step_signal.txt"), 3);
  f.t_s = std::move(s[0]);
  f.acc_lp_mps2 = std::move(s[1]);
  f.threshold_mps2 = std::move(s[2]);
  auto steps = detail::read_csv_columns(path("steps.csv"), 3);
  f.peak_t_s = std::move(steps[0]);
  f.peak_mps2 = std::move(steps[2]);
  f.t0_s = t0_s_;
  const double window = options_.render.step_window_s;
  if (window > 0.0) {
    f.from_s = walk_start_s_;
    f.to_s = walk_start_s_ + window;
  }
  add(made, "fig_steps.png",
      "Low-passed |a| with the detected steps and the threshold (the paper's Fig. 8)" +
          std::string(window > 0.0 ? ", the first " + std::to_string(static_cast<int>(window)) +
                                         " s of walking"
                                   : ""),
      render::render_step_signal(f, options_.render));
}

Eigen::Matrix2d matrix_of(const Json& j) {
  Eigen::Matrix2d m;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c) m(r, c) = j.at(r).at(c).get<double>();
  return m;
}

void RunFigures::spin_figure(Made& made) const {
  const Json& cal = run_.metrics->calibration;
  if (!exists("spin_field.txt")) throw core::IoError(path("spin_field.txt"), "not found");
  render::SpinFieldFigure f;
  f.title = run_.name + ": spin calibration";
  const auto c = detail::read_columns(path("spin_field.txt"), 3);
  for (std::size_t i = 0; i < c[0].size(); ++i) f.raw_uT.emplace_back(c[1][i], c[2][i]);
  f.fitted = string_or(cal, "status", "") == "ok" && cal.contains("A") && cal["A"].is_array();
  if (f.fitted) {
    f.centre_uT = {cal.at("center").at(0).get<double>(), cal.at("center").at(1).get<double>()};
    f.A_per_uT2 = matrix_of(cal["A"]);
    f.radius_uT = cal.at("radius").get<double>();
    const Json* soft = nullptr;
    // const: the other figures read it at the same time
    const Json& d = run_.metrics->diagnostics;
    if (d.is_object() && d.contains("spin_soft_iron") && d["spin_soft_iron"].is_array())
      soft = &d["spin_soft_iron"];
    // soft_iron = radius A^(1/2) (magcal's EllipseFit) where an older run did not record it.
    f.soft_iron =
        soft ? matrix_of(*soft)
             : Eigen::Matrix2d(
                   f.radius_uT *
                   Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(f.A_per_uT2).operatorSqrt());
  }
  if (f.raw_uT.empty() && !f.fitted) return;  // no spin in this recording: nothing to show
  add(made, "fig_spin.png",
      f.fitted ? "Horizontal field of the spin before calibration with the fitted ellipse, and "
                 "after with the calibrated circle (the paper's Fig. 9)"
               : "Horizontal field of the spin (the ellipse fit failed: " +
                     string_or(cal, "error", "no fit") + ")",
      render::render_spin_field(f, options_.render));
}

void RunFigures::particle_figures(Made& made) const {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("particles_", 0) == 0 && e.path().extension() == ".txt") files.push_back(n);
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const std::string algo = file.substr(10, file.size() - 14);
    guarded(made.notes, file.c_str(), [&] {
      render::ParticleFigure f;
      f.title = run_.name + ": particle filter on " + algo;
      f.t0_s = t0_s_;
      f.map = map_ ? &*map_ : nullptr;
      f.snapshots =
          render::pick_snapshots(detail::read_particles(path(file)),
                                 static_cast<std::size_t>(options_.render.particle_snapshots));
      for (const char* suffix : {"_pf.txt", ".txt"})
        if (f.track.empty() && exists("track_" + algo + suffix))
          f.track = io::read_track(path("track_" + algo + suffix));
      add(made, "fig_particles_" + algo + ".png",
          "Particle clouds of the particle filter on " + algo + " at " +
              std::to_string(f.snapshots.size()) + " moments",
          render::render_particles(f, options_.render));
    });
  }
}

void collect_algorithms(Batch& b) {
  for (const auto& r : b.runs) {
    if (!r.metrics) continue;
    for (const auto& a : detail::algorithms_of(*r.metrics))
      if (std::find(b.algorithms.begin(), b.algorithms.end(), a.name) == b.algorithms.end())
        b.algorithms.push_back(a.name);
  }
}

}  // namespace

ReportResult write_report(const std::string& out, const ReportOptions& options) {
  if (!fs::is_directory(out)) throw core::IoError(out, "is not a folder");
  ReportResult result;
  Batch b = read_batch(out, result.warnings);
  for (auto& run : b.runs) {
    if (run.status != "ok") {
      ++result.runs_failed;
      continue;
    }
    ++result.runs_ok;
    RunFigures figures(run, out, options);
    try {
      figures.render_all();
    } catch (const std::exception& e) {
      run.notes.push_back(e.what());
    }
    for (const auto& n : run.notes) result.warnings.push_back(run.name + ": " + n);
    for (const auto& f : run.figures) result.figures.push_back((fs::path(out) / f.file).string());
  }
  collect_algorithms(b);
  const auto tables = detail::report_tables(b);
  io::write_file_atomically((fs::path(out) / "report.md").string(),
                            detail::markdown_page(b, tables));
  io::write_file_atomically((fs::path(out) / "report.html").string(), detail::html_page(b, tables));
  return result;
}

ReportResult write_report(const std::string& out, const render::RenderOptions& options) {
  ReportOptions o;
  o.render = options;
  return write_report(out, o);
}

}  // namespace spinpdr::report
