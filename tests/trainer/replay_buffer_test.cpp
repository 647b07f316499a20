// The replay ring: capacity, overwriting the oldest, seeded uniform sampling, sparse memory.
#include "atc/trainer/replay_buffer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace atc::trainer {
namespace {

Transition numbered(std::size_t n) {
  Transition t;
  t.action = n;
  t.state = policy::SparseState{{static_cast<std::uint32_t>(n % 64000)}, {0.5f}};
  return t;
}

TEST(ReplayBuffer, KeepsTheNewestCapacityTransitions) {
  ReplayBuffer replay(5);
  for (std::size_t n = 0; n < 12; ++n) replay.push(numbered(n));
  ASSERT_EQ(replay.size(), 5u);
  std::vector<std::size_t> held;
  for (std::size_t i = 0; i < replay.size(); ++i) held.push_back(replay[i].action);
  std::sort(held.begin(), held.end());
  EXPECT_EQ(held, (std::vector<std::size_t>{7, 8, 9, 10, 11}));
  EXPECT_THROW(ReplayBuffer(0), std::invalid_argument);
}

TEST(ReplayBuffer, SamplesUniformlyWithReplacementFromItsSeed) {
  ReplayBuffer replay(100);
  for (std::size_t n = 0; n < 10; ++n) replay.push(numbered(n));
  simulator::Rng a(4), b(4);
  EXPECT_EQ(replay.sample(16, a), replay.sample(16, b));
  simulator::Rng rng(5);
  std::vector<int> counts(10, 0);
  for (int k = 0; k < 2000; ++k) {
    for (std::size_t i : replay.sample(16, rng)) ++counts[i];
  }
  for (int c : counts) EXPECT_NEAR(c, 3200, 300);  // 32,000 draws over 10 items
  EXPECT_THROW((void)ReplayBuffer(3).sample(1, rng), std::logic_error);
}

TEST(ReplayBuffer, StatesStaySparse) {
  ReplayBuffer replay(50);
  for (std::size_t n = 0; n < 50; ++n) {
    Transition t = numbered(n);
    t.state =
        policy::SparseState{std::vector<std::uint32_t>(240, 1), std::vector<float>(240, 0.5f)};
    t.next_state = t.state;
    replay.push(std::move(t));
  }
  // 50 transitions of two 240-entry states: 50 x 2 x 240 x 8 bytes, not 50 x 2 x 256 KB.
  EXPECT_EQ(replay.state_bytes(), 50u * 2u * 240u * 8u);
}

TEST(ReplayBuffer, CountsTheBytesOfRelativeStates) {
  ReplayBuffer replay(10);
  policy::RelativeState s;
  for (policy::RelativeView& v : s.views) {
    v.own.assign(8, 0.0f);
    v.elements.assign(std::size_t{3} * 13, 0.0f);
    v.own.shrink_to_fit();
    v.elements.shrink_to_fit();
  }
  Transition t;
  t.state = s;
  t.next_state = s;
  replay.push(t);
  // Two states of two views, each 8 own + 39 element floats.
  EXPECT_EQ(replay.state_bytes(), 2u * 2u * (8u + 39u) * 4u);
}

}  // namespace
}  // namespace atc::trainer
