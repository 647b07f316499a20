// The nearest-rank quantile: always one of the values, the ceil(q n)-th smallest.
#include "atc/common/quantile.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace atc::common {
namespace {

TEST(NearestRank, IsTheCeilQNthSmallest) {
  const std::vector<double> v{5.0, 1.0, 4.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(*nearest_rank(v, 0.5), 3.0);   // ceil(2.5) = 3rd
  EXPECT_DOUBLE_EQ(*nearest_rank(v, 0.4), 2.0);   // ceil(2.0) = 2nd
  EXPECT_DOUBLE_EQ(*nearest_rank(v, 0.99), 5.0);  // ceil(4.95) = 5th
  EXPECT_DOUBLE_EQ(*nearest_rank(v, 0.0), 1.0);   // the smallest, not a 0th
  EXPECT_DOUBLE_EQ(*nearest_rank(v, 1.0), 5.0);
}

TEST(NearestRank, TheMedianOfAnEvenCountIsTheLowerMiddleValue) {
  EXPECT_DOUBLE_EQ(*nearest_rank(std::vector<double>{4.0, 1.0, 3.0, 2.0}, 0.5), 2.0);
}

TEST(NearestRank, OutOfRangeQIsClampedAndNoValuesGiveNone) {
  const std::vector<std::uint32_t> v{7, 9};
  EXPECT_EQ(*nearest_rank(v, -1.0), 7U);
  EXPECT_EQ(*nearest_rank(v, 2.0), 9U);
  EXPECT_FALSE(nearest_rank(std::vector<double>{}, 0.5));
}

}  // namespace
}  // namespace atc::common
