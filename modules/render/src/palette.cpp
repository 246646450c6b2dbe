#include "spinpdr/render/palette.h"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace spinpdr::render {
namespace {

struct Styled {
  const char* name;
  SeriesStyle style;
};

// Eleven colours, no two alike: the seven of Okabe and Ito (2008) with their yellow, too pale
// on white and on a grey floor plan, replaced by Paul Tol's olive, plus Tol's wine, indigo,
// green and rose. The dash pattern separates the pairs of nearby hues (vermillion and orange, blue
// and sky blue, bluish green and green, reddish purple with wine and rose), so that a reader with a
// colour vision deficiency still tells them apart; older methods are dashed or dotted, the paper's
// and what goes beyond it solid.
const std::vector<Styled>& table() {
  using L = LineStyle;
  static const std::vector<Styled> t = {
      {"magnetic", {{86, 180, 233}, L::dashed}},    // sky blue
      {"rotvec", {{153, 153, 51}, L::dashed}},      // olive
      {"heuristic", {{204, 121, 167}, L::dashed}},  // reddish purple
      {"madgwick", {{230, 159, 0}, L::dotted}},     // orange
      {"mahony", {{17, 119, 51}, L::dotted}},       // green
      {"spincal", {{213, 94, 0}, L::solid}},        // vermillion
      {"spincal3d", {{136, 34, 85}, L::solid}},     // wine
      {"fused", {{0, 158, 115}, L::solid}},         // bluish green
      {"smoothed", {{0, 114, 178}, L::solid}},      // blue
      {"gridded", {{51, 34, 136}, L::dashed}},      // indigo
      {"live", {{204, 102, 119}, L::solid}},        // rose
      {"truth", {kTruthColour, L::dashed}},         // the ground truth's heading, our steps
  };
  return t;
}

// FNV-1a: the same on every platform and run, unlike std::hash.
std::uint32_t fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (const unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

// Position in the drawing order: a derived name just after its base, an unknown one just
// before truth (the table's last).
std::size_t rank(const std::string& name) {
  const auto& t = table();
  const std::string base = base_algorithm(name);
  std::size_t i = 0;
  while (i < t.size() && base != t[i].name) ++i;
  if (i == t.size()) return 3 * (t.size() - 1) - 1;
  return 3 * i + (base == name ? 0 : 1);
}

}  // namespace

const std::vector<std::string>& styled_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& s : table()) n.push_back(s.name);
    return n;
  }();
  return names;
}

std::string base_algorithm(const std::string& name) {
  std::string best;
  for (const auto& s : table()) {
    const std::string n = s.name;
    const bool derived =
        name.size() > n.size() && name.compare(0, n.size(), n) == 0 && name[n.size()] == '_';
    if ((name == n || derived) && n.size() > best.size()) best = n;
  }
  return best;
}

SeriesStyle algorithm_style(const std::string& name) {
  const std::string base = base_algorithm(name);
  for (const auto& s : table())
    if (base == s.name) {
      if (base == name) return s.style;
      // The particle filter's mean track dash-dotted, its smoothed one (and any other
      // derivative) long-dashed: patterns that no styled algorithm has.
      const bool pf = name == base + "_pf";
      return {s.style.colour, pf ? LineStyle::dash_dot : LineStyle::long_dash};
    }
  const std::uint32_t h = fnv1a(name);
  const auto& t = table();
  const Rgb colour = t[h % (t.size() - 1)].style.colour;  // any but truth's black
  return {colour, (h >> 16) % 2 ? LineStyle::dash_dot : LineStyle::long_dash};
}

std::vector<std::size_t> drawing_order(const std::vector<std::string>& names) {
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rank(names[a]) < rank(names[b]); });
  return order;
}

}  // namespace spinpdr::render
