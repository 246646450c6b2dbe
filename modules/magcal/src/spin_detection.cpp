#include "spinpdr/magcal/spin_detection.h"

#include <algorithm>
#include <cmath>

#include "fit_detail.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::magcal {
namespace {

constexpr double kPi = 3.14159265358979323846;

SpinDetectionResult failure(std::string why) {
  return {std::nullopt, std::move(why)};
}

std::string check_series(const std::vector<double>& t, const std::vector<double>& rate,
                         bool rate_optional) {
  if (t.size() < 2)
    return "spin detection needs at least 2 samples, got " + std::to_string(t.size());
  if (!(rate.empty() && rate_optional) && rate.size() != t.size())
    return "spin detection: " + std::to_string(t.size()) + " times but " +
           std::to_string(rate.size()) + " rates";
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) return "spin detection: time " + std::to_string(i) + " is not finite";
    if (i > 0 && !(t[i] > t[i - 1]))
      return "spin detection: times are not increasing at sample " + std::to_string(i);
    if (!rate.empty() && !std::isfinite(rate[i]))
      return "spin detection: rate " + std::to_string(i) + " is not finite";
  }
  return {};
}

/// Centred moving average over samples within +-window_s/2, so that uneven sampling is fine.
std::vector<double> smooth(const std::vector<double>& t, const std::vector<double>& x,
                           double window_s) {
  const std::size_t n = x.size();
  if (!(window_s > 0.0)) return x;
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> out(n);
  std::size_t lo = 0, hi = 0;  // samples [lo, hi) lie within the window around i
  for (std::size_t i = 0; i < n; ++i) {
    while (t[i] - t[lo] > window_s / 2.0) ++lo;
    while (hi < n && t[hi] - t[i] <= window_s / 2.0) ++hi;
    out[i] = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
  }
  return out;
}

/// Trapezoidal integral of the rate over samples [first, end) [rad].
double integrate(const std::vector<double>& t, const std::vector<double>& rate, std::size_t first,
                 std::size_t end) {
  double angle = 0.0;
  for (std::size_t i = first + 1; i < end; ++i)
    angle += 0.5 * (rate[i] + rate[i - 1]) * (t[i] - t[i - 1]);
  return angle;
}

SpinWindow make_window(const std::vector<double>& t, const std::vector<double>& rate,
                       std::size_t first, std::size_t end, bool overridden) {
  SpinWindow w;
  w.origin_s = t.front();
  w.start_s = t[first] - t.front();
  w.end_s = t[end - 1] - t.front();
  w.first_index = first;
  w.end_index = end;
  w.overridden = overridden;
  w.rate_known = !rate.empty();
  if (w.rate_known) {
    const double angle = integrate(t, rate, first, end);
    w.turns = std::abs(angle) / (2.0 * kPi);
    w.direction = angle >= 0.0 ? SpinDirection::counter_clockwise : SpinDirection::clockwise;
    w.mean_rate_dps =
        w.duration_s() > 0.0 ? std::abs(angle) / core::kDegToRad / w.duration_s() : 0.0;
  }
  return w;
}

SpinDetectionResult override_window(const std::vector<double>& t, const std::vector<double>& rate,
                                    double start_s, double end_s) {
  const double last_s = t.back() - t.front();
  const std::string span =
      "spin window " + detail::fixed(start_s, 2) + "-" + detail::fixed(end_s, 2) + " s";
  if (!(start_s >= 0.0 && end_s > start_s)) return failure(span + ": needs 0 <= start_s < end_s");
  if (end_s > last_s + 1e-9)
    return failure(span + ": ends after the last sample (" + detail::fixed(last_s, 2) + " s)");
  const auto first = static_cast<std::size_t>(
      std::lower_bound(t.begin(), t.end(), t.front() + start_s - 1e-9) - t.begin());
  const auto end = static_cast<std::size_t>(
      std::upper_bound(t.begin(), t.end(), t.front() + end_s + 1e-9) - t.begin());
  if (end < first + 2) return failure(span + ": holds fewer than 2 samples");
  return {make_window(t, rate, first, end, true), {}};
}

/// A run of one sign: [first, end) widened to the edge rate around its parts above min_rate,
/// [core_first, core_end), which last core_s in all.
struct Candidate {
  std::size_t first = 0, end = 0, core_first = 0, core_end = 0;
  int sign = 0;
  double core_s = 0.0;
};

