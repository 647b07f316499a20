// Encounter categories (ICAO Doc 4444 style) by the angle between two tracks.
#pragma once

#include <optional>
#include <string_view>

#include "atc/icd/types.hpp"

namespace atc::simulator {

/// The ICD's encounter categories.
using Category = icd::Category;

/// same-track below 45 degrees between the tracks, reciprocal above 135, crossing otherwise.
Category categorize(double track_a_deg, double track_b_deg);
/// "same", "reciprocal", "crossing" (the scenario file's and atc-sim's spelling).
std::string_view to_string(Category c);
std::optional<Category> category_from_string(std::string_view s);

}  // namespace atc::simulator
