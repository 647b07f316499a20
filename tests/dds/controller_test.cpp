// atc-controller as a child process on loopback DDS: a verified resolution cleared after the delay
// in data time, ended with the flight plan, left standing on exit; usage errors exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "samples.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

using namespace std::chrono_literals;

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'527'840'000 * kS;  // 2018-06-01T08:00:00Z
constexpr const char* kConflict = "CCA1234~CES5678";

Child start_controller(int domain, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{ATC_CONTROLLER_PATH,    "--delay",   "5",    "--domain",
                                std::to_string(domain), "--profile", "local"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return Child(argv, {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
}

/// The test's side: what atc-sim and atc-advisor would publish, and a clearance reader.
struct Traffic {
  explicit Traffic(int domain)
      : participant(local_options(domain)),
        plans(participant),
        tracks(participant),
        advisories(participant),
        clearances(participant) {}

  bool matched() {
    return plans.wait_for_readers(1, 10s) && tracks.wait_for_readers(1, 10s) &&
           advisories.wait_for_readers(1, 10s) && clearances.wait_for_writers(1, 10s);
  }

  void track_at(std::int64_t time_ns) {
    atm::Track t = make_track("CCA1234");
    t.time_ns(time_ns);
    ASSERT_TRUE(tracks.write(t).ok());
  }

  /// The clearances (with data) that arrived within `timeout`.
  std::vector<atm::Clearance> cleared_within(std::chrono::milliseconds timeout) {
    std::vector<atm::Clearance> out;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      for (const auto& r : clearances.take(20ms)) {
        if (r.meta.valid_data) out.push_back(r.data);
      }
    }
    return out;
  }

  Participant participant;
  Writer<atm::FlightPlan> plans;
  Writer<atm::Track> tracks;
  Writer<atm::Advisory> advisories;
  Reader<atm::Clearance> clearances;
};

atm::FlightPlan plan_at(std::int64_t time_ns) {
  atm::FlightPlan p = make_flight_plan("CCA1234");
  p.time_ns(time_ns);
  return p;
}

/// CCA1234 climb 600 m to 9500 m, verified, computed at kT0 + 1 s.
atm::Advisory verified_climb() {
  atm::Advisory a = make_advisory(kConflict);
  a.time_ns(kT0 + kS);
  return a;
}

/// Writes tracks every 100 ms at `time_ns` until a clearance arrives (best-effort tracks may be
/// lost), for up to 10 s.
std::optional<atm::Clearance> clearance_once_clock_at(Traffic& traffic, std::int64_t time_ns) {
  for (int i = 0; i < 100; ++i) {
    traffic.track_at(time_ns);
    const std::vector<atm::Clearance> got = traffic.cleared_within(100ms);
    if (!got.empty()) return got.front();
  }
  return std::nullopt;
}

TEST(Controller, ClearsVerifiedAdviceOnceTheDataTimePassesTheDelayAndEndsItWithThePlan) {
  const int domain = domain_id(kController);
  Child controller = start_controller(domain);
  Traffic traffic(domain);
  ASSERT_TRUE(traffic.matched()) << controller.stderr_text();

  const atm::FlightPlan plan = plan_at(kT0);
  ASSERT_TRUE(traffic.plans.write(plan).ok());
  traffic.track_at(kT0);
  ASSERT_TRUE(traffic.advisories.write(verified_climb()).ok());

  // Data time reaches kT0 + 5.9 s, short of the advisory's time + 5 s, over more than 5 wall
  // seconds: nothing may be cleared (not early, and not on the wall clock).
  for (const std::int64_t t : {2 * kS, 3 * kS, 4 * kS, 5 * kS, 5 * kS + 900'000'000}) {
    traffic.track_at(kT0 + t);
    const std::vector<atm::Clearance> early = traffic.cleared_within(1200ms);
    ASSERT_TRUE(early.empty()) << "cleared at data time +" << static_cast<double>(t) / 1e9
                               << " s, due at +6 s";
  }

  const std::optional<atm::Clearance> c = clearance_once_clock_at(traffic, kT0 + 6 * kS);
  ASSERT_TRUE(c.has_value()) << controller.stderr_text();
  EXPECT_EQ(c->callsign().to_string(), "CCA1234");
  EXPECT_EQ(c->track_id().to_string(), "CCA1234");
  EXPECT_EQ(c->kind(), atm::CMD_CLIMB);
  EXPECT_DOUBLE_EQ(c->change(), 600.0);
  EXPECT_DOUBLE_EQ(c->target(), 9500.0);
  EXPECT_EQ(c->waypoint().to_string(), "");
  EXPECT_EQ(c->waypoint_index(), 0);
  EXPECT_EQ(c->issued_time_ns(), kT0 + 6 * kS) << "issued at the data time it fell due";
  EXPECT_EQ(c->conflict_id().to_string(), kConflict);
  EXPECT_EQ(c->issued_by().to_string(), "atc-controller");
  std::string line;
  ASSERT_TRUE(controller.read_line(line, 5s)) << controller.stderr_text();
  EXPECT_EQ(line, "08:00:06 clear CCA1234 climb to 9500 m (conflict CCA1234~CES5678)");

  // The aircraft's flight plan ends: its clearance instance is disposed (and unregistered).
  ASSERT_TRUE(traffic.plans.end_instance(plan_at(kT0 + 10 * kS)).ok());
  bool disposed = false;
  EXPECT_TRUE(eventually(
      [&] {
        for (const auto& r : traffic.clearances.take(20ms)) {
          if (!r.meta.valid_data && r.meta.state == InstanceState::kDisposed) {
            EXPECT_TRUE(r.known);
            EXPECT_EQ(r.data.callsign().to_string(), "CCA1234");
            disposed = true;
          }
        }
        return disposed;
      },
      10s))
      << controller.stderr_text();
  ASSERT_TRUE(controller.read_line(line, 5s)) << controller.stderr_text();
  EXPECT_EQ(line.substr(8), " end CCA1234 climb to 9500 m (flight plan ended)") << line;

  const auto signalled = std::chrono::steady_clock::now();
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(5s), 0) << controller.stderr_text();
  EXPECT_LT(std::chrono::steady_clock::now() - signalled, 1500ms) << "prompt exit on SIGTERM";
  const std::string err = controller.stderr_text();
  EXPECT_NE(err.find("1 clearances given, 1 ended"), std::string::npos) << err;
}

TEST(Controller, LeavesUnverifiedAdviceAloneAndItsClearancesUndisposedWhenStopped) {
  const int domain = domain_id(kControllerEnd);
  Child controller = start_controller(domain, {"--issued-by", "demo"});
  Traffic traffic(domain);
  ASSERT_TRUE(traffic.matched()) << controller.stderr_text();
  ASSERT_TRUE(traffic.plans.write(plan_at(kT0)).ok());

  // An advisory whose first resolution is not verified (the second is): never cleared.
  atm::Advisory unverified = verified_climb();
  atm::Resolution second = unverified.ranked().front();
  unverified.ranked().front().verified(false);
  second.kind(atm::CMD_DESCEND);
  second.change(-600.0);
  second.target(8300.0);
  unverified.ranked().push_back(second);
  ASSERT_TRUE(traffic.advisories.write(unverified).ok());
  traffic.track_at(kT0 + 20 * kS);
  EXPECT_TRUE(traffic.cleared_within(1500ms).empty());

  // Now verified, at kT0 + 21 s: cleared 5 data seconds later.
  atm::Advisory verified = verified_climb();
  verified.time_ns(kT0 + 21 * kS);
  ASSERT_TRUE(traffic.advisories.write(verified).ok());
  const std::optional<atm::Clearance> c = clearance_once_clock_at(traffic, kT0 + 26 * kS);
  ASSERT_TRUE(c.has_value()) << controller.stderr_text();
  EXPECT_EQ(c->issued_time_ns(), kT0 + 26 * kS);
  EXPECT_EQ(c->kind(), atm::CMD_CLIMB);
  EXPECT_EQ(c->issued_by().to_string(), "demo");

  // Stopping does not withdraw it: readers see its writer go, not a dispose.
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(5s), 0) << controller.stderr_text();
  std::optional<InstanceState> state;
  EXPECT_TRUE(eventually(
      [&] {
        for (const auto& r : traffic.clearances.take(20ms)) {
          if (!r.meta.valid_data) state = r.meta.state;
        }
        return state.has_value();
      },
      10s));
  EXPECT_EQ(state, InstanceState::kNoWriters);
}