/// Runs above min_rate in the smoothed rate `s`, each widened while `s` stays above edge_rate
/// with the same sign, then trimmed back to where the raw rate exceeds edge_rate: smoothing
/// spreads an abrupt start by half its window, the raw rate does not. Runs whose widened
/// windows touch are merged.
std::vector<Candidate> find_candidates(const std::vector<double>& t, const std::vector<double>& raw,
                                       const std::vector<double>& s, double min_rate,
                                       double edge_rate) {
  std::vector<Candidate> out;
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const int sign = s[i] >= min_rate ? 1 : (s[i] <= -min_rate ? -1 : 0);
    if (sign == 0) {
      ++i;
      continue;
    }
    std::size_t b = i;
    while (b < n && sign * s[b] >= min_rate) ++b;
    Candidate c{i, b, i, b, sign, t[b - 1] - t[i]};
    while (c.first > 0 && sign * s[c.first - 1] > edge_rate) --c.first;
    while (c.end < n && sign * s[c.end] > edge_rate) ++c.end;
    if (!out.empty() && out.back().sign == sign && c.first <= out.back().end) {
      out.back().end = std::max(out.back().end, c.end);
      out.back().core_end = c.core_end;
      out.back().core_s += c.core_s;
    } else {
      out.push_back(c);
    }
    i = b;
  }
  for (auto& c : out) {
    while (c.first < c.core_first && c.sign * raw[c.first] <= edge_rate) ++c.first;
    while (c.end > c.core_end && c.sign * raw[c.end - 1] <= edge_rate) --c.end;
  }
  return out;
}

}  // namespace

const char* to_string(SpinDirection d) {
  return d == SpinDirection::clockwise ? "clockwise" : "counter_clockwise";
}

SpinDetectionResult detect_spin(const std::vector<double>& t_s,
                                const std::vector<double>& yaw_rate_radps,
                                const SpinDetectionParams& params) {
  const bool has_override = params.start_s.has_value() || params.end_s.has_value();
  if (has_override && !(params.start_s && params.end_s))
    return failure("spin detection: start_s and end_s go together");
  if (const auto e = check_series(t_s, yaw_rate_radps, has_override); !e.empty()) return failure(e);
  if (has_override) return override_window(t_s, yaw_rate_radps, *params.start_s, *params.end_s);

  const auto smoothed = smooth(t_s, yaw_rate_radps, params.smoothing_s);
  const auto candidates =
      find_candidates(t_s, yaw_rate_radps, smoothed, params.min_rate_dps * core::kDegToRad,
                      params.edge_rate_dps * core::kDegToRad);
  std::optional<SpinWindow> largest;
  double largest_core_s = 0.0;
  for (const auto& c : candidates) {
    const auto w = make_window(t_s, yaw_rate_radps, c.first, c.end, false);
    if (w.turns >= params.min_turns && c.core_s >= params.min_duration_s) return {w, {}};
    if (!largest || w.turns > largest->turns) {
      largest = w;
      largest_core_s = c.core_s;
    }
  }
  if (!largest) {
    double peak = 0.0;
    for (const double r : smoothed) peak = std::max(peak, std::abs(r));
    return failure("no spin found: the smoothed turn rate never reaches " +
                   detail::fixed(params.min_rate_dps, 0) + " deg/s (peak " +
                   detail::fixed(peak / core::kDegToRad, 0) + " deg/s)");
  }
  return failure("no spin found: the largest turn has " + detail::fixed(largest->turns, 2) +
                 " turns with " + detail::fixed(largest_core_s, 1) + " s above " +
                 detail::fixed(params.min_rate_dps, 0) + " deg/s (needs " +
                 detail::fixed(params.min_turns, 2) + " turns and " +
                 detail::fixed(params.min_duration_s, 1) + " s)");
}

SpinDetectionParams SpinDetectionParams::load(const config::Ini& ini) {
  SpinDetectionParams p;
  const std::string name = "spin_calibration";
  config::Section s(ini, name);
  double start = 0.0, end = 0.0;
  const bool has_start = s.get("start_s", start, 0.0);
  const bool has_end = s.get("end_s", end, 0.0);
  s.get("min_rate_dps", p.min_rate_dps, 1.0, 3600.0);
  s.get("edge_rate_dps", p.edge_rate_dps, 0.0, 3600.0);
  s.get("min_turns", p.min_turns, 0.0, 1000.0);
  s.get("min_duration_s", p.min_duration_s, 0.0, 3600.0);
  s.get("smoothing_s", p.smoothing_s, 0.0, 60.0);
  s.get("min_coverage_deg", p.min_coverage_deg, 0.0, 360.0);
  s.get("max_residual_pct", p.max_residual_pct, 0.0, 100.0);
  std::string fallback = "auto";
  s.get_choice("fallback", fallback, {"auto", "none"});
  p.fallback = fallback == "auto";
  s.finish();

  const auto origin = [&](const char* key) { return ini.find(name, key)->origin; };
  if (has_start != has_end)
    throw config::ConfigError(
        origin(has_start ? "start_s" : "end_s") + ": [" + name +
        "] start_s and end_s go together: " + (has_start ? "end_s" : "start_s") + " is missing");
  if (has_start && !(end > start))
    throw config::ConfigError(origin("end_s") + ": [" + name + "] end_s " +
                              ini.find(name, "end_s")->text + " must be after start_s " +
                              ini.find(name, "start_s")->text);
  if (p.edge_rate_dps > p.min_rate_dps)
    throw config::ConfigError(ini.section_origin(name) + ": [" + name + "] edge_rate_dps " +
                              detail::fixed(p.edge_rate_dps, 1) + " exceeds min_rate_dps " +
                              detail::fixed(p.min_rate_dps, 1));
  if (has_start) {
    p.start_s = start;
    p.end_s = end;
  }
  return p;
}

}  // namespace spinpdr::magcal
