// Manoeuvres: a value leaving the steady value it held, by more than its threshold.
#include "atc/shadow/manoeuvres.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace atc::shadow {
namespace {

/// The signed difference b - a of two tracks, degrees in (-180, 180].
double track_difference_deg(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

/// One kind's changes: `diff(reference, value)` of each sample's value from a steady one.
void changes_of(const std::vector<simulator::StateVector>& s, ManoeuvreKind kind,
                const std::function<double(const simulator::StateVector&)>& value,
                const std::function<double(double, double)>& diff, double band, double threshold,
                double steady_for_s, std::vector<Manoeuvre>& out) {
  std::optional<double> steady;  ///< the steady value, once held for steady_for_s
  std::size_t since = 0;         ///< the first sample of the current run within the band
  std::size_t last_at_steady = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!steady) {
      // A run of samples within the band of its first: steady once it lasts steady_for_s.
      if (std::abs(diff(value(s[since]), value(s[i]))) > band) since = i;
      if (s[i].t_s - s[since].t_s >= steady_for_s) {
        steady = value(s[since]);
        last_at_steady = i;
      }
      continue;
    }
    const double d = diff(*steady, value(s[i]));
    if (std::abs(d) <= band) {
      last_at_steady = i;
      continue;
    }
    if (std::abs(d) > threshold) {
      out.push_back({kind, s[last_at_steady].t_s, s[i].t_s, d});
      steady.reset();
      since = i;
    }
  }
}

}  // namespace

std::string_view to_string(ManoeuvreKind kind) noexcept {
  switch (kind) {
    case ManoeuvreKind::kLevelChange:
      return "level_change";
    case ManoeuvreKind::kTurn:
      return "turn";
    case ManoeuvreKind::kSpeedChange:
      return "speed_change";
  }
  return "level_change";
}

std::vector<Manoeuvre> manoeuvres_of(const std::vector<simulator::StateVector>& samples,
                                     const ManoeuvreRules& rules) {
  std::vector<Manoeuvre> out;
  const auto minus = [](double a, double b) { return b - a; };
  changes_of(
      samples, ManoeuvreKind::kLevelChange, [](const auto& s) { return s.alt_m; }, minus,
      rules.level_band_m, rules.level_change_m, rules.steady_for_s, out);
  changes_of(
      samples, ManoeuvreKind::kTurn, [](const auto& s) { return s.track_deg; },
      track_difference_deg, rules.track_band_deg, rules.turn_deg, rules.steady_for_s, out);
  changes_of(
      samples, ManoeuvreKind::kSpeedChange, [](const auto& s) { return s.gs_mps; }, minus,
      rules.speed_band_mps, rules.speed_change_mps, rules.steady_for_s, out);
  std::stable_sort(out.begin(), out.end(),
                   [](const Manoeuvre& a, const Manoeuvre& b) { return a.seen_s < b.seen_s; });
  return out;
}

}  // namespace atc::shadow
