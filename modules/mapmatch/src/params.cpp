#include "spinpdr/mapmatch/params.h"

#include "spinpdr/config/section.h"

namespace spinpdr::mapmatch {

namespace {
const config::Choices<FilterStart> kStarts = {{"pose", FilterStart::pose},
                                              {"uniform", FilterStart::uniform}};
}  // namespace

const std::string& to_string(FilterStart start) {
  return config::choice_name(kStarts, start);
}

FilterParams FilterParams::load(const config::Ini& ini) {
  FilterParams p;
  config::Section s(ini, "particle_filter");
  s.get("enabled", p.enabled);
  s.get_path("map", p.map);
  s.get_list("algorithms", p.algorithms);
  s.get("particles", p.particles, 1, 10'000'000);
  s.get("seed", p.seed, 0);
  s.get_choice("init", p.init, kStarts);
  const bool has_x = s.get("start_x_m", p.start_x_m);
  const bool has_y = s.get("start_y_m", p.start_y_m);
  s.get("start_spread_m", p.start_spread_m, 0.0, 1000.0);
  s.get("heading_offset_deg", p.heading_offset_deg, -360.0, 360.0);
  s.get("bias_spread_deg", p.bias_spread_deg, 0.0, 180.0);
  s.get("scale_spread", p.scale_spread, 0.0, 1.0);
  s.get("scale_min", p.scale_min, 0.01, 10.0);
  s.get("scale_max", p.scale_max, 0.01, 10.0);
  s.get("length_sigma", p.length_sigma, 0.0, 1.0);
  s.get("heading_sigma_deg", p.heading_sigma_deg, 0.0, 90.0);
  s.get("bias_walk_deg", p.bias_walk_deg, 0.0, 90.0);
  s.get("scale_walk", p.scale_walk, 0.0, 1.0);
  s.get("max_step_m", p.max_step_m, 0.0, 100.0);
  s.get("free_threshold", p.free_threshold, 0.0, 1.0);
  s.get("resample_ess", p.resample_ess, 0.0, 1.0);
  s.get("mag_algorithm", p.mag_algorithm);
  s.get("mag_sigma_deg", p.mag_sigma_deg, 0.1, 180.0);
  s.get("reseed_spread_m", p.reseed_spread_m, 0.01, 1000.0);
  s.get("reseed_growth", p.reseed_growth, 1.0, 100.0);
  s.get("reseed_max_spread_m", p.reseed_max_spread_m, 0.01, 10000.0);
  s.get("reseed_reset_steps", p.reseed_reset_steps, 1);
  s.get("snapshots", p.snapshots, 0, 1000);
  s.get("kld", p.kld);
  s.get("kld_err", p.kld_err, 1e-4, 1.0);
  s.get("kld_z", p.kld_z, 0.0, 10.0);
  s.get("min_particles", p.min_particles, 1, 10'000'000);
  s.get("max_particles", p.max_particles, 1, 10'000'000);
  s.get("kld_bin_m", p.kld_bin_m, 0.01, 100.0);
  s.get("kld_bin_deg", p.kld_bin_deg, 0.1, 360.0);
  s.get("converged_weight", p.converged_weight, 0.0, 1.0);
  s.get("converged_spread_m", p.converged_spread_m, 0.0, 1000.0);
  s.finish();
  const std::string where = ini.section_origin("particle_filter") + ": [particle_filter] ";
  if (has_x != has_y) throw config::ConfigError(where + "start_x_m and start_y_m go together");
  p.has_start = has_x;
  if (p.min_particles > p.max_particles)
    throw config::ConfigError(where + "min_particles > max_particles");
  if (p.scale_min > p.scale_max) throw config::ConfigError(where + "scale_min > scale_max");
  if (p.enabled && p.map.empty()) throw config::ConfigError(where + "enabled needs map");
  if (p.enabled && p.init == FilterStart::pose && !p.has_start)
    throw config::ConfigError(where + "init = pose needs start_x_m and start_y_m");
  return p;
}

PerturbParams PerturbParams::load(const config::Ini& ini) {
  PerturbParams p;
  config::Section s(ini, "perturb");
  s.get("heading_bias_deg", p.heading_bias_deg, -180.0, 180.0);
  s.get("step_scale", p.step_scale, 0.01, 100.0);
  s.finish();
  return p;
}

}  // namespace spinpdr::mapmatch
