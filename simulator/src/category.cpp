// Encounter category from the angle between two tracks.
#include "atc/simulator/category.hpp"

#include <cmath>

#include "atc/simulator/units.hpp"

namespace atc::simulator {

Category categorize(double track_a_deg, double track_b_deg) {
  const double angle = std::abs(wrap_180(track_a_deg - track_b_deg));
  if (angle < 45.0) return Category::kSame;
  if (angle > 135.0) return Category::kReciprocal;
  return Category::kCrossing;
}

std::string_view to_string(Category c) {
  switch (c) {
    case Category::kSame:
      return "same";
    case Category::kReciprocal:
      return "reciprocal";
    case Category::kCrossing:
      return "crossing";
  }
  return "crossing";
}

std::optional<Category> category_from_string(std::string_view s) {
  if (s == "same") return Category::kSame;
  if (s == "reciprocal") return Category::kReciprocal;
  if (s == "crossing") return Category::kCrossing;
  return std::nullopt;
}

}  // namespace atc::simulator
