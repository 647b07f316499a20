// atc-record's readers and commits.
#include "record_run.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "atc/common/log.hpp"
#include "atc/common/wall_clock.hpp"
#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atc/recording/recording_schema.hpp"

namespace atc::service::record {
namespace {

using Clock = std::chrono::steady_clock;

// Each reader keeps this many samples of an instance until taken, so that a writer's quick
// succession of changes (an advisory republished, then ended) is recorded whole.
constexpr std::size_t kHistoryDepth = 16;
// How often the rows committed so far are logged.
constexpr std::chrono::seconds kProgressInterval{10};

// What one topic's thread counts.
struct TopicCounts {
  std::atomic<std::uint64_t> received{0};  ///< samples, and state changes of known instances
  std::atomic<std::uint64_t> unknown_state_changes{0};
};

// Shared by the threads: the first failure stops them all and is rethrown by run_record.
struct Failure {
  std::mutex mutex;
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  void set(std::exception_ptr e) {
    const std::lock_guard lock(mutex);
    if (!error) error = std::move(e);
    failed = true;
  }
};

// atc-record's own atm/health: the newest data time of the samples taken, published once a
// second and, as it moves, at once when it passes a data second, else as soon as the progress
// interval has passed since the last (docs/ICD.md, "Pacing"), on a thread of its own, so that a
// publisher paced by it never waits for the next sample or the next second.
class RecorderHealth {
 public:
  RecorderHealth(const dds::Participant& participant, std::string instance, double interval_s)
      : writer_(participant),
        instance_(std::move(instance)),
        interval_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s))),
        thread_([this] { run(); }) {}
  ~RecorderHealth() {
    {
      const std::lock_guard lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  RecorderHealth(const RecorderHealth&) = delete;
  RecorderHealth& operator=(const RecorderHealth&) = delete;

  /// Whether `h` is this recorder's own (not recorded).
  bool is_own(const icd::ServiceHealth& h) const { return h.instance == instance_; }
  /// A sample of `data_time_ns` was taken (from any topic's thread).
  void taken(std::int64_t data_time_ns, bool is_health) {
    const std::lock_guard lock(mutex_);
    ++taken_;
    if (is_health || data_time_ns <= through_ns_) return;
    const bool second_passed = data_time_ns / kSecondNs != through_ns_ / kSecondNs;
    through_ns_ = data_time_ns;
    // The thread is woken when it has something new to do at once: progress when there was none
    // pending, or a data second passed; further progress waits for the interval it sleeps to.
    const bool wake = !pending_ || (second_passed && !second_passed_);
    pending_ = true;
    second_passed_ = second_passed_ || second_passed;
    if (wake) wake_.notify_all();
  }

 private:
  static constexpr std::int64_t kSecondNs = 1'000'000'000;

  void run() {
    std::unique_lock lock(mutex_);
    while (!done_) {
      const Clock::time_point now = Clock::now();
      if (now - published_ >= std::chrono::seconds(1) ||
          (pending_ && (second_passed_ || now - published_ >= interval_))) {
        publish_locked();
        continue;
      }
      const Clock::time_point next =
          pending_ ? published_ + interval_ : published_ + std::chrono::seconds(1);
      wake_.wait_until(lock, next);
    }
  }

  void publish_locked() {
    icd::ServiceHealth h;
    h.instance = instance_;
    h.time_ns = common::wall_clock_ns();
    h.data_time_ns = through_ns_;
    h.processed_through_ns = through_ns_;
    h.samples_received = h.samples_processed = taken_;
    h.state = icd::HealthState::kRunning;
    if (const dds::WriteResult r = writer_.write(h); !r)
      common::log_warn("atm/health not written: {}", r.message);
    published_ = Clock::now();
    pending_ = second_passed_ = false;
  }

  dds::Writer<icd::ServiceHealth> writer_;
  std::string instance_;
  Clock::duration interval_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::int64_t through_ns_ = 0;
  std::uint64_t taken_ = 0;
  bool pending_ = false, second_passed_ = false, done_ = false;
  Clock::time_point published_{};
  std::thread thread_;  // last: started once the rest is made
};

// One topic's thread: takes every sample and appends it.
class TopicRecorder {
 public:
  virtual ~TopicRecorder() = default;
  virtual void wake() = 0;
  TopicCounts counts;
  std::thread thread;
};

template <class T>
class TypedRecorder final : public TopicRecorder {
 public:
  explicit TypedRecorder(const dds::Participant& participant)
      : reader_(participant, kHistoryDepth) {}

  void start(recording::RecordingWriter& writer, RecorderHealth& health,
             const std::atomic<bool>& done, Failure& failure) {
    thread = std::thread([this, &writer, &health, &done, &failure] {
      try {
        std::size_t writers = 0;
        while (!done.load() && !failure.failed.load()) {
          if (const std::size_t now = reader_.matched_writers(); now != writers) {
            common::log_info("{}: {} writer{} matched", dds::topic_name(dds::TopicOf<T>::value),
                             now, now == 1 ? "" : "s");
            writers = now;
          }
          for (const dds::Received<T>& r : reader_.take(std::chrono::milliseconds(100))) {
            if (!r.meta.valid_data && !r.known) {
              counts.unknown_state_changes.fetch_add(1);
              continue;
            }
            // Its own progress is no sample of what it records.
            if constexpr (std::is_same_v<T, icd::ServiceHealth>)
              if (health.is_own(r.data)) continue;
            counts.received.fetch_add(1);
            writer.append(r.data, r.meta.reception_time_ns, !r.meta.valid_data);
            health.taken(recording::data_time_of(r.data), std::is_same_v<T, icd::ServiceHealth>);
          }
        }
      } catch (...) {
        failure.set(std::current_exception());
      }
    });
  }
  void wake() override { reader_.wake(); }

 private:
  dds::Reader<T> reader_;
};

std::unique_ptr<TopicRecorder> start_recorder(dds::Topic topic, const dds::Participant& p,
                                              recording::RecordingWriter& w, RecorderHealth& h,
                                              const std::atomic<bool>& done, Failure& f) {
  return dds::visit_topic(topic, [&]<class T>() -> std::unique_ptr<TopicRecorder> {
    auto r = std::make_unique<TypedRecorder<T>>(p);
    r->start(w, h, done, f);
    return r;
  });
}

}  // namespace

