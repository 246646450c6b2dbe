#include "spinpdr/pipeline/particle_stage.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "spinpdr/core/angles.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"
#include "spinpdr/mapmatch/modes.h"
#include "spinpdr/mapmatch/particle_filter.h"
#include "spinpdr/mapmatch/pdr_errors.h"

namespace spinpdr::pipeline {
namespace {

bool runs(const RunConfig& c, const std::string& algorithm) {
  const auto& a = c.heading.algorithms;
  return std::any_of(a.begin(), a.end(), [&](Algorithm x) { return name(x) == algorithm; });
}

// The heading of `track` at time t_s when it has a pose then (the tracks of one run share
// their step times).
std::optional<double> heading_at(const core::Track& track, double t_s) {
  const auto it = std::lower_bound(track.begin(), track.end(), t_s,
                                   [](const core::TimedPose& p, double t) { return p.t_s < t; });
  if (it == track.end() || std::abs(it->t_s - t_s) > 1e-6) return std::nullopt;
  return it->pose.phi();
}

std::vector<std::size_t> snapshot_steps(std::size_t steps, int count) {
  std::vector<std::size_t> at;
  for (int i = 0; i < count; ++i)
    at.push_back(count == 1 ? steps
                            : static_cast<std::size_t>(
                                  std::llround(static_cast<double>(i) * static_cast<double>(steps) /
                                               static_cast<double>(count - 1))));
  return at;
}

void append_snapshot(std::ostringstream& o, int index, const mapmatch::Snapshot& s) {
  for (std::size_t i = 0; i < s.x_m.size(); ++i)
    // The time in full: UNIX seconds need 13 digits for milliseconds, the stream keeps 9.
    o << index << ' ' << std::setprecision(17) << s.t_s << std::setprecision(9) << ' ' << s.x_m[i]
      << ' ' << s.y_m[i] << ' ' << s.phi_rad[i] << ' ' << s.weight[i] << '\n';
}

struct FilterResult {
  core::Track mean, smooth;
  std::size_t reseeds = 0;
  std::vector<mapmatch::Confidence> confidence;  ///< per step, the start first
  std::vector<mapmatch::Estimate> estimates;     ///< the same steps' estimates
};

// The sidecar of track_<algo>_pf.txt: the filter's own confidence, a line per step.
std::string confidence_text(const FilterResult& r, const std::string& header,
                            double heading_offset_deg) {
  std::ostringstream o;
  o << "# " << header << "\n"
    << "# the filter's own confidence: main and second mode (8-connected 1 m cells; second: nan "
       "when there is none), the whole cloud's spread, converged = main_weight >= "
       "converged_weight and spread_m <= converged_spread_m and the PDR's errors within twice "
       "the priors' spreads; then those errors as the cloud sees them (as [perturb] step_scale "
       "and heading_bias_deg) with its standard deviations\n"
    << "# t_s step particles modes main_weight main_x_m main_y_m main_spread_m second_weight "
       "second_x_m second_y_m spread_m converged pdr_step_scale pdr_step_scale_sd "
       "pdr_heading_bias_deg pdr_heading_bias_sd_deg\n";
  const auto nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < r.confidence.size(); ++k) {
    const auto& c = r.confidence[k];
    const mapmatch::Mode second = c.second.value_or(mapmatch::Mode{nan, nan, nan, nan});
    const auto e = mapmatch::pdr_errors(r.estimates[k], heading_offset_deg);
    o << std::setprecision(17) << c.t_s << std::setprecision(6) << ' ' << c.step << ' '
      << c.particles << ' ' << c.modes << ' ' << c.main.weight << ' ' << c.main.x_m << ' '
      << c.main.y_m << ' ' << c.main.spread_m << ' ' << second.weight << ' ' << second.x_m << ' '
      << second.y_m << ' ' << c.spread_m << ' ' << (c.converged ? 1 : 0) << ' ' << e.step_scale
      << ' ' << e.step_scale_sd << ' ' << e.heading_bias_deg << ' ' << e.heading_bias_sd_deg
      << '\n';
  }
  return o.str();
}

// The converged cloud's view of the PDR's errors, into both filter tracks' metrics.
void set_pdr_errors(eval::AlgorithmMetrics& m, const FilterResult& r, double heading_offset_deg) {
  if (r.confidence.empty() || !r.confidence.back().converged) return;
  const auto e = mapmatch::pdr_errors(r.estimates.back(), heading_offset_deg);
  m.pdr_step_scale = e.step_scale;
  m.pdr_step_scale_sd = e.step_scale_sd;
  m.pdr_heading_bias_deg = e.heading_bias_deg;
  m.pdr_heading_bias_sd_deg = e.heading_bias_sd_deg;
}

// Runs the filter on one algorithm's steps and writes its particle snapshots.
FilterResult filter_track(const RunConfig& config, const mapmatch::OccupancyBitmap& map,
                          const core::Track& track, const core::Track* mag_track,
                          const std::string& snapshot_path) {
  const auto& p = config.particle_filter;
  mapmatch::ParticleFilter pf(p, map);
  mapmatch::ModeFinder modes(map, p);
  FilterResult r;
  const double psi0 = track.front().pose.phi();
  if (p.init == mapmatch::FilterStart::uniform)
    pf.reset_uniform(track.front().t_s, psi0);
  else
    pf.reset_at(track.front().t_s, p.start_x_m, p.start_y_m, psi0);
  const auto snaps = snapshot_steps(track.size() - 1, p.snapshots);
  std::ostringstream o;
  o << "# snapshot t_s x_m y_m phi_rad weight\n" << std::setprecision(9);
  int next = 0;
  for (std::size_t k = 0; k < track.size(); ++k) {
    if (k > 0) {
      mapmatch::StepInput in;
      in.t_s = track[k].t_s;
      in.length_m = std::hypot(track[k].pose.x() - track[k - 1].pose.x(),
                               track[k].pose.y() - track[k - 1].pose.y());
      in.heading_rad = track[k].pose.phi();
      if (mag_track) in.mag_heading_rad = heading_at(*mag_track, in.t_s);
      pf.step(in);
    }
    r.confidence.push_back(modes.find(pf));
    while (next < static_cast<int>(snaps.size()) && snaps[static_cast<std::size_t>(next)] == k)
      append_snapshot(o, next++, pf.snapshot());
  }
  io::write_file_atomically(snapshot_path, o.str());
  r.mean = pf.mean_track();
  r.smooth = pf.smoothed();
  r.reseeds = pf.reseeds().size();
  r.estimates = pf.estimates();
  return r;
}

}  // namespace

