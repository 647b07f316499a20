// The advisory engine's counts of its work, for health.
#pragma once

#include <cstdint>

namespace atc::service {

struct EngineCounters {
  std::uint64_t predictions = 0;            ///< predictions made
  std::uint64_t conforming_samples = 0;     ///< accepted samples that needed no new prediction
  std::uint64_t advisories_computed = 0;    ///< advice computations (network or search)
  std::uint64_t dependants_reverified = 0;  ///< of them, because an earlier advisory changed
  std::uint64_t newcomers_reverified = 0;   ///< of them, because an aircraft came in near
  std::uint64_t unpredictable = 0;          ///< samples whose aircraft could not be predicted
  /// Published verified first resolutions kept first when the conflict was advised again.
  std::uint64_t verified_kept = 0;
  /// Published verified first resolutions that no longer verified when advised again.
  std::uint64_t verified_lost = 0;
  /// Searches whose result was taken (not advised again meanwhile).
  std::uint64_t searches_finished = 0;
  /// Verified resolutions of search results that did not verify on the picture of the time the
  /// result came, checked in turn while one would come first (published as not verified).
  std::uint64_t search_results_refuted = 0;
  /// Verified first advice held back (published as not verified) while an earlier conflict near
  /// it was searched.
  std::uint64_t advice_held_for_earlier = 0;
};

}  // namespace atc::service
