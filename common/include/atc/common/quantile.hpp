// The one quantile of the project's reports and health: nearest rank.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace atc::common {

/// The q-quantile of `values` by nearest rank: the ceil(q n)-th smallest of the n values (the
/// smallest for q = 0; q is clamped to [0, 1]), always one of the values; nullopt when there are
/// none. The median of an even count is the lower middle value.
template <typename T>
std::optional<T> nearest_rank(std::vector<T> values, double q) {
  if (values.empty()) return std::nullopt;
  const double n = static_cast<double>(values.size());
  const auto rank =
      static_cast<std::size_t>(std::clamp(std::ceil(std::clamp(q, 0.0, 1.0) * n), 1.0, n));
  const auto nth = values.begin() + static_cast<std::ptrdiff_t>(rank - 1);
  std::nth_element(values.begin(), nth, values.end());
  return *nth;
}

}  // namespace atc::common