void check_particle_filter(const RunConfig& c, const config::Ini& ini) {
  const auto& p = c.particle_filter;
  const auto fail = [&](const std::string& key, const std::string& name) {
    const auto* v = ini.find("particle_filter", key);
    throw config::ConfigError((v ? v->origin : ini.section_origin("particle_filter")) +
                              ": [particle_filter] " + key + ": '" + name +
                              "' is not in [heading] algorithms");
  };
  for (const auto& a : p.algorithms)
    if (!runs(c, a)) fail("algorithms", a);
  if (!p.mag_algorithm.empty() && !runs(c, p.mag_algorithm)) fail("mag_algorithm", p.mag_algorithm);
}

eval::AlgorithmMetrics track_metrics(const core::Track& track, const TrackReference& ref) {
  eval::AlgorithmMetrics m;
  m.steps = track.empty() ? 0 : track.size() - 1;
  m.distance_m = eval::path_length_m(track);
  m.distance_source = "estimated";
  const bool known = ref.length_m > 0.0;
  const double distance = known ? ref.length_m : *m.distance_m;
  if (known) {
    m.distance_source = ref.length_source;
    m.distance_error_pct = 100.0 * (*m.distance_m - ref.length_m) / ref.length_m;
  }
  if (ref.closed) {
    m.closure_error_m = eval::closure_error_m(track);
    if (distance > 0.0) m.closure_pct = 100.0 * *m.closure_error_m / distance;
  }
  if (ref.truth) {
    const auto e = eval::compare_to_ground_truth(track, *ref.truth);
    m.ate_rmse_m = e.ate_rmse_m;
    m.final_error_m = e.final_error_m;
  }
  eval::set_waypoint_errors(
      m, ref.waypoints ? eval::waypoint_errors(track, *ref.waypoints) : eval::WaypointErrors{});
  return m;
}

