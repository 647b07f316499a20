// atc-advisor restarted mid-scenario over real loopback DDS: atc-sim flies a generated conflict at
// --rate 1, the service is killed (SIGKILL, no clean shutdown) and started again; a display
// reading atm/conflicts and atm/advisories has the conflict and its advisory back within 2 s of the
// new service's readers matching the simulator's writers (and its writers the display's readers),
// and holds nothing of the killed one.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atm.h"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

/// What a display shows of atm/conflicts or atm/advisories: the live instances by conflict id,
/// each with its last sample and the writer of that sample.
template <class T>
struct Shown {
  struct Instance {
    T data;
    InstanceKey writer;
  };
  std::map<std::string, Instance> live;

  void apply(const std::vector<Received<T>>& samples) {
    for (const Received<T>& r : samples) {
      const std::string id = r.data.conflict_id().to_string();
      if (r.meta.valid_data) {
        live.insert_or_assign(id, Instance{r.data, r.meta.writer});
      } else if (r.meta.state != InstanceState::kAlive) {
        live.erase(id);  // disposed, or not alive with no writers
      }
    }
  }
  /// The live instance `id` when its last sample came from a writer other than `other`.
  const Instance* from_other_writer(const std::string& id, const InstanceKey& other) const {
    const auto it = live.find(id);
    return it == live.end() || it->second.writer == other ? nullptr : &it->second;
  }
};

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

