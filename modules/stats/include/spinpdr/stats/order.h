#pragma once
#include <optional>
#include <vector>

namespace spinpdr::stats {

/// The q-quantile (0..1) by linear interpolation between order statistics (the common
/// "type 7" definition); nullopt for no values.
std::optional<double> quantile(std::vector<double> values, double q);

}  // namespace spinpdr::stats
