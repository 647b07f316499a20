// The main job over real loopback DDS: atc-sim flies generated conflict scenarios, atc-advisor
// (the shipped model) advises, atc-controller clears the verified advice; the test reads
// atm/conflicts and atm/advisories as a display would.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atm.h"
#include "atmPubSubTypes.h"
#include "raw_probe.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

namespace f = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;
using namespace std::chrono_literals;

TEST(Advisor, ConflictsAreAdvisedClearedResolvedAndEnded) {
  const int domain = domain_id(kAdvisor);
  Participant display(local_options(domain));
  // A display reading with keep-last 1 may get only the dispose of a conflict whose ENDED sample
  // came just before it; this reader keeps ten changes per conflict, to see all the service wrote.
  RawProbe probe(domain);
  f::DataReader* conflicts =
      probe.deep_reader(probe.topic<atm::ConflictPubSubType>(Topic::kConflicts));
  Reader<atm::Advisory> advisories(display);
  Reader<atm::ServiceHealth> health(display);
  const std::vector<std::string> env{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
  const std::string d = std::to_string(domain);
  Child advisor({ATC_ADVISOR_PATH, "--domain", d, "--profile", "local", "--model", ATC_MODEL_PATH,
                 "--log-level", "warn"},
                env);
  Child controller({ATC_CONTROLLER_PATH, "--domain", d, "--profile", "local", "--delay", "5"}, env);
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(conflicts) == 1; }, 20s))
      << "atc-advisor did not come up";
  Child sim({ATC_SIM_PATH, "run", "--generate", "2", "--seed", "5", "--rate", "40", "--domain", d,
             "--profile", "local"},
            env);

  std::set<std::string> predicted, resolving, ended, disposed, verified_first, resumed;
  std::map<f::InstanceHandle_t, std::string> id_of;  // conflict ids by instance
  std::size_t health_samples = 0;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    atm::Conflict c;
    f::SampleInfo info;
    while (conflicts->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) {
        if (info.instance_state == f::NOT_ALIVE_DISPOSED_INSTANCE_STATE)
          disposed.insert(id_of[info.instance_handle]);
        continue;
      }
      const std::string id = c.conflict_id().to_string();
      id_of[info.instance_handle] = id;
      if (c.state() == atm::CONFLICT_PREDICTED) predicted.insert(id);
      if (c.state() == atm::CONFLICT_RESOLVING) resolving.insert(id);
      if (c.state() == atm::CONFLICT_ENDED) ended.insert(id);
    }
    for (const auto& r : advisories.take(20ms)) {
      if (!r.meta.valid_data || r.data.ranked().empty()) continue;
      const std::string id = r.data.conflict_id().to_string();
      if (r.data.ranked()[0].verified()) verified_first.insert(id);
      if (r.data.basis() == atm::BASIS_RESUME) resumed.insert(id);
      EXPECT_FALSE(r.data.ranked()[0].text().to_string().empty());
    }
    health_samples += health.take(0ms).size();
    if (sim.poll()) break;
  }
  EXPECT_EQ(sim.wait(10s), 0) << sim.stderr_text();
  advisor.signal(SIGTERM);
  controller.signal(SIGTERM);
  EXPECT_EQ(advisor.wait(5s), 0) << advisor.stderr_text();
  EXPECT_EQ(controller.wait(5s), 0) << controller.stderr_text();

  EXPECT_FALSE(predicted.empty());
  EXPECT_FALSE(verified_first.empty());
  EXPECT_FALSE(resolving.empty()) << "no cleared resolution took effect";
  EXPECT_FALSE(resumed.empty()) << "no resume advised";
  EXPECT_FALSE(ended.empty());
  for (const std::string& id : ended)
    EXPECT_TRUE(disposed.count(id)) << id << " ended, not disposed";
  EXPECT_GT(health_samples, 0U);
}

// A stopped feed (the simulator frozen, its writers still there): after input_timeout_s every
// conflict and advisory has ended and health says degraded, "no input for 3 s".
TEST(Advisor, AStoppedFeedEndsAllAdviceAndDegradesHealth) {
  const int domain = domain_id(kAdvisorStoppedFeed);
  const std::string config = testing::TempDir() + "advisor_stopped_feed.toml";
  {
    std::FILE* f = std::fopen(config.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("[input]\ninput_timeout_s = 3\n", f);
    std::fclose(f);
  }
  Participant display(local_options(domain));
  Reader<atm::Conflict> conflicts(display);
  Reader<atm::ServiceHealth> health(display);
  const std::vector<std::string> env{"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR};
  const std::string d = std::to_string(domain);
  Child advisor({ATC_ADVISOR_PATH, "--config", config, "--domain", d, "--profile", "local",
                 "--model", ATC_MODEL_PATH, "--log-level", "warn"},
                env);
  ASSERT_TRUE(conflicts.wait_for_writers(1, 20s)) << "atc-advisor did not come up";
  Child sim({ATC_SIM_PATH, "run", "--generate", "1", "--seed", "5", "--rate", "10", "--domain", d,
             "--profile", "local"},
            env);

  std::set<std::string> open;  // conflicts published and not ended
  bool stopped = false;
  std::string reason;
  const auto deadline = std::chrono::steady_clock::now() + 40s;
  auto stopped_at = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    for (const auto& r : conflicts.take(20ms)) {
      const std::string id = r.data.conflict_id().to_string();
      // Ended: written ENDED, then disposed (keep-last-1 may leave only the dispose).
      const bool ended = r.meta.valid_data ? r.data.state() == atm::CONFLICT_ENDED
                                           : r.meta.state == InstanceState::kDisposed;
      if (ended) {
        open.erase(id);
      } else if (r.meta.valid_data) {
        open.insert(id);
      }
    }
    for (const auto& r : health.take(0ms))
      if (r.meta.valid_data && r.data.state() == atm::HEALTH_DEGRADED)
        reason = r.data.state_reason().to_string();
    if (!stopped && !open.empty()) {
      sim.signal(SIGSTOP);  // the feed stops; its writers stay
      stopped = true;
      stopped_at = std::chrono::steady_clock::now();
      reason.clear();
    }
    if (stopped && std::chrono::steady_clock::now() - stopped_at > 6s) break;
  }
  sim.signal(SIGCONT);
  sim.signal(SIGTERM);
  sim.wait(10s);
  advisor.signal(SIGTERM);
  EXPECT_EQ(advisor.wait(5s), 0) << advisor.stderr_text();
  ASSERT_TRUE(stopped) << "no conflict was published before the feed stopped";
  EXPECT_TRUE(open.empty()) << open.size() << " conflicts still open, e.g. " << *open.begin();
  EXPECT_EQ(reason, "no input for 3 s");
}

}  // namespace
}  // namespace atc::dds::test
