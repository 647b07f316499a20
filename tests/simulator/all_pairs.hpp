// Test reference: every pair analysed (brute force), to check the spatially indexed detectors.
#pragma once

#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "atc/simulator/conflict_detection.hpp"

namespace atc::simulator::test {

/// All pairs (i < j) of n objects for which analyze(i, j) (a PairSeparation) has a loss.
template <class Analyze>
std::vector<PairConflict> all_pairs_in_loss(std::size_t n, Analyze analyze) {
  std::vector<PairConflict> out;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const PairSeparation r = analyze(i, j);
      if (r.loss) out.push_back({i, j, *r.loss, *r.min_h_m, *r.min_v_m});
    }
  }
  return out;
}

/// The indexed detector found exactly the brute-force pairs, with the same figures.
inline void expect_same_conflicts(const std::vector<PairConflict>& found,
                                  const std::vector<PairConflict>& brute) {
  ASSERT_EQ(found.size(), brute.size());
  for (std::size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(found[k].a, brute[k].a);
    EXPECT_EQ(found[k].b, brute[k].b);
    EXPECT_NEAR(found[k].loss.los_t_s, brute[k].loss.los_t_s, 1e-9);
    EXPECT_NEAR(found[k].loss.cpa_h_m, brute[k].loss.cpa_h_m, 1e-9);
    EXPECT_NEAR(found[k].min_h_m, brute[k].min_h_m, 1e-9);
    EXPECT_NEAR(found[k].min_v_m, brute[k].min_v_m, 1e-9);
  }
}

}  // namespace atc::simulator::test
