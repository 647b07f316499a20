// atc-sim run over loopback DDS: it publishes tracks and flight plans, and obeys a clearance.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <map>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"
#include "test_support.hpp"

namespace atc::dds {
namespace {

TEST(SimRun, PublishesTracksAndPlansAndObeysAClearance) {
  const int domain = test::domain_id(test::kSimRun);
  Participant participant(test::local_options(domain));
  Reader<atm::Track> tracks(participant);
  Reader<atm::FlightPlan> plans(participant);
  Writer<atm::Clearance> clearances(participant);
  test::Child sim(
      {ATC_SIM_PATH, "run", "--generate", "1", "--seed", "3", "--rate", "10", "--duration", "120",
       "--domain", std::to_string(domain), "--profile", "local", "--reaction-delay", "2"},
      {std::string("ATC_DDS_PROFILES=") + ATC_DDS_PROFILE_DIR});

  // The first flight plan names an aircraft and its cleared level.
  std::map<std::string, double> cleared;
  std::int64_t plan_time_ns = 0;
  ASSERT_TRUE(test::eventually(
      [&] {
        for (const auto& p : plans.take(std::chrono::milliseconds(20))) {
          if (!p.meta.valid_data) continue;
          cleared[p.data.callsign().to_string()] = p.data.cleared_alt_m();
          plan_time_ns = std::max(plan_time_ns, p.data.time_ns());
        }
        return !cleared.empty();
      },
      std::chrono::seconds(10)));
  std::size_t track_samples = 0;
  ASSERT_TRUE(test::eventually(
      [&] {
        track_samples += tracks.take(std::chrono::milliseconds(20)).size();
        return track_samples >= 20;
      },
      std::chrono::seconds(10)));

  // Clear the first aircraft 600 m below its level, as a controller would.
  const std::string callsign = cleared.begin()->first;
  const double level = cleared.begin()->second;
  atm::Clearance c;
  BoundCheck check;
  check.set(c.callsign(), callsign, "Clearance.callsign");
  check.set(c.track_id(), callsign, "Clearance.track_id");
  check.set(c.issued_by(), "test", "Clearance.issued_by");
  c.kind(atm::CMD_DESCEND);
  c.change(-600.0);
  c.target(level - 600.0);
  c.issued_time_ns(plan_time_ns);
  ASSERT_TRUE(clearances.wait_for_readers(1, std::chrono::seconds(5)));
  ASSERT_TRUE(clearances.write(c, check).ok());

  // The next flight plan of that aircraft shows the command in force.
  bool obeyed = false;
  ASSERT_TRUE(test::eventually(
      [&] {
        for (const auto& p : plans.take(std::chrono::milliseconds(20))) {
          if (p.meta.valid_data && p.data.callsign().to_string() == callsign &&
              std::abs(p.data.cleared_alt_m() - (level - 600.0)) < 1e-6) {
            obeyed = true;
          }
        }
        return obeyed;
      },
      std::chrono::seconds(10)));
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(std::chrono::seconds(5)), 0) << sim.stderr_text();
}

}  // namespace
}  // namespace atc::dds