TEST(Controller, UsageErrorsExitTwoWithOneLine) {
  const std::vector<std::vector<std::string>> bad{
      {ATC_CONTROLLER_PATH, "--delay", "-1"},
      {ATC_CONTROLLER_PATH, "--delay", "inf"},
      {ATC_CONTROLLER_PATH, "--issued-by", "a-name-far-too-long-for-its-bound"},
      {ATC_CONTROLLER_PATH, "--domain", "999"},
      {ATC_CONTROLLER_PATH, "--bogus"}};
  for (const std::vector<std::string>& argv : bad) {
    Child controller(argv, {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
    EXPECT_EQ(controller.wait(10s), 2) << argv.back();
    const std::string err = controller.stderr_text();
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    std::string line;
    EXPECT_FALSE(controller.read_line(line, 100ms)) << "nothing on stdout: " << line;
  }
}

TEST(Controller, HelpSaysClearancesStayInForceWhenItStops) {
  Child controller({ATC_CONTROLLER_PATH, "--help"});
  std::string help, line;
  while (controller.read_line(line, 2s)) help += line + " ";
  EXPECT_EQ(controller.wait(5s), 0);
  EXPECT_NE(help.find("does not withdraw clearances"), std::string::npos) << help;
  EXPECT_NE(help.find("--delay"), std::string::npos) << help;
}

}  // namespace
}  // namespace atc::dds::test
