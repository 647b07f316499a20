// Typed writer of one ICD topic with the ICD's QoS and resource limits.
#pragma once

#include <chrono>
#include <cstdint>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/codec.hpp"
#include "atc/dds/endpoint.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"

namespace atc::dds {

/// How long after wait_for_readers() returns a program waits before its first best-effort
/// sample: the writer has matched the readers, they match it a moment later (discovery runs
/// both ways), and a best-effort sample written before that is lost to them.
inline constexpr std::chrono::milliseconds kDiscoverySettle{500};

/// Writes samples of T on TopicOf<T>::value: an ICD message (icd::Track, ...), converted and
/// checked against the IDL's bounds here, or the generated type (atm::Track, ..., where "atm.h"
/// is included), checked by the BoundCheck its conversion filled. Thread safe.
template <class T>
class Writer {
 public:
  static constexpr Topic kTopic = TopicOf<T>::value;

  /// Creates the DataWriter. Throws DdsError.
  explicit Writer(const Participant& participant) : core_(participant, kTopic) {}

  /// Writes `sample` unless a string or sequence exceeds its IDL bound (a generated sample: or
  /// `check`, filled while converting into it, holds a violation): then nothing is written, the
  /// refusal is counted and the result names the field and bound. Never throws. Reliable write:
  /// ~35 us; best effort ~15 us.
  WriteResult write(const T& sample) requires PlainMessage<T> {
    return detail::send(core_, detail::WriteOp::kWrite, sample);
  }
  WriteResult write(const T& sample, const BoundCheck& check = {}) requires(!PlainMessage<T>) {
    return core_.write(&sample, check);
  }

  /// Ends an instance: writes `final_sample` (the caller sets state = CONFLICT_ENDED where the
  /// type has one), then disposes and unregisters the instance, so that its slot is freed.
  /// Never throws.
  WriteResult end_instance(const T& final_sample) requires PlainMessage<T> {
    return detail::send(core_, detail::WriteOp::kEnd, final_sample);
  }
  WriteResult end_instance(const T& final_sample,
                           const BoundCheck& check = {}) requires(!PlainMessage<T>) {
    return core_.end_instance(&final_sample, check);
  }

  /// Ends an instance whose type cannot say so in its data (a track, a flight plan): disposes
  /// and unregisters it without writing a sample (a repeated last report would reach readers as
  /// a sample out of time order). Only the key fields of `key_sample` matter. Never throws.
  WriteResult dispose_instance(const T& key_sample) requires PlainMessage<T> {
    return detail::send(core_, detail::WriteOp::kDispose, key_sample);
  }
  WriteResult dispose_instance(const T& key_sample,
                               const BoundCheck& check = {}) requires(!PlainMessage<T>) {
    return core_.dispose_instance(&key_sample, check);
  }

  /// Readers currently matched.
  std::size_t matched_readers() const { return core_.matched_readers(); }
  /// Waits up to `timeout` for at least `count` matched readers; returns whether they came.
  bool wait_for_readers(std::size_t count, std::chrono::milliseconds timeout) const {
    return core_.wait_for_readers(count, timeout);
  }
  /// Samples refused because a value exceeded its bound.
  std::uint64_t refused_too_long() const noexcept { return core_.refused_too_long(); }
  /// Operations Fast DDS refused.
  std::uint64_t failed() const noexcept { return core_.failed(); }

 private:
  detail::WriterCore core_;
};

}  // namespace atc::dds