nlohmann::ordered_json run_record(const dds::Participant& participant,
                                  recording::RecordingWriter& writer, const RecordOptions& options,
                                  const std::atomic<bool>& stop) {
  const Clock::time_point started = Clock::now();
  std::atomic<bool> done{false};
  Failure failure;
  RecorderHealth health(participant, options.instance, options.progress_interval_s);
  std::vector<std::unique_ptr<TopicRecorder>> recorders;
  const auto finish = [&] {
    done = true;
    for (const auto& r : recorders) r->wake();
    for (const auto& r : recorders)
      if (r->thread.joinable()) r->thread.join();
  };
  try {
    for (const dds::Topic t : options.topics)
      recorders.push_back(start_recorder(t, participant, writer, health, done, failure));
    const auto interval = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(options.commit_interval_s));
    const auto end = started + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(options.duration_s));
    Clock::time_point next_commit = started + interval;
    Clock::time_point next_progress = started + kProgressInterval;
    while (!stop.load() && !failure.failed.load() &&
           (options.duration_s <= 0.0 || Clock::now() < end)) {
      Clock::time_point wake = std::min(next_commit, Clock::now() + std::chrono::milliseconds(100));
      if (options.duration_s > 0.0) wake = std::min(wake, end);
      std::this_thread::sleep_until(wake);
      if (Clock::now() >= next_commit) {
        writer.commit(common::wall_clock_ns());
        next_commit += interval;
      }
      if (Clock::now() >= next_progress) {
        std::uint64_t rows = 0;
        for (const dds::Topic t : options.topics)
          rows += writer.rows_committed(*recording::find_table(dds::topic_name(t)));
        common::log_info("{} rows committed", rows);
        next_progress += kProgressInterval;
      }
    }
  } catch (...) {
    finish();
    throw;
  }
  finish();
  if (failure.error) std::rethrow_exception(failure.error);
  writer.commit(common::wall_clock_ns());

  nlohmann::ordered_json topics = nlohmann::ordered_json::object();
  std::uint64_t unknown = 0;
  for (std::size_t i = 0; i < options.topics.size(); ++i) {
    const std::string name(dds::topic_name(options.topics[i]));
    topics[name] = {{"received", recorders[i]->counts.received.load()},
                    {"rows", writer.rows_committed(*recording::find_table(name))}};
    unknown += recorders[i]->counts.unknown_state_changes.load();
  }
  return {{"topics", std::move(topics)},
          {"unknown_state_changes", unknown},
          {"wall_s", std::chrono::duration<double>(Clock::now() - started).count()}};
}

}  // namespace atc::service::record
