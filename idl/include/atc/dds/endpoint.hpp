// Type-erased writer and reader cores (Fast DDS behind a pimpl) used by Writer<T> and Reader<T>.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/topics.hpp"

namespace atc::dds {

class Participant;

enum class WriteStatus {
  kOk,
  kTooLong,   ///< a string or sequence exceeds its IDL bound; nothing was written
  kDdsError,  ///< Fast DDS refused the operation (e.g. out of resources)
};

/// The outcome of a write or an end of instance.
struct [[nodiscard]] WriteResult {
  WriteStatus status = WriteStatus::kOk;
  std::string message;  ///< empty when ok; names the field and bound for kTooLong
  bool ok() const noexcept { return status == WriteStatus::kOk; }
  explicit operator bool() const noexcept { return ok(); }
};

/// The life of an instance as a reader sees it.
enum class InstanceState {
  kAlive,
  kDisposed,   ///< a writer disposed it (the instance ended)
  kNoWriters,  ///< every writer of it unregistered or is gone
};

/// Identifies an instance (the DDS instance handle: key hash).
using InstanceKey = std::array<std::uint8_t, 16>;

/// What a reader knows about one taken sample besides its data.
struct SampleMeta {
  bool valid_data = false;  ///< false: only the instance state changed
  InstanceState state = InstanceState::kAlive;
  std::int64_t reception_time_ns = 0;  ///< DDS reception timestamp, Unix epoch ns (local clock)
  std::int64_t source_time_ns = 0;     ///< the writer's source timestamp, Unix epoch ns
  InstanceKey instance{};              ///< the instance (key hash)
  InstanceKey writer{};                ///< the writer that sent it (its GUID)
};

namespace detail {

/// Writer on one topic with that topic's ICD QoS and kMaxInstances limits. Thread safe.
class WriterCore {
 public:
  WriterCore(const Participant& participant, Topic topic);
  ~WriterCore();
  WriterCore(const WriterCore&) = delete;
  WriterCore& operator=(const WriterCore&) = delete;

  /// `sample` points to the generated type of `topic`.
  WriteResult write(const void* sample, const BoundCheck& check);
  WriteResult end_instance(const void* sample, const BoundCheck& check);
  WriteResult dispose_instance(const void* sample, const BoundCheck& check);
  std::size_t matched_readers() const;
  bool wait_for_readers(std::size_t count, std::chrono::milliseconds timeout) const;
  std::uint64_t refused_too_long() const noexcept;
  std::uint64_t failed() const noexcept;
  Topic topic() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reader on one topic with that topic's ICD QoS and kMaxInstances limits, polled through a
/// wait-set from the caller's thread. Its only listener (subscription matched) just records a
/// departing writer and wakes the wait-set. take_next() from one thread at a time; wake() from
/// any.
/// The most samples per instance a reader may keep (ReaderCore's history_depth).
inline constexpr std::size_t kMaxHistoryDepth = 64;

class ReaderCore {
 public:
  ReaderCore(const Participant& participant, Topic topic, std::size_t history_depth = 1);
  ~ReaderCore();
  ReaderCore(const ReaderCore&) = delete;
  ReaderCore& operator=(const ReaderCore&) = delete;

  /// Blocks until data may be available, wake() is called or `timeout` passes.
  /// Returns false on timeout.
  bool wait(std::chrono::nanoseconds timeout);
  /// Takes one sample into `sample` (the generated type of the topic). False when none.
  bool take_next(void* sample, SampleMeta& meta);
  /// Pops one writer that stopped matching (gone, lost or deleted) since the last call; false
  /// when none. Fast DDS only changes instance states when a writer goes, without a sample, so
  /// Reader<T> turns these into kNoWriters notifications itself.
  bool take_gone_writer(InstanceKey& writer);
  /// Makes a blocked (or the next) wait() return at once.
  void wake();
  std::size_t matched_writers() const;
  bool wait_for_writers(std::size_t count, std::chrono::milliseconds timeout) const;
  /// Samples that take_next() dropped because a string or sequence exceeded its IDL bound
  /// (atm/tracks, atm/flight_plans and atm/clearances are checked; other topics count 0).
  /// Thread safe.
  std::uint64_t refused_too_long() const noexcept;
  Topic topic() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace detail
}  // namespace atc::dds
