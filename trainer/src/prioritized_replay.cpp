// Proportional prioritised replay over segment trees of sums and minima.
#include "atc/trainer/prioritized_replay.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace atc::trainer {

PrioritizedReplay::PrioritizedReplay(std::size_t capacity, double alpha)
    : buffer_(capacity), alpha_(alpha) {
  while (leaves_ < capacity) leaves_ *= 2;
  sum_.assign(2 * leaves_, 0.0);
  min_.assign(2 * leaves_, std::numeric_limits<double>::infinity());
}

void PrioritizedReplay::set(std::size_t slot, double priority_alpha) {
  std::size_t i = slot + leaves_;
  sum_[i] = priority_alpha;
  min_[i] = priority_alpha;
  for (i /= 2; i >= 1; i /= 2) {
    sum_[i] = sum_[2 * i] + sum_[2 * i + 1];
    min_[i] = std::min(min_[2 * i], min_[2 * i + 1]);
  }
}

void PrioritizedReplay::push(Transition t) {
  const std::size_t slot = buffer_.push(std::move(t));
  set(slot, std::pow(max_priority_, alpha_));
}

std::size_t PrioritizedReplay::find_prefix(double mass) const {
  std::size_t i = 1;
  while (i < leaves_) {
    if (sum_[2 * i] > mass) {
      i = 2 * i;
    } else {
      mass -= sum_[2 * i];
      i = 2 * i + 1;
    }
  }
  // Rounding can step past the stored slots: stay on the last one.
  return std::min(i - leaves_, buffer_.size() - 1);
}

std::vector<std::size_t> PrioritizedReplay::sample(std::size_t batch, double beta,
                                                   simulator::Rng& rng,
                                                   std::vector<double>* weights) const {
  if (buffer_.size() == 0) throw std::logic_error("prioritised replay: sampling an empty buffer");
  const double total = sum_[1];
  const auto n = static_cast<double>(buffer_.size());
  const double max_weight = std::pow(min_[1] / total * n, -beta);
  std::vector<std::size_t> out(batch);
  if (weights != nullptr) weights->resize(batch);
  for (std::size_t k = 0; k < batch; ++k) {
    out[k] = find_prefix(simulator::uniform(rng, 0.0, 1.0) * total);
    if (weights != nullptr)
      (*weights)[k] = std::pow(sum_[out[k] + leaves_] / total * n, -beta) / max_weight;
  }
  return out;
}

void PrioritizedReplay::update(const std::vector<std::size_t>& slots,
                               const std::vector<double>& priorities) {
  for (std::size_t k = 0; k < slots.size(); ++k) {
    if (!(priorities[k] > 0.0) || !std::isfinite(priorities[k]))
      throw std::invalid_argument("prioritised replay: priorities must be positive and finite");
    set(slots[k], std::pow(priorities[k], alpha_));
    max_priority_ = std::max(max_priority_, priorities[k]);
  }
}

}  // namespace atc::trainer