nlohmann::ordered_json run_particle_stage(
    const RunConfig& config, const std::string& out_dir,
    const std::vector<std::pair<std::string, const core::Track*>>& tracks,
    const TrackReference& ref, eval::AlgorithmList& algorithms,
    std::vector<std::string>& warnings) {
  nlohmann::ordered_json top = nlohmann::ordered_json::object();
  if (config.perturb.active())
    top["perturb"] = {{"heading_bias_deg", config.perturb.heading_bias_deg},
                      {"step_scale", config.perturb.step_scale}};
  const auto& p = config.particle_filter;
  if (!p.enabled) return top;
  const auto map = mapmatch::make_bitmap(mapmatch::load_map(p.map), p.free_threshold);
  top["map"] = p.map;
  const auto find = [&](const std::string& name) -> const core::Track* {
    for (const auto& [n, t] : tracks)
      if (n == name && t && t->size() >= 2) return t;
    return nullptr;
  };
  const core::Track* mag = p.mag_algorithm.empty() ? nullptr : find(p.mag_algorithm);
  const auto names = p.algorithms.empty() ? std::vector<std::string>{name(config.heading.reference)}
                                          : p.algorithms;
  std::optional<mrpt::poses::CPose2D> start;
  if (p.has_start) start = mrpt::poses::CPose2D(p.start_x_m, p.start_y_m, 0.0);
  for (const auto& name : names) {
    const core::Track* track = find(name);
    if (!track) {
      warnings.push_back(config.name + ": particle filter: no " + name + " track to constrain");
      continue;
    }
    const auto r = filter_track(config, map, *track, mag, out_dir + "/particles_" + name + ".txt");
    const std::string header =
        "spinpdr " + name + " particle filter on " + p.map + ", run " + config.name;
    const std::string mean_name = name + eval::kMapMeanSuffix,
                      smooth_name = name + eval::kMapSmoothSuffix;
    io::write_track(out_dir + "/track_" + mean_name + ".txt", r.mean, header + " (weighted mean)");
    io::write_file_atomically(out_dir + "/track_" + mean_name + ".confidence.txt",
                              confidence_text(r, header, p.heading_offset_deg));
    const auto converged = mapmatch::converged_step(r.confidence);
    if (!r.confidence.empty() && r.confidence.back().settled && !r.confidence.back().plausible)
      warnings.push_back(
          config.name + ": particle filter on " + name +
          ": the cloud settled in one place, but on " +
          mapmatch::prior_conflict(r.estimates.back(), p, r.estimates.size() - 1)
              .value_or("errors beyond its priors") +
          ": not called converged. Either that is the walk's error (a wrong [step_length] "
          "constant, a map rotated by more than heading_offset_deg says) or the filter settled "
          "on the wrong place");
    io::write_track(out_dir + "/track_" + smooth_name + ".txt", r.smooth,
                    header + " (ancestry smoother)");
    for (const auto& [key, t] :
         {std::pair{mean_name, &r.mean}, std::pair{smooth_name, &r.smooth}}) {
      auto m = track_metrics(*t, ref);
      m.wall_crossings = mapmatch::count_wall_crossings(map, *t);
      m.reseeds = r.reseeds;
      m.converged_step = converged;
      set_pdr_errors(m, r, p.heading_offset_deg);
      algorithms.emplace_back(key, std::move(m));
    }
    if (!start && !r.smooth.empty()) start = r.smooth.front().pose;
  }
  // Where the unconstrained tracks were placed for their wall count, so that the map figure
  // draws them there too.
  if (start)
    top["map_start"] = {
        {"x_m", start->x()}, {"y_m", start->y()}, {"heading_offset_deg", p.heading_offset_deg}};
  for (const auto& [name, track] : tracks)
    if (eval::AlgorithmMetrics* m = start && track ? eval::find(algorithms, name) : nullptr)
      m->wall_crossings = mapmatch::count_wall_crossings(
          map, eval::place_track(*track, start->x(), start->y(),
                                 p.heading_offset_deg * core::kDegToRad));
  return top;
}

}  // namespace spinpdr::pipeline
