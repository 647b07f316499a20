// Experience replay holding encoded states (the grid's sparse), sampled uniformly with replacement
// (SB2's ReplayBuffer).
#pragma once

#include <cstddef>
#include <vector>

#include "atc/policy/state_encoder.hpp"
#include "atc/simulator/random.hpp"

namespace atc::trainer {

/// One transition of the decision process.
struct Transition {
  policy::EncodedState state;
  std::size_t action = 0;
  double reward = 0.0;
  policy::EncodedState next_state;
  std::vector<bool> next_mask;  ///< feasible actions in next_state (for the masked max)
  bool done = false;
  int horizon =
      1;  ///< environment steps the reward spans (n-step): the target discounts by gamma^horizon
  /// At a scenario's start, with label targets (DqnLearner::use_start_labels): each action's
  /// known return (NaN where it is not known: masked or open), else empty.
  std::vector<float> known_returns;
};

/// A ring of at most `capacity` transitions (the oldest overwritten), states kept sparse: a
/// 64,000-cell state of 30 aircraft costs ~2 KB instead of 256 KB.
class ReplayBuffer {
 public:
  explicit ReplayBuffer(std::size_t capacity);

  /// Stores a transition; returns its slot (the index operator[] reaches it by).
  std::size_t push(Transition t);
  std::size_t size() const { return items_.size(); }
  std::size_t capacity() const { return capacity_; }
  const Transition& operator[](std::size_t i) const { return items_[i]; }

  /// `batch` indices drawn uniformly with replacement from [0, size()) with the replay stream.
  std::vector<std::size_t> sample(std::size_t batch, simulator::Rng& rng) const;
  /// Bytes held by the stored states (for the memory report).
  std::size_t state_bytes() const;

 private:
  std::size_t capacity_;
  std::size_t next_ = 0;
  std::vector<Transition> items_;
};

}  // namespace atc::trainer
