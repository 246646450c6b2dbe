#pragma once
#include <optional>
#include <vector>

namespace spinpdr::stats {

/// The q-quantile (0..1) by linear interpolation between order statistics (the common
/// "type 7" definition); nullopt for no values.
std::optional<double> quantile(std::vector<double> values, double q);

/// quantile(values, 0.5): of an even count, the mean of the middle two.
std::optional<double> median(std::vector<double> values);

}  // namespace spinpdr::stats
