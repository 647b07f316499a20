// atc-sim run over loopback DDS: tracks and flight plans published, clearances obeyed (stale ones
// ignored), --noise and --perturb in effect, 12,000 aircraft flown without running out of
// instances, and a run paced by what a service has processed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "atc/dds/reader.hpp"
#include "atc/dds/writer.hpp"
#include "atm.h"
#include "test_support.hpp"

namespace atc::dds {
namespace {

constexpr std::int64_t kNsPerS = 1000000000LL;

test::Child start_sim(int domain, std::vector<std::string> args) {
  std::vector<std::string> argv{ATC_SIM_PATH,           "run",       "--domain",
                                std::to_string(domain), "--profile", "local"};
  argv.insert(argv.end(), args.begin(), args.end());
  return test::Child(argv, {std::string("ATC_DDS_PROFILES=") + ATC_DDS_PROFILE_DIR});
}

atm::Clearance clearance(const std::string& callsign, atm::CommandKind kind, double change,
                         double target, std::int64_t issued_ns, BoundCheck& check) {
  atm::Clearance c;
  check.set(c.callsign(), callsign, "Clearance.callsign");
  check.set(c.track_id(), callsign, "Clearance.track_id");
  check.set(c.issued_by(), "test", "Clearance.issued_by");
  c.kind(kind);
  c.change(change);
  c.target(target);
  c.issued_time_ns(issued_ns);
  return c;
}

// The latest track sample of every aircraft received until the run ends (best effort: the
// reader may miss samples, the last one included).
std::map<std::string, atm::Track> last_tracks(Reader<atm::Track>& tracks, test::Child& sim) {
  std::map<std::string, atm::Track> last;
  std::string line;
  const auto drain = [&] {
    for (const auto& t : tracks.take(std::chrono::milliseconds(20))) {
      if (t.meta.valid_data) last[t.data.track_id().to_string()] = t.data;
    }
  };
  while (sim.read_line(line, std::chrono::milliseconds(1))) {
  }
  EXPECT_TRUE(test::eventually(
      [&] {
        drain();
        return sim.poll().has_value();
      },
      std::chrono::seconds(30)))
      << sim.stderr_text();
  drain();
  EXPECT_EQ(sim.wait(std::chrono::seconds(1)), 0) << sim.stderr_text();
  return last;
}

TEST(SimRun, PublishesTracksAndPlansAndObeysAClearanceButNotAStaleOne) {
  const int domain = test::domain_id(test::kSimRun);
  Participant participant(test::local_options(domain));
  Reader<atm::Track> tracks(participant);
  Reader<atm::FlightPlan> plans(participant);
  Writer<atm::Clearance> clearances(participant);
  // The flight outlasts every wait below on a loaded machine (60 s of wall time at rate 10); the
  // test ends it when it has seen what it waits for.
  test::Child sim = start_sim(domain, {"--generate", "1", "--seed", "3", "--rate", "10",
                                       "--duration", "600", "--reaction-delay", "2"});

  // The first flight plans name the aircraft and their cleared levels.
  std::map<std::string, double> cleared;
  std::int64_t plan_time_ns = 0;
  ASSERT_TRUE(test::eventually(
      [&] {
        for (const auto& p : plans.take(std::chrono::milliseconds(20))) {
          if (!p.meta.valid_data) continue;
          cleared[p.data.callsign().to_string()] = p.data.cleared_alt_m();
          plan_time_ns = std::max(plan_time_ns, p.data.time_ns());
        }
        return cleared.size() >= 2;
      },
      std::chrono::seconds(30)));
  std::size_t track_samples = 0;
  ASSERT_TRUE(test::eventually(
      [&] {
        track_samples += tracks.take(std::chrono::milliseconds(20)).size();
        return track_samples >= 20;
      },
      std::chrono::seconds(30)));

  // The first aircraft is cleared 600 m down now; the second was "cleared" an hour before its
  // scenario began, which the pseudo-pilot must ignore (ICD, Time and identity).
  const auto first = cleared.begin();
  const auto second = std::next(first);
  BoundCheck check;
  const atm::Clearance now =
      clearance(first->first, atm::CMD_DESCEND, -600.0, first->second - 600.0, plan_time_ns, check);
  const atm::Clearance stale =
      clearance(second->first, atm::CMD_CLIMB, 600.0, second->second + 600.0,
                plan_time_ns - 3600 * kNsPerS, check);
  ASSERT_TRUE(clearances.wait_for_readers(1, std::chrono::seconds(5)));
  ASSERT_TRUE(clearances.write(stale, check).ok());
  ASSERT_TRUE(clearances.write(now, check).ok());

  // The next flight plan of the first aircraft shows the command in force; the second's never
  // changes level.
  bool obeyed = false, stale_obeyed = false;
  ASSERT_TRUE(test::eventually(
      [&] {
        for (const auto& p : plans.take(std::chrono::milliseconds(20))) {
          if (!p.meta.valid_data) continue;
          const std::string cs = p.data.callsign().to_string();
          if (cs == first->first &&
              std::abs(p.data.cleared_alt_m() - (first->second - 600.0)) < 1e-6) {
            obeyed = true;
          }
          if (cs == second->first && std::abs(p.data.cleared_alt_m() - second->second) > 1e-6) {
            stale_obeyed = true;
          }
        }
        return obeyed;
      },
      std::chrono::seconds(30)));
  EXPECT_FALSE(stale_obeyed);
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(std::chrono::seconds(5)), 0) << sim.stderr_text();
  EXPECT_EQ(sim.stderr_text().find(second->first + " climb"), std::string::npos)
      << sim.stderr_text();
}

TEST(SimRun, NoiseReportsAltitudesInTwentyFiveFootSteps) {
  const int domain = test::domain_id(test::kSimRunNoise);
  Participant participant(test::local_options(domain));
  Reader<atm::Track> tracks(participant);
  test::Child sim = start_sim(
      domain, {"--generate", "1", "--seed", "3", "--rate", "20", "--duration", "60", "--noise"});
  const std::map<std::string, atm::Track> last = last_tracks(tracks, sim);
  ASSERT_GE(last.size(), 10u);
  for (const auto& [id, t] : last) {
    EXPECT_DOUBLE_EQ(t.alt_quantum_m(), 7.62) << id;
    const double steps = t.alt_m() / 7.62;
    EXPECT_NEAR(steps, std::round(steps), 1e-6) << id << " " << t.alt_m();
  }
}

TEST(SimRun, PerturbedAircraftFlySlightlyDifferentSpeeds) {
  // 10 s of wall time per run: at 40x (2.5 s) a loaded machine could end the run before the
  // reader had matched the writer, leaving nothing to compare.
  const std::vector<std::string> args{"--generate", "1",  "--seed",     "3",
                                      "--rate",     "10", "--duration", "100"};
  std::map<std::string, atm::Track> plain, perturbed;
  {
    const int domain = test::domain_id(test::kSimRunPlain);
    Participant participant(test::local_options(domain));
    Reader<atm::Track> tracks(participant);
    test::Child sim = start_sim(domain, args);
    plain = last_tracks(tracks, sim);
  }
  {
    const int domain = test::domain_id(test::kSimRunPerturbed);
    Participant participant(test::local_options(domain));
    Reader<atm::Track> tracks(participant);
    std::vector<std::string> with = args;
    with.emplace_back("--perturb");
    test::Child sim = start_sim(domain, with);
    perturbed = last_tracks(tracks, sim);
  }
  // Speeds +-2 %, closed with a 20 s time constant: compare each aircraft's latest level
  // sample at the same altitude from the second half of the run (the schedule's TAS depends on
  // the altitude only), whichever second the best-effort reader caught last.
  constexpr std::int64_t kSettled_ns = (1527840000LL + 60) * kNsPerS;  // 60 s after the start
  int compared = 0, differing = 0;
  for (const auto& [id, p] : plain) {
    const auto q = perturbed.find(id);
    if (q == perturbed.end() || p.time_ns() < kSettled_ns || q->second.time_ns() < kSettled_ns)
      continue;
    if (std::abs(p.vs_mps()) > 0.05 || std::abs(q->second.vs_mps()) > 0.05) continue;
    if (std::abs(p.alt_m() - q->second.alt_m()) > 1.0) continue;
    ++compared;
    const double ratio = q->second.gs_mps() / p.gs_mps();
    EXPECT_LT(std::abs(ratio - 1.0), 0.03) << id;
    if (std::abs(ratio - 1.0) > 0.002) ++differing;
  }
  EXPECT_GE(compared, 8);
  EXPECT_GE(differing, compared / 2);
}

TEST(SimRun, TwelveThousandAircraftDoNotExhaustTheInstanceLimits) {
  const int domain = test::domain_id(test::kSimRunMany);
  Participant participant(test::local_options(domain));
  Reader<atm::FlightPlan> plans(participant);
  test::Child sim =
      start_sim(domain, {"--generate", "620", "--seed", "9", "--rate", "300", "--duration", "2"});
  // Instances seen, with data or only ended: a reader that falls behind a keep-last-1 topic
  // may get an instance's dispose in place of its data.
  std::set<InstanceKey> instances;
  std::string line;
  EXPECT_TRUE(test::eventually(
      [&] {
        for (const auto& p : plans.take(std::chrono::milliseconds(20)))
          instances.insert(p.meta.instance);
        while (sim.read_line(line, std::chrono::milliseconds(1))) {
        }
        return sim.poll().has_value();
      },
      std::chrono::seconds(50)));
  EXPECT_EQ(sim.wait(std::chrono::seconds(1)), 0);
  const std::string summary = sim.stderr_text();
  const std::size_t at = summary.find(" aircraft flown");
  ASSERT_NE(at, std::string::npos) << summary;
  const std::size_t start = summary.rfind("atc-sim: ", at) + 9;
  EXPECT_GE(std::stoul(summary.substr(start, at - start)), 12000u) << summary;
  EXPECT_NE(summary.find(" 0 samples refused"), std::string::npos) << summary;
  // The writer side is the requirement: every aircraft's plan and track written and ended with
  // no refusal (checked above). The reader sees fewer instances: call signs repeat across
  // scenarios, and a keep-last-1 reader that falls behind loses ended instances it has not taken
  // (measured 6,500 to 9,000 of about 11,700 distinct under ctest -j2); far more than Fast
  // DDS's default of 10 instances per reader must still come through.
  EXPECT_GT(instances.size(), 1000u) << instances.size();
}

}  // namespace
}  // namespace atc::dds

