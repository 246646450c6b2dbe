#include "spinpdr/pdr/walk_start.h"

#include <algorithm>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {

WalkStartParams WalkStartParams::load(const config::Ini& ini) {
  WalkStartParams p;
  config::Section s(ini, "walk_start");
  s.get("min_steps", p.min_steps, 1, 100000);
  s.get("max_gap_s", p.max_gap_s, 0.01, 60.0);
  s.get("lead_s", p.lead_s, 0.0, 10.0);
  s.finish();
  return p;
}

std::optional<double> walking_bout_start_s(const std::vector<double>& t, double after_s,
                                           const WalkStartParams& p) {
  std::size_t first = std::lower_bound(t.begin(), t.end(), after_s) - t.begin();
  for (std::size_t i = first; i < t.size(); ++i) {
    if (i > first && t[i] - t[i - 1] > p.max_gap_s) first = i;  // the bout broke: restart
    if (static_cast<int>(i - first + 1) >= p.min_steps)
      return std::max(after_s, t[first] - p.lead_s);
  }
  return std::nullopt;
}

}  // namespace spinpdr::pdr
