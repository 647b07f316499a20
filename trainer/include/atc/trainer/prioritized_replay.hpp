// Proportional prioritised replay (Schaul et al. 2016) as Stable-Baselines 2 implements it.
#pragma once

#include <cstddef>
#include <vector>

#include "atc/simulator/random.hpp"
#include "atc/trainer/replay_buffer.hpp"

namespace atc::trainer {

/// A replay buffer whose transitions are drawn with probability p_i^alpha / sum p^alpha, each
/// with the importance weight (N P(i))^-beta / max_j (N P(j))^-beta. A new transition gets the
/// largest priority seen so far (1 at first); update() sets |TD error| + epsilon. Sum and min
/// are kept in segment trees: O(log N) per draw and update.
class PrioritizedReplay {
 public:
  PrioritizedReplay(std::size_t capacity, double alpha);

  void push(Transition t);
  std::size_t size() const { return buffer_.size(); }
  const Transition& operator[](std::size_t i) const { return buffer_[i]; }
  const ReplayBuffer& buffer() const { return buffer_; }

  /// `batch` independent proportional draws (with replacement) with the replay stream; their
  /// importance weights for exponent `beta` in *weights.
  std::vector<std::size_t> sample(std::size_t batch, double beta, simulator::Rng& rng,
                                  std::vector<double>* weights) const;
  /// New priorities (> 0) for sampled slots.
  void update(const std::vector<std::size_t>& slots, const std::vector<double>& priorities);

 private:
  void set(std::size_t slot, double priority_alpha);
  std::size_t find_prefix(double mass) const;

  ReplayBuffer buffer_;
  double alpha_;
  double max_priority_ = 1.0;
  std::size_t leaves_ = 1;  // a power of two >= capacity
  std::vector<double> sum_, min_;
};

}  // namespace atc::trainer