namespace atc::dds {
namespace {

// Health of a program atc-sim is paced by, saying how far it has processed.
atm::ServiceHealth progress(const std::string& instance, std::int64_t through_ns) {
  atm::ServiceHealth h;
  BoundCheck check;
  check.set(h.instance(), instance, "ServiceHealth.instance");
  h.processed_through_ns(through_ns);
  h.state(atm::HEALTH_RUNNING);
  return h;
}

// What a paced run has put out on atm/tracks so far: its newest sample time and how many
// tracks it has ended. Positive checks wait for their condition (a loaded machine may take
// seconds to pass a health sample on); "no further" checks watch a fixed while after.
class TrackWatch {
 public:
  explicit TrackWatch(Reader<atm::Track>& tracks) : tracks_(tracks) {}
  std::int64_t newest_ns() const { return newest_ns_; }
  std::size_t ended() const { return ended_; }
  /// Takes tracks until `done` holds (true) or 20 s pass (false).
  bool until(const std::function<bool()>& done) {
    return test::eventually(
        [&] {
          take();
          return done();
        },
        std::chrono::seconds(20));
  }
  /// Takes tracks for `wall`.
  void watch(std::chrono::milliseconds wall) {
    const auto end = std::chrono::steady_clock::now() + wall;
    while (std::chrono::steady_clock::now() < end) take();
  }