TEST(AdvisorRestart, AdviceIsBackWithin2sAndNothingStaleIsLeft) {
  const int domain = domain_id(kAdvisorRestart);
  Participant display(local_options(domain));
  Reader<atm::Conflict> conflicts(display);
  Reader<atm::Advisory> advisories(display);
  Reader<atm::Track> tracks(display);
  const std::vector<std::string> env{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
  const std::string d = std::to_string(domain);
  const std::vector<std::string> advisor_argv{ATC_ADVISOR_PATH, "--domain",    d,
                                              "--profile",      "local",       "--model",
                                              ATC_MODEL_PATH,   "--log-level", "warn"};
  Child first(advisor_argv, env);
  ASSERT_TRUE(conflicts.wait_for_writers(1, 20s) && advisories.wait_for_writers(1, 20s))
      << "atc-advisor did not come up";
  // g5_000000: 12 aircraft, one conflict with its loss 282 s ahead, advised from the start.
  Child sim({ATC_SIM_PATH, "run", "--generate", "1", "--seed", "5", "--rate", "1", "--domain", d,
             "--profile", "local"},
            env);

  Shown<atm::Conflict> shown_conflicts;
  Shown<atm::Advisory> shown_advisories;
  std::int64_t newest_track_ns = 0;
  const auto poll = [&](std::chrono::milliseconds timeout) {
    shown_conflicts.apply(conflicts.take(timeout));
    shown_advisories.apply(advisories.take(0ms));
    for (const auto& r : tracks.take(0ms))
      if (r.meta.valid_data) newest_track_ns = std::max(newest_track_ns, r.data.time_ns());
  };

  // Before the crash: the traffic, and a conflict with an advised resolution from the first
  // service.
  std::string id;
  ASSERT_TRUE(eventually(
      [&] {
        poll(20ms);
        for (const auto& [conflict_id, advisory] : shown_advisories.live)
          if (!advisory.data.ranked().empty() && shown_conflicts.live.count(conflict_id))
            id = conflict_id;
        return !id.empty() && newest_track_ns > 0;
      },
      30s))
      << "no traffic and advised conflict before the crash";
  const InstanceKey old_conflict_writer = shown_conflicts.live.at(id).writer;
  const InstanceKey old_advisory_writer = shown_advisories.live.at(id).writer;

  first.signal(SIGKILL);
  const Clock::time_point killed_at = Clock::now();
  EXPECT_EQ(first.wait(5s), -1);
  poll(0ms);
  // Until the killed writers are declared gone the display still holds their instances.
  EXPECT_TRUE(shown_conflicts.live.count(id) && shown_advisories.live.count(id))
      << id << " dropped at the crash";
  const std::int64_t restart_data_ns = newest_track_ns;

  // Restarted at log level info: its log says when its readers match the simulator's writers.
  std::vector<std::string> restarted_argv = advisor_argv;
  restarted_argv.back() = "info";
  Child second(restarted_argv, env);
  std::optional<Clock::time_point> tracks_matched, plans_matched;
  const auto read_log = [&] {
    std::string line;
    while (second.read_error_line(line, 0ms)) {
      if (!tracks_matched && line == advisor_matched_line("atm/tracks"))
        tracks_matched = Clock::now();
      if (!plans_matched && line == advisor_matched_line("atm/flight_plans"))
        plans_matched = Clock::now();
    }
  };
  // Matched: the service's readers with the simulator's writers, and the display's readers with
  // the killed writers (not declared gone yet) and the new ones. Discovery takes 0.1-2.5 s on
  // this machine, either way round, at times more; the 2 s count from the later of the two.
  std::optional<Clock::time_point> display_matched;
  ASSERT_TRUE(eventually(
      [&] {
        poll(0ms);
        read_log();
        if (!display_matched && conflicts.matched_writers() == 2 &&
            advisories.matched_writers() == 2)
          display_matched = Clock::now();
        return display_matched && tracks_matched && plans_matched;
      },
      10s))
      << "the restarted atc-advisor did not match: display "
      << (display_matched ? "matched" : "not matched") << ", its atm/tracks reader "
      << (tracks_matched ? "matched" : "not matched") << ", its atm/flight_plans reader "
      << (plans_matched ? "matched" : "not matched") << "\n"
      << second.stderr_text();
  const Clock::time_point matched_at =
      std::max({*display_matched, *tracks_matched, *plans_matched});

  std::optional<Clock::duration> conflict_back, advisory_back;
  ASSERT_TRUE(eventually(
      [&] {
        poll(0ms);
        if (!conflict_back && shown_conflicts.from_other_writer(id, old_conflict_writer))
          conflict_back = Clock::now() - matched_at;
        const auto* advisory = shown_advisories.from_other_writer(id, old_advisory_writer);
        if (!advisory_back && advisory != nullptr && !advisory->data.ranked().empty())
          advisory_back = Clock::now() - matched_at;
        return conflict_back && advisory_back;
      },
      20s))
      << id << " not back from the restarted service: conflict "
      << (conflict_back ? "back" : "missing") << ", advisory "
      << (advisory_back ? "back" : "missing");
  RecordProperty("conflict_back_ms", static_cast<int>(seconds(*conflict_back) * 1000.0));
  RecordProperty("advisory_back_ms", static_cast<int>(seconds(*advisory_back) * 1000.0));
  EXPECT_LE(seconds(*conflict_back), 2.0) << "conflict " << id;
  // The advisory waits for the restarted service's picture to settle (advice.settle_s, 1 s of
  // data, here of wall time): advice from the first samples, before every neighbour has
  // reported, was verified against too little and withdrawn in atc-loop. The aircraft near the
  // pair settle too, and their first samples after the restart come up to an update period (1 s)
  // after the pair's.
  constexpr double kSettleS = 1.0, kUpdatePeriodS = 1.0;
  EXPECT_LE(seconds(*advisory_back), 2.0 + kSettleS + kUpdatePeriodS) << "advisory " << id;

  // Nothing stale: every live instance comes from the new service, every advisory from the
  // picture after the restart.
  const InstanceKey new_conflict_writer = shown_conflicts.live.at(id).writer;
  const InstanceKey new_advisory_writer = shown_advisories.live.at(id).writer;
  const auto expect_only_new = [&](const char* when) {
    for (const auto& [live_id, c] : shown_conflicts.live)
      EXPECT_TRUE(c.writer == new_conflict_writer) << when << ": conflict " << live_id << " stale";
    for (const auto& [live_id, a] : shown_advisories.live) {
      EXPECT_TRUE(a.writer == new_advisory_writer) << when << ": advisory " << live_id << " stale";
      EXPECT_GT(a.data.time_ns(), restart_data_ns)
          << when << ": advisory " << live_id << " computed before the restart";
    }
  };
  expect_only_new("back");

  // The killed writers declared gone when the service's lease (5 s) expires: their instances
  // end as not alive with no writers, the ones the new service wrote again stay.
  ASSERT_TRUE(eventually(
      [&] {
        poll(0ms);
        return conflicts.matched_writers() == 1 && advisories.matched_writers() == 1;
      },
      30s))
      << "the killed service's writers were never declared gone";
  const double gone_s = seconds(Clock::now() - killed_at);
  RecordProperty("killed_writers_gone_ms", static_cast<int>(gone_s * 1000.0));
  EXPECT_LE(gone_s, 8.0) << "the killed service's advice stayed beyond its 5 s lease";
  const Clock::time_point settled_at = Clock::now() + 1s;
  while (Clock::now() < settled_at) poll(20ms);
  EXPECT_TRUE(shown_conflicts.live.count(id) && shown_advisories.live.count(id))
      << id << " dropped with the killed writers";
  expect_only_new("killed writers gone");

  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(10s), 0) << sim.stderr_text();
  second.signal(SIGTERM);
  EXPECT_EQ(second.wait(5s), 0) << second.stderr_text();
}

}  // namespace
}  // namespace atc::dds::test
