#include "office_study.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"

namespace spinpdr::mapmatch {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SPINPDR_SOURCE_DIR;

// The run configuration: paper_chest.ini (the chest mount the scenario simulates) with the paper's
// heading only, the known errors injected, and the filter on the scenario's map.
pipeline::RunConfig run_config(const study::SimReport& sim, const sim::Scenario& sc,
                               const OfficeStudyOptions& o, bool uniform, bool kld = false,
                               bool filter = true) {
  auto ini = config::Ini::load(kSource + "/config_ini/paper_chest.ini");
  const auto set = [&](const char* section, const char* key, const std::string& v) {
    ini.set(section, key, v, "office_study");
  };
  set("input", "rawlog", sim.files.rawlog);
  set("input", "ground_truth", sim.files.ground_truth);
  set("input", "true_steps", sim.files.steps);
  set("heading", "algorithms", o.algorithm);
  set("perturb", "heading_bias_deg", std::to_string(o.heading_bias_deg));
  set("perturb", "step_scale", std::to_string(o.step_scale));
  set("particle_filter", "enabled", "true");
  set("particle_filter", "map", sc.route.map_path);
  set("particle_filter", "algorithms", o.algorithm);
  set("particle_filter", "particles",
      std::to_string(uniform ? o.particles_uniform : o.particles_pose));
  set("particle_filter", "seed", std::to_string(sc.seed));
  // The walk starts where the route does: the scenario's first stop (the person knows where
  // they started, not the exact spot the step detector first fires).
  set("particle_filter", "start_x_m", std::to_string(sc.route.stops_m.front().x()));
  set("particle_filter", "start_y_m", std::to_string(sc.route.stops_m.front().y()));
  if (o.study_noise) {
    set("particle_filter", "start_spread_m", "1.0");
    set("particle_filter", "bias_spread_deg", "8");
    set("particle_filter", "scale_spread", "0.12");
    // Chosen on seeds 1-3 of this study, and the defaults since issue 24 (set here all the
    // same, so that the study's figures do not move with the defaults).
    set("particle_filter", "heading_sigma_deg", "1");
    set("particle_filter", "length_sigma", "0.03");
    set("particle_filter", "bias_walk_deg", "0.05");
    set("particle_filter", "scale_walk", "0.001");
  }
  if (uniform) {
    set("particle_filter", "init", "uniform");
    // Every 20th step on the 400-step walk: one snapshot at step 60, the goal's deadline.
    set("particle_filter", "snapshots", "21");
  }
  if (kld) {
    set("particle_filter", "kld", "true");
    set("particle_filter", "max_particles", std::to_string(o.particles_uniform));
  }
  for (const auto& [key, value] : o.filter_keys) set("particle_filter", key.c_str(), value);
  if (!filter) set("particle_filter", "enabled", "false");
  return pipeline::RunConfig::load(ini);
}

long convergence_step(const core::Track& estimate, const core::Track& truth, double within_m) {
  long last_bad = -1;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    const auto t = eval::interpolate(truth, estimate[k].t_s);
    if (!t || std::hypot(estimate[k].pose.x() - t->x(), estimate[k].pose.y() - t->y()) > within_m)
      last_bad = static_cast<long>(k);
  }
  // Only when it then stays for 20 steps or more: a last-moment hit is not localisation.
  return last_bad + 1 + 20 < static_cast<long>(estimate.size()) ? last_bad + 1 : -1;
}

