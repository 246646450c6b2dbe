#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "spinpdr/render/image.h"

namespace spinpdr::render {

/// How a series' line is drawn: solid, or one of four dash patterns.
enum class LineStyle { solid, dashed, dotted, dash_dot, long_dash };

/// What tells a series apart in every figure and its legend.
struct SeriesStyle {
  Rgb colour;
  LineStyle line = LineStyle::solid;
  bool operator==(const SeriesStyle& o) const { return colour == o.colour && line == o.line; }
  bool operator!=(const SeriesStyle& o) const { return !(*this == o); }
};

/// The ground truth: black, solid, drawn over every algorithm.
inline constexpr Rgb kTruthColour{0, 0, 0};

/// The algorithms with a fixed style, in the order the figures draw them: the raw field and
/// the gyro-only and MARG methods first, the paper's spincal and what goes beyond it next, the
/// offline ones last, and `truth` (the true heading with the run's steps) over them all.
const std::vector<std::string>& styled_algorithms();

/// The styled algorithm `name` is derived from ("spincal" for "spincal_pf_smooth"), `name`
/// itself when it is styled, or "" for a name of no styled algorithm.
std::string base_algorithm(const std::string& name);

/// The style of an algorithm, the same in every figure and every run whichever others are
/// drawn beside it. Styled algorithms each have their own (colour, line) pair; a name derived
/// from one (`<algo>_pf`, `<algo>_pf_smooth`: the particle filter's tracks) has its colour with
/// a dash pattern no styled algorithm uses, and any other name a colour picked by a hash of the
/// name with one of those patterns too, so a fallback never looks like a styled algorithm.
SeriesStyle algorithm_style(const std::string& name);

/// The indices of `names` in drawing order (styled_algorithms order, a derived name right after
/// the algorithm it comes from, unknown names after the styled ones but before `truth`; ties
/// keep the given order).
std::vector<std::size_t> drawing_order(const std::vector<std::string>& names);

}  // namespace spinpdr::render
