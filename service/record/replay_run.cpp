// atc-replay's writers and pacing.
#include "replay_run.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <variant>

#include "atc/common/log.hpp"
#include "atc/common/playback_pacer.hpp"
#include "atc/dds/progress_pacer.hpp"
#include "atc/dds/writer.hpp"
#include "atc/icd/utc_time.hpp"

namespace atc::service::record {
namespace {

using Clock = std::chrono::steady_clock;

// How long --wait-readers waits at most, for all the topics together.
constexpr std::chrono::seconds kReaderWait{10};
constexpr std::uint64_t kLoggedRefusals = 10;
constexpr std::chrono::seconds kProgressInterval{10};
constexpr std::chrono::milliseconds kLastDelivery{500};

// A writer for each topic replayed (others stay empty), and what each wrote.
struct Writers {
  std::tuple<
      std::unique_ptr<dds::Writer<icd::Track>>, std::unique_ptr<dds::Writer<icd::FlightPlan>>,
      std::unique_ptr<dds::Writer<icd::Clearance>>, std::unique_ptr<dds::Writer<icd::Conflict>>,
      std::unique_ptr<dds::Writer<icd::Advisory>>, std::unique_ptr<dds::Writer<icd::ServiceHealth>>>
      writers;
  std::array<std::uint64_t, dds::kAllTopics.size()> written{};
  std::array<std::uint64_t, dds::kAllTopics.size()> disposed{};
  std::uint64_t refused = 0;

  template <class T>
  dds::Writer<T>& writer() const {
    return *std::get<std::unique_ptr<dds::Writer<T>>>(writers);
  }
  void open(dds::Topic topic, const dds::Participant& p) {
    dds::visit_topic(topic, [&]<class T>() {
      std::get<std::unique_ptr<dds::Writer<T>>>(writers) = std::make_unique<dds::Writer<T>>(p);
    });
  }
  bool wait_for_readers(dds::Topic topic, std::size_t count,
                        std::chrono::milliseconds timeout) const {
    return dds::visit_topic(
        topic, [&]<class T>() { return writer<T>().wait_for_readers(count, timeout); });
  }
  void publish(const recording::RecordedSample& row) {
    std::visit(
        [&](const auto& sample) {
          using T = std::decay_t<decltype(sample)>;
          dds::Writer<T>& w = writer<T>();
          const auto topic = static_cast<std::size_t>(dds::TopicOf<T>::value);
          const dds::WriteResult r = row.disposed ? w.dispose_instance(sample) : w.write(sample);
          if (!r) {
            // The first few are logged; the summary counts them all.
            if (++refused <= kLoggedRefusals)
              common::log_warn("{} not replayed: {}", dds::topic_name(dds::TopicOf<T>::value),
                               r.message);
          } else {
            ++(row.disposed ? disposed : written)[topic];
          }
        },
        row.message);
  }
};

}  // namespace

nlohmann::ordered_json run_replay(const dds::Participant& participant,
                                  const recording::RecordingReader& recording,
                                  const ReplayOptions& options, const std::atomic<bool>& stop) {
  const Clock::time_point started = Clock::now();
  Writers writers;
  std::vector<const recording::TableSchema*> tables;
  for (const dds::Topic t : options.topics) {
    writers.open(t, participant);
    tables.push_back(recording::find_table(dds::topic_name(t)));
  }
  // Each topic waits for its readers within one budget, so that a topic nobody reads costs it.
  const Clock::time_point wait_end = started + kReaderWait;
  for (const dds::Topic t : options.topics) {
    if (options.wait_readers == 0) break;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::max(Clock::duration::zero(), wait_end - Clock::now()));
    if (!writers.wait_for_readers(t, options.wait_readers, left)) {
      common::log_warn("{}: fewer than {} readers after {} s; replaying anyway", dds::topic_name(t),
                       options.wait_readers, kReaderWait.count());
    }
  }
  dds::ProgressPacer progress(participant,
                              {options.paced_by, options.pace_margin_s, dds::kRejectionStallS},
                              [&stop] { return stop.load(); });
  if (progress.active()) progress.wait_for_all();
  if (options.wait_readers > 0) std::this_thread::sleep_for(dds::kDiscoverySettle);
  recording::RecordingCursor rows = recording.read(tables, options.window);
  common::PlaybackPacer pacer(options.rate, options.fast);
  std::optional<std::int64_t> first_ns;
  std::int64_t last_ns = 0;
  std::uint64_t rows_played = 0;
  Clock::time_point next_progress = started + kProgressInterval;
  while (const std::optional<recording::RecordedSample> row = rows.next()) {
    if (!pacer.wait_until_due(row->data_time_ns, stop)) break;
    if (progress.active() && !progress.wait_until(row->data_time_ns)) break;
    // A dispose follows its instance's last sample (its data time is that sample's): sent at
    // once, a reader with one sample of history took the dispose in its place, the sample was
    // never processed, and the pacer stalled on it (38 times in the Swiss day with 200 copies).
    if (row->disposed && progress.active() && !progress.wait_processed(row->data_time_ns)) break;
    if (!first_ns) first_ns = row->data_time_ns;
    last_ns = row->data_time_ns;
    writers.publish(*row);
    progress.sent(row->data_time_ns);
    ++rows_played;
    if (Clock::now() >= next_progress) {
      common::log_info("replayed {} rows, data time {}", rows_played, icd::format_utc(last_ns));
      next_progress += kProgressInterval;
    }
  }
  // The last samples reach the readers a moment after they are written (delivered on DDS's own
  // threads); a writer deleted before that takes them with it.
  if (rows_played > 0 && !stop.load()) std::this_thread::sleep_for(kLastDelivery);
  if (progress.active() && rows_played > 0) progress.wait_processed(last_ns);
  nlohmann::ordered_json topics = nlohmann::ordered_json::object();
  for (const dds::Topic t : options.topics) {
    const auto i = static_cast<std::size_t>(t);
    topics[std::string(dds::topic_name(t))] = {{"written", writers.written[i]},
                                               {"disposed", writers.disposed[i]}};
  }
  return {{"topics", std::move(topics)},
          {"refused", writers.refused},
          {"first_data_time_ns", first_ns.value_or(0)},
          {"last_data_time_ns", last_ns},
          {"pace_stalls", progress.stalls()},
          {"wall_s", std::chrono::duration<double>(Clock::now() - started).count()}};
}

}  // namespace atc::service::record