// From particles_<algo>.txt: the snapshot nearest `step` among the `count` that the pipeline
// spreads evenly over the run's `steps`: its step and the share of its weight within
// `within_m` of the truth (NaN without it).
std::pair<long, double> weight_near_truth(const std::string& path, std::size_t steps, int count,
                                          long step, const core::Track& truth, double within_m) {
  long pick = -1, picked_step = -1;
  for (int i = 0; i < count; ++i) {
    const long at = std::lround(static_cast<double>(i) * static_cast<double>(steps) / (count - 1));
    if (pick < 0 || std::abs(at - step) < std::abs(picked_step - step)) {
      pick = i;
      picked_step = at;
    }
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  double near = 0.0, total = 0.0;
  long index = 0;
  double t = 0, x = 0, y = 0, phi = 0, w = 0;
  while (in >> index >> t >> x >> y >> phi >> w) {
    if (index != pick) continue;
    const auto p = eval::interpolate(truth, t);
    total += w;
    if (p && std::hypot(x - p->x(), y - p->y()) <= within_m) near += w;
  }
  return {picked_step, total > 0.0 ? near / total : std::numeric_limits<double>::quiet_NaN()};
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The filter's own view of a run (its confidence sidecar and converged_step) against the truth.
OwnJudgement judge(const std::string& out_dir, const std::string& algorithm,
                   const nlohmann::ordered_json& metrics, const core::Track& truth, double false_m,
                   double cpu_s) {
  OwnJudgement j;
  j.cpu_s = cpu_s;
  const auto& c = metrics["algorithms"][algorithm + "_pf"]["converged_step"];
  j.converged_step = c.is_number() ? c.get<long>() : -1;
  const auto mean = io::read_track(out_dir + "/track_" + algorithm + "_pf.txt");
  std::ifstream in(out_dir + "/track_" + algorithm + "_pf.confidence.txt");
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::vector<std::string> tok{std::istream_iterator<std::string>(f), {}};
    if (tok.size() < 13 || k >= mean.size()) break;
    j.particles.push_back(std::stoul(tok[2]));
    const auto t = eval::interpolate(truth, mean[k].t_s);
    const bool off =
        t && std::hypot(mean[k].pose.x() - t->x(), mean[k].pose.y() - t->y()) > false_m;
    j.false_steps += tok[12] == "1" && off;
    ++k;
  }
  return j;
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

std::string step_or_never(long step) {
  return step < 0 ? std::string("never") : std::to_string(step);
}

// The errors of the heading track `track` against the truth, in [perturb]'s terms (OfficeSeed).
std::pair<double, double> track_errors(const core::Track& track, const core::Track& truth,
                                       double true_distance_m) {
  double s = 0.0, c = 0.0;
  for (std::size_t k = 1; k < track.size(); ++k)
    if (const auto t = eval::interpolate(truth, track[k].t_s)) {
      const double e = track[k].pose.phi() - t->phi();
      s += std::sin(e);
      c += std::cos(e);
    }
  return {eval::path_length_m(track) / true_distance_m, std::atan2(s, c) * 180.0 / M_PI};
}

}  // namespace

double OfficeSeed::ate(const std::string& suffix) const {
  const auto& m = pose_run["algorithms"];
  const std::string a = algorithm + suffix;
  return m.contains(a) && m[a]["ate_rmse_m"].is_number() ? m[a]["ate_rmse_m"].get<double>()
                                                         : std::numeric_limits<double>::quiet_NaN();
}

long OfficeSeed::wall_crossings(const std::string& suffix) const {
  const auto& m = pose_run["algorithms"];
  const std::string a = algorithm + suffix;
  return m.contains(a) && m[a].contains("wall_crossings") ? m[a]["wall_crossings"].get<long>() : -1;
}

std::vector<OfficeSeed> run_office_study(const OfficeStudyOptions& o, const std::string& work_dir) {
  fs::create_directories(work_dir);
  std::vector<OfficeSeed> out;
  for (const auto seed : o.seeds) {
    auto sc = sim::load_scenario_file(o.scenario);
    sc.seed = seed;
    const std::string prefix = (fs::path(work_dir) / ("office" + std::to_string(seed))).string();
    const auto sim = study::write_simulation(sc, prefix, {1, "IMU"});
    OfficeSeed r;
    r.seed = seed;
    r.algorithm = o.algorithm;
    const std::string track = "/track_" + o.algorithm + "_pf";
    const auto truth = io::read_track(sim.files.ground_truth);
    double c0 = process_cpu_s();
    const auto pose = pipeline::run(run_config(sim, sc, o, false), work_dir + "/pose");
    r.pose_run = eval::to_json(pose.metrics);
    r.pose_own =
        judge(pose.out_dir, o.algorithm, r.pose_run, truth, o.false_m, process_cpu_s() - c0);
    r.pose_smooth = io::read_track(pose.out_dir + track + "_smooth.txt");
    std::tie(r.truth_step_scale, r.truth_heading_bias_deg) =
        track_errors(io::read_track(pose.out_dir + "/track_" + o.algorithm + ".txt"), truth,
                     eval::path_length_m(truth));
    r.pose_settled_step =
        convergence_step(io::read_track(pose.out_dir + track + ".txt"), truth, o.converged_m);
    c0 = process_cpu_s();
    const auto uniform = pipeline::run(run_config(sim, sc, o, true), work_dir + "/uniform");
    r.uniform_run = eval::to_json(uniform.metrics);
    r.uniform_own =
        judge(uniform.out_dir, o.algorithm, r.uniform_run, truth, o.false_m, process_cpu_s() - c0);
    const auto mean = io::read_track(uniform.out_dir + track + ".txt");
    r.steps = mean.size() - 1;
    r.converged_step = convergence_step(mean, truth, o.converged_m);
    const auto snapshots = uniform.out_dir + "/particles_" + o.algorithm + ".txt";
    std::tie(r.early_step, r.early_weight_near) =
        weight_near_truth(snapshots, r.steps, 21, 60, truth, o.converged_m);
    r.final_weight_near =
        weight_near_truth(snapshots, r.steps, 21, static_cast<long>(r.steps), truth, 5.0).second;
    if (o.kld) {
      c0 = process_cpu_s();
      const auto kld = pipeline::run(run_config(sim, sc, o, true, true), work_dir + "/kld");
      r.kld_run = eval::to_json(kld.metrics);
      r.kld_own =
          judge(kld.out_dir, o.algorithm, r.kld_run, truth, o.false_m, process_cpu_s() - c0);
      r.kld_converged_step =
          convergence_step(io::read_track(kld.out_dir + track + ".txt"), truth, o.converged_m);
      // The same run without the filter: what of the runs' time is PDR.
      c0 = process_cpu_s();
      pipeline::run(run_config(sim, sc, o, true, false, false), work_dir + "/pdr");
      r.pdr_cpu_s = process_cpu_s() - c0;
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::string office_table(const std::vector<OfficeSeed>& seeds) {
  std::ostringstream o;
  o << "| seed | steps | ATE PDR [m] | ATE pf [m] | ATE smooth [m] | smooth/PDR | walls PDR | "
       "walls "
       "pf | walls smooth | reseeds | known start: mean settled at step | uniform: weight near "
       "truth at step | uniform: converged at step | uniform: weight within 5 m at the end |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int converged = 0, ratio_ok = 0, ate_ok = 0, by80 = 0, by150 = 0, third_ok = 0;
  long smooth_walls = 0;
  std::vector<long> steps;  // the uniform start's converged step, never as the largest
  for (const auto& s : seeds) {
    const double pdr = s.ate(), smooth = s.ate("_pf_smooth");
    const long conv = s.converged_step;
    converged += conv >= 0 && conv <= 60;
    by80 += conv >= 0 && conv <= 80;
    by150 += conv >= 0 && conv <= 150;
    steps.push_back(conv >= 0 ? conv : std::numeric_limits<long>::max());
    ratio_ok += smooth <= 0.25 * pdr;
    third_ok += smooth <= pdr / 3.0;
    ate_ok += smooth <= 0.5;
    smooth_walls += s.wall_crossings("_pf_smooth");
    o << "| " << s.seed << " | " << s.steps << " | " << fixed(pdr, 2) << " | "
      << fixed(s.ate("_pf"), 2) << " | " << fixed(smooth, 2) << " | " << fixed(smooth / pdr, 3)
      << " | " << s.wall_crossings() << " | " << s.wall_crossings("_pf") << " | "
      << s.wall_crossings("_pf_smooth") << " | "
      << s.pose_run["algorithms"][s.algorithm + "_pf"]["reseeds"].get<long>() << " | "
      << step_or_never(s.pose_settled_step) << " | " << fixed(100.0 * s.early_weight_near, 1)
      << " % at " << s.early_step << " | " << step_or_never(conv) << " | "
      << fixed(100.0 * s.final_weight_near, 1) << " % |\n";
  }
  const auto n = seeds.size();
  o << "\nsmoothed ATE <= 0.5 m: " << ate_ok << "/" << n << "; <= PDR/4: " << ratio_ok << "/" << n
    << "; smoothed wall crossings: " << smooth_walls
    << "; uniform start converged within 60 steps: " << converged << "/" << n << "\n";
  // Issue 24's building-walk goals: the median of the uniform start's converged steps (the
  // mean of the middle two for an even count; never if one of them never converged), how many
  // by step 80 and 150, and the known start's smoothed ATE against a third of the PDR's.
  std::sort(steps.begin(), steps.end());
  std::string med = "-";
  if (!steps.empty()) {
    const long a = steps[(n - 1) / 2], b = steps[n / 2];
    med = b == std::numeric_limits<long>::max() ? "never"
                                                : fixed(0.5 * static_cast<double>(a + b), 1);
  }
  o << "uniform start converged: median step " << med << "; by step 80: " << by80 << "/" << n
    << "; by step 150: " << by150 << "/" << n << "; smoothed ATE <= PDR/3: " << third_ok << "/" << n
    << "\n";
  return o.str();
}

}  // namespace spinpdr::mapmatch

namespace spinpdr::mapmatch {
namespace {

double ate_of(const nlohmann::ordered_json& run, const std::string& a) {
  const auto& m = run["algorithms"];
  return m.contains(a) && m[a]["ate_rmse_m"].is_number() ? m[a]["ate_rmse_m"].get<double>()
                                                         : std::numeric_limits<double>::quiet_NaN();
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median count over the steps from `from` on (NaN when never converged).
double count_after(const OwnJudgement& j, long from) {
  if (from < 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v;
  for (std::size_t k = static_cast<std::size_t>(from); k < j.particles.size(); ++k)
    v.push_back(static_cast<double>(j.particles[k]));
  return median(v);
}

// Tallies of the filter's own converged_step against the truth's over many runs.
struct Agreement {
  int both = 0, within = 0, own_only = 0, truth_only = 0, false_runs = 0, runs = 0;
  void add(long truth, const OwnJudgement& own) {
    ++runs;
    false_runs += own.false_steps > 0;
    if (truth >= 0 && own.converged_step >= 0) {
      ++both;
      within += std::abs(truth - own.converged_step) <= 20;
    }
    own_only += truth < 0 && own.converged_step >= 0;
    truth_only += truth >= 0 && own.converged_step < 0;
  }
};

std::string dash_if_negative(long v) {
  return v < 0 ? std::string("never") : std::to_string(v);
}

}  // namespace

std::string confidence_table(const std::vector<OfficeSeed>& seeds, int max_particles) {
  std::ostringstream o;
  o << "| seed | known start: settled (truth) | own converged_step | false steps | uniform: "
       "converged (truth) | own converged_step | false steps | uniform KLD: converged (truth) | "
       "own converged_step | false steps | KLD particles after convergence (median) | at the "
       "end | CPU s PDR only | CPU s fixed | CPU s KLD | filter KLD/fixed | ATE smooth fixed [m] | "
       "ATE smooth KLD [m] |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  Agreement agree;
  int small = 0, kld_converged = 0, kld_as_good = 0;
  std::vector<double> ratios;
  for (const auto& s : seeds) {
    agree.add(s.pose_settled_step, s.pose_own);
    agree.add(s.converged_step, s.uniform_own);
    agree.add(s.kld_converged_step, s.kld_own);
    const double after = count_after(s.kld_own, s.kld_converged_step);
    kld_converged += s.kld_converged_step >= 0;
    small += after <= 0.1 * max_particles;
    // The filter's share: the run's time less the same run's without the filter.
    const double ratio = (s.kld_own.cpu_s - s.pdr_cpu_s) / (s.uniform_own.cpu_s - s.pdr_cpu_s);
    ratios.push_back(ratio);
    const double ate_fixed = ate_of(s.uniform_run, s.algorithm + "_pf_smooth");
    const double ate_kld = ate_of(s.kld_run, s.algorithm + "_pf_smooth");
    kld_as_good += ate_kld <= ate_fixed;
    o << "| " << s.seed << " | " << dash_if_negative(s.pose_settled_step) << " | "
      << dash_if_negative(s.pose_own.converged_step) << " | " << s.pose_own.false_steps << " | "
      << dash_if_negative(s.converged_step) << " | "
      << dash_if_negative(s.uniform_own.converged_step) << " | " << s.uniform_own.false_steps
      << " | " << dash_if_negative(s.kld_converged_step) << " | "
      << dash_if_negative(s.kld_own.converged_step) << " | " << s.kld_own.false_steps << " | "
      << fixed(after, 0) << " | "
      << (s.kld_own.particles.empty() ? std::string("-")
                                      : std::to_string(s.kld_own.particles.back()))
      << " | " << fixed(s.pdr_cpu_s, 2) << " | " << fixed(s.uniform_own.cpu_s, 2) << " | "
      << fixed(s.kld_own.cpu_s, 2) << " | " << fixed(ratio, 2) << " | " << fixed(ate_fixed, 2)
      << " | " << fixed(ate_kld, 2) << " |\n";
  }
  const auto n = seeds.size();
  o << "\nown converged_step within 20 steps of the truth's where both exist: " << agree.within
    << "/" << agree.both << " runs; own only: " << agree.own_only
    << "; truth only: " << agree.truth_only
    << "; runs 'converged' while over 5 m off: " << agree.false_runs << "/" << agree.runs
    << "\nKLD: median count after convergence <= " << max_particles / 10 << ": " << small << "/"
    << kld_converged << " converged runs; filter CPU time KLD/fixed (run less PDR only): median "
    << fixed(median(ratios), 2) << "; smoothed ATE KLD <= fixed: " << kld_as_good << "/" << n
    << "\n";
  return o.str();
}

namespace {

// One error a filter learnt, from a run's metrics.json: the value and the cloud's standard
// deviation, or nothing where the filter was not converged at the end.
struct Learnt {
  double value = 0.0, sd = 0.0;
  bool within_2sd_of(double truth) const { return std::abs(value - truth) <= 2.0 * sd; }
};

std::optional<Learnt> learnt(const nlohmann::ordered_json& run, const std::string& a,
                             const char* key, const char* sd_key) {
  const auto& m = run["algorithms"][a];
  if (!m.contains(key) || !m[key].is_number()) return std::nullopt;
  return Learnt{m[key].get<double>(), m[sd_key].get<double>()};
}

std::string shown(const std::optional<Learnt>& l, int digits) {
  return l ? fixed(l->value, digits) + " ± " + fixed(l->sd, digits) : std::string("-");
}

}  // namespace

std::string calibration_table(const std::vector<OfficeSeed>& seeds) {
  std::ostringstream o;
  o << "| seed | PDR step scale (truth) | known start: filter | uniform: filter | PDR heading "
       "bias (truth) [deg] | known start: filter | uniform: filter |\n"
    << "|---|---|---|---|---|---|---|\n";
  int scale_in = 0, bias_in = 0, estimates = 0;
  for (const auto& s : seeds) {
    const std::string a = s.algorithm + "_pf";
    const auto scale = [&](const nlohmann::ordered_json& run) {
      return learnt(run, a, "pdr_step_scale", "pdr_step_scale_sd");
    };
    const auto bias = [&](const nlohmann::ordered_json& run) {
      return learnt(run, a, "pdr_heading_bias_deg", "pdr_heading_bias_sd_deg");
    };
    o << "| " << s.seed << " | " << fixed(s.truth_step_scale, 3) << " | "
      << shown(scale(s.pose_run), 3) << " | " << shown(scale(s.uniform_run), 3) << " | "
      << fixed(s.truth_heading_bias_deg, 1) << " | " << shown(bias(s.pose_run), 1) << " | "
      << shown(bias(s.uniform_run), 1) << " |\n";
    for (const auto* run : {&s.pose_run, &s.uniform_run}) {
      const auto sc = scale(*run), b = bias(*run);
      if (!sc || !b) continue;
      ++estimates;
      scale_in += sc->within_2sd_of(s.truth_step_scale);
      bias_in += b->within_2sd_of(s.truth_heading_bias_deg);
    }
  }
  o << "\nwithin two standard deviations of the truth (runs converged at the end): step scale "
    << scale_in << "/" << estimates << ", heading bias " << bias_in << "/" << estimates << "\n";
  return o.str();
}

}  // namespace spinpdr::mapmatch
