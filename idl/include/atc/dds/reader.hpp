// Typed reader of one ICD topic, taken from the program's own thread (wait-set, no listener).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "atc/dds/codec.hpp"
#include "atc/dds/endpoint.hpp"
#include "atc/dds/participant.hpp"
#include "atc/dds/topics.hpp"

namespace atc::dds {

/// One taken sample. When `meta.valid_data` is false the sample only reports an instance
/// state change (disposed, or its writers gone); `data` then holds the instance's last valid
/// sample if this reader saw one (`known`), else a default-constructed T.
template <class T>
struct Received {
  T data{};
  SampleMeta meta{};
  bool known = true;  ///< false only for a state change of an instance never seen with data
};

/// Reads T (an ICD message, converted here, or the generated type) on TopicOf<T>::value with the
/// topic's ICD QoS. Nothing runs on DDS threads: the caller's thread waits and takes. When the last
/// writer of an instance goes away (deleted, crashed, lost), take() reports the instance once with
/// state kNoWriters and forgets it, so that readers can drop it (ICD). take() from one thread at a
/// time; wake() from any thread.
template <class T>
class Reader {
 public:
  static constexpr Topic kTopic = TopicOf<T>::value;

  /// Creates the DataReader. It keeps the last `history_depth` samples of each instance until
  /// taken: 1 as the ICD's QoS says, more (at most kMaxHistoryDepth) for a recorder that must
  /// see every change a writer makes (history depth does not affect matching). Throws DdsError.
  explicit Reader(const Participant& participant, std::size_t history_depth = 1)
      : core_(participant, kTopic, history_depth) {}

  /// Takes up to `max_samples` samples (plus any writer-gone notifications), in the order they
  /// arrived (their reception timestamps; Fast DDS hands several waiting samples over instance
  /// by instance, in key order, so that a newer sample of one aircraft came before an older one
  /// of another); when none is waiting, first blocks up to `timeout` (or until wake()). Returns
  /// an empty vector on timeout. Never throws except std::bad_alloc.
  std::vector<Received<T>> take(std::chrono::nanoseconds timeout, std::size_t max_samples = 1024) {
    std::vector<Received<T>> out;
    take_into(out, max_samples);
    if (out.empty() && core_.wait(timeout)) {
      take_into(out, max_samples);
    }
    const auto arrived_before = [](const Received<T>& a, const Received<T>& b) {
      return a.meta.reception_time_ns < b.meta.reception_time_ns;
    };
    // Usually in order already (one instance, or one sample each): no allocation then.
    if (!std::is_sorted(out.begin(), out.end(), arrived_before))
      std::stable_sort(out.begin(), out.end(), arrived_before);
    return out;
  }

  /// Makes a blocked take() return early (e.g. on shutdown).
  void wake() { core_.wake(); }
  std::size_t matched_writers() const { return core_.matched_writers(); }
  /// Waits up to `timeout` for at least `count` matched writers; returns whether they came.
  bool wait_for_writers(std::size_t count, std::chrono::milliseconds timeout) const {
    return core_.wait_for_writers(count, timeout);
  }
  /// Instances currently known alive to this reader (those seen with data and not ended).
  std::size_t known_instances() const noexcept { return last_.size(); }
  /// Samples received but never delivered because a string or sequence exceeded its IDL bound
  /// (a non-conforming writer's; the generated code would have truncated it). Thread safe.
  std::uint64_t refused_too_long() const noexcept { return core_.refused_too_long(); }

 private:
  struct KeyHash {
    std::size_t operator()(const InstanceKey& key) const noexcept {
      return std::hash<std::string_view>{}(
          std::string_view(reinterpret_cast<const char*>(key.data()), key.size()));
    }
  };

  struct Entry {
    T data;
    std::vector<InstanceKey> writers;  ///< writers seen writing the instance
  };

  void take_into(std::vector<Received<T>>& out, std::size_t max_samples) {
    while (out.size() < max_samples) {
      Received<T> r;
      bool taken = false;
      if constexpr (PlainMessage<T>) {
        taken = detail::take_next(core_, r.data, r.meta);
      } else {
        taken = core_.take_next(&r.data, r.meta);
      }
      if (!taken) break;
      if (r.meta.valid_data) {
        Entry& e = last_[r.meta.instance];
        e.data = r.data;
        if (std::find(e.writers.begin(), e.writers.end(), r.meta.writer) == e.writers.end()) {
          e.writers.push_back(r.meta.writer);
        }
      } else {
        auto it = last_.find(r.meta.instance);
        r.known = it != last_.end();
        if (r.known) {
          r.data = it->second.data;
          if (r.meta.state != InstanceState::kAlive) {
            last_.erase(it);
          }
        }
      }
      out.push_back(std::move(r));
    }
    // Fast DDS marks the instances of a departed writer NOT_ALIVE_NO_WRITERS without a sample:
    // report every instance that has no writer left.
    InstanceKey gone;
    while (core_.take_gone_writer(gone)) {
      const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count();
      for (auto it = last_.begin(); it != last_.end();) {
        std::vector<InstanceKey>& w = it->second.writers;
        w.erase(std::remove(w.begin(), w.end(), gone), w.end());
        if (!w.empty()) {
          ++it;
          continue;
        }
        Received<T> r;
        r.data = std::move(it->second.data);
        r.meta.valid_data = false;
        r.meta.state = InstanceState::kNoWriters;
        r.meta.reception_time_ns = static_cast<std::int64_t>(now_ns);
        r.meta.instance = it->first;
        r.meta.writer = gone;
        out.push_back(std::move(r));
        it = last_.erase(it);
      }
    }
  }

  detail::ReaderCore core_;
  std::unordered_map<InstanceKey, Entry, KeyHash> last_;
};

}  // namespace atc::dds
