// The replay ring and its uniform sampling.
#include "atc/trainer/replay_buffer.hpp"

#include <algorithm>
#include <stdexcept>

namespace atc::trainer {

ReplayBuffer::ReplayBuffer(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("replay buffer: capacity must be positive");
  items_.reserve(std::min<std::size_t>(capacity, 4096));
}

std::size_t ReplayBuffer::push(Transition t) {
  const std::size_t slot = next_;
  if (items_.size() < capacity_) {
    items_.push_back(std::move(t));
  } else {
    items_[slot] = std::move(t);
  }
  next_ = (next_ + 1) % capacity_;
  return slot;
}

std::vector<std::size_t> ReplayBuffer::sample(std::size_t batch, simulator::Rng& rng) const {
  if (items_.empty()) throw std::logic_error("replay buffer: sampling an empty buffer");
  std::vector<std::size_t> out(batch);
  const auto last = static_cast<std::int64_t>(items_.size()) - 1;
  for (std::size_t& i : out) i = static_cast<std::size_t>(simulator::uniform_int(rng, 0, last));
  return out;
}

namespace {

std::size_t bytes_of(const policy::EncodedState& state) {
  if (const auto* s = std::get_if<policy::SparseState>(&state))
    return s->index.capacity() * sizeof(std::uint32_t) + s->value.capacity() * sizeof(float);
  std::size_t bytes = 0;
  for (const policy::RelativeView& v : std::get<policy::RelativeState>(state).views)
    bytes += (v.own.capacity() + v.elements.capacity()) * sizeof(float);
  return bytes;
}

}  // namespace

std::size_t ReplayBuffer::state_bytes() const {
  std::size_t bytes = 0;
  for (const Transition& t : items_) bytes += bytes_of(t.state) + bytes_of(t.next_state);
  return bytes;
}

}  // namespace atc::trainer