 private:
  void take() {
    for (const auto& t : tracks_.take(std::chrono::milliseconds(20))) {
      if (t.meta.valid_data) newest_ns_ = std::max(newest_ns_, t.data.time_ns());
      if (!t.meta.valid_data) ++ended_;
    }
  }
  Reader<atm::Track>& tracks_;
  std::int64_t newest_ns_ = 0;
  std::size_t ended_ = 0;
};

// Says "nothing processed" until the first plans come (the sim's reader may match this writer
// later than this writer matched it, and a best-effort sample before that is lost); the
// earliest plan's time (a plan changed in flight is written again, later), or 0 after 20 s
// without.
std::int64_t first_plans_ns(Writer<atm::ServiceHealth>& health, Reader<atm::FlightPlan>& plans) {
  std::int64_t start_ns = 0;
  test::eventually(
      [&] {
        EXPECT_TRUE(health.write(progress("pacer", 0)).ok());
        for (const auto& p : plans.take(std::chrono::milliseconds(20)))
          if (p.meta.valid_data && (start_ns == 0 || p.data.time_ns() < start_ns))
            start_ns = p.data.time_ns();
        return start_ns != 0;
      },
      std::chrono::seconds(20));
  return start_ns;
}

TEST(SimRun, PacedItNeverRunsMoreThanTheMarginAheadOfWhatWasProcessed) {
  const int domain = test::domain_id(test::kSimPaced);
  Participant participant(test::local_options(domain));
  Reader<atm::Track> tracks(participant);
  Reader<atm::FlightPlan> plans(participant);
  Writer<atm::ServiceHealth> health(participant);
  test::Child sim = start_sim(domain, {"--generate", "1", "--seed", "3", "--duration", "60",
                                       "--paced-by", "pacer", "--pace-margin", "1"});
  ASSERT_TRUE(health.wait_for_readers(1, std::chrono::seconds(20)));
  // Nothing processed yet: the run's first margin goes out, and no more.
  const auto say = [&](std::int64_t through_ns) {
    for (int i = 0; i < 5; ++i) ASSERT_TRUE(health.write(progress("pacer", through_ns)).ok());
  };
  const std::int64_t start_ns = first_plans_ns(health, plans);
  ASSERT_NE(start_ns, 0) << "no flight plan came";
  TrackWatch seen(tracks);
  EXPECT_TRUE(seen.until([&] { return seen.newest_ns() >= start_ns + kNsPerS; }))
      << "the first margin did not go out: newest " << seen.newest_ns() - start_ns << " ns";
  seen.watch(std::chrono::milliseconds(1000));
  EXPECT_EQ(seen.newest_ns(), start_ns + kNsPerS) << "ran ahead of the margin";
  // Processed through 10 s: out to 11 s, no further, however long it is given.
  say(start_ns + 10 * kNsPerS);
  EXPECT_TRUE(seen.until([&] { return seen.newest_ns() >= start_ns + 11 * kNsPerS; }))
      << "did not go on to 11 s: newest " << seen.newest_ns() - start_ns << " ns";
  seen.watch(std::chrono::milliseconds(1000));
  EXPECT_EQ(seen.newest_ns(), start_ns + 11 * kNsPerS) << "ran ahead of the margin";
  // An instance it is not paced by moves nothing.
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(health.write(progress("someone-else", start_ns + 50 * kNsPerS)).ok());
  seen.watch(std::chrono::milliseconds(1000));
  EXPECT_EQ(seen.newest_ns(), start_ns + 11 * kNsPerS) << "moved by an instance not pacing it";
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(std::chrono::seconds(20)), 0) << sim.stderr_text();
}

// A scenario's tracks end only once its last samples are processed: ended at once, a sample not
// yet taken was lost to the end in a reader's keep-last-1 history, what was processed stayed
// short of it, and the next scenario's first samples, more than the margin ahead, waited for
// ever (atc-loop hung on 1 scenario of a few hundred).
TEST(SimRun, PacedAScenarioEndsOnlyOnceItsLastSamplesAreProcessed) {
  const int domain = test::domain_id(test::kSimPacedEnd);
  Participant participant(test::local_options(domain));
  Reader<atm::Track> tracks(participant);
  Reader<atm::FlightPlan> plans(participant);
  Writer<atm::ServiceHealth> health(participant);
  test::Child sim = start_sim(domain, {"--generate", "2", "--seed", "3", "--duration", "3",
                                       "--paced-by", "pacer", "--pace-margin", "1"});
  ASSERT_TRUE(health.wait_for_readers(1, std::chrono::seconds(20)));
  const std::int64_t start_ns = first_plans_ns(health, plans);
  ASSERT_NE(start_ns, 0) << "no flight plan came";
  // Processed through 2.5 s: the first scenario's last second (2 s to 3 s) goes out, but its
  // tracks do not end while its last samples are not processed.
  for (int i = 0; i < 5; ++i)
    ASSERT_TRUE(health.write(progress("pacer", start_ns + 5 * kNsPerS / 2)).ok());
  TrackWatch seen(tracks);
  EXPECT_TRUE(seen.until([&] { return seen.newest_ns() > start_ns + 2 * kNsPerS; }))
      << "the last second did not go out: newest " << seen.newest_ns() - start_ns << " ns";
  seen.watch(std::chrono::milliseconds(1000));
  EXPECT_LT(seen.newest_ns(), start_ns + 3 * kNsPerS);
  EXPECT_EQ(seen.ended(), 0U) << "tracks ended before their last samples were processed";
  // Processed through the last sample: the tracks end, and the next scenario begins.
  const std::int64_t last_ns = seen.newest_ns();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(health.write(progress("pacer", last_ns)).ok());
  EXPECT_TRUE(seen.until([&] {
    return seen.ended() > 0 && seen.newest_ns() >= start_ns + 3 * kNsPerS;
  })) << "ended "
      << seen.ended() << ", newest " << seen.newest_ns() - start_ns
      << " ns: the tracks did not end, or the next scenario's first samples did not come";
  sim.signal(SIGTERM);
  EXPECT_EQ(sim.wait(std::chrono::seconds(20)), 0) << sim.stderr_text();
}

}  // namespace
}  // namespace atc::dds
