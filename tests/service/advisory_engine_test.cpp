// The engine on a real flight: the head-on encounter flown by CVODE integrators, reported once a
// second like atc-sim does; the conflict, its verified advisory, the clearance, the resume, the
// end; a stopped feed; bad samples.
#include "atc/service/advisory_engine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "atc/service/advisor_config.hpp"
#include "atc/service/engine_settings.hpp"
#include "atc/simulator/encounter.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/simulator/plan_route.hpp"
#include "atc/simulator/scenario_flight.hpp"
#include "three_converging.hpp"

namespace atc::service {
namespace {

constexpr std::int64_t kT0 = 1'750'000'000'000'000'000;  // data time of t = 0 s, ns
constexpr std::int64_t kSecond = 1'000'000'000;

const policy::Policy& shipped_policy() {
  static const policy::Policy policy =
      policy::Policy::load(std::string(ATC_PROJECT_DIR) + "/deploy/models/atc-dqn.bin");
  return policy;
}

// The encounter flown as atc-sim flies it (simulator::ScenarioFlight): the pseudo-pilot obeys
// each clearance at the next step.
class Flight {
 public:
  explicit Flight(const simulator::Scenario& s = simulator::make_encounter({}))
      : flight_(s, simulator::PerformanceTable::builtin()) {}
  void fly_to(double t_s) {
    std::vector<simulator::PilotAction> actions;
    for (std::size_t i = 0; i < flight_.size(); ++i) flight_.fly_to(i, t_s, &actions);
    for (const simulator::PilotAction& a : actions)
      ASSERT_TRUE(a.outcome.accepted())
          << flight_.callsign(a.aircraft) << ": " << a.outcome.refusal;
    t_s_ = t_s;
  }
  TrackSample sample(std::size_t i) const {
    const simulator::AircraftState s = flight_.integrator(i).state();
    const double vs = flight_.integrator(i).vertical_speed_mps();
    TrackSample out;
    out.track_id = out.callsign = flight_.callsign(i);
    out.aircraft_type = flight_.type(i);
    out.time_ns = now_ns();
    out.arrival_ns = out.time_ns;
    out.lat_deg = s.position.lat_deg;
    out.lon_deg = s.position.lon_deg;
    out.alt_m = s.alt_m;
    out.gs_mps = simulator::ground_speed_mps(s, vs);
    out.track_deg = s.heading_deg;
    out.vs_mps = vs;
    return out;
  }
  icd::FlightPlan plan(std::size_t i) const {
    const simulator::FlightIntent& intent = flight_.integrator(i).intent();
    icd::FlightPlan p;
    p.callsign = flight_.callsign(i);
    p.aircraft_type = flight_.type(i);
    const simulator::PlanRoute shown = simulator::plan_route(intent);
    for (const simulator::Waypoint& w : shown.route)
      p.route.push_back({w.name, w.position.lat_deg, w.position.lon_deg});
    p.active_waypoint = static_cast<std::uint16_t>(shown.active_waypoint);
    p.cleared_alt_m = intent.cleared_alt_m;
    p.cleared_cas_mps = intent.cleared_cas_mps;
    p.offset_m = intent.offset_m;
    p.time_ns = now_ns();
    return p;
  }
  /// Obeyed at the next fly_to (refused: the test fails there).
  void obey(const std::string& callsign, const simulator::AtcCommand& command) {
    const std::size_t i = flight_.index_of(callsign);
    ASSERT_LT(i, flight_.size()) << callsign;
    flight_.obey_at(i, t_s_, command);
  }
  /// Whether the pair is in loss of separation now.
  bool in_loss() const {
    const simulator::AircraftState a = flight_.integrator(0).state();
    const simulator::AircraftState b = flight_.integrator(1).state();
    return simulator::distance_m(a.position, b.position) < 10000.0 &&
           std::abs(a.alt_m - b.alt_m) < 300.0;
  }
  std::size_t size() const { return flight_.size(); }
  std::int64_t now_ns() const { return kT0 + std::llround(t_s_ * 1e9); }

 private:
  simulator::ScenarioFlight flight_;
  double t_s_ = 0.0;
};

// The service's settings, advising from the first sample (no settling of the picture), each
// search run to its end when it starts.
EngineSettings immediate() {
  EngineSettings s;
  s.settle_s = 0.0;
  s.search_on_thread = false;
  return s;
}

// immediate(), on a feed replayed faster than real time.
EngineSettings in_fast_time() {
  EngineSettings s = immediate();
  s.fast_time = true;
  return s;
}

// A clearance given at data time `issued_ns`.
icd::Clearance clearance(const std::string& callsign, const std::string& track_id,
                         simulator::CommandKind kind, double change, const std::string& conflict_id,
                         double target, std::int64_t issued_ns) {
  icd::Clearance c;
  c.callsign = callsign;
  c.track_id = track_id;
  c.kind = kind;
  c.change = change;
  c.target = target;
  c.issued_time_ns = issued_ns;
  c.conflict_id = conflict_id;
  return c;
}

// The clearance of a published resolution, answering conflict `conflict_id`.
icd::Clearance clearance_of(const PublishedResolution& r, const std::string& conflict_id,
                            std::int64_t issued_ns) {
  icd::Clearance c =
      clearance(r.callsign, r.track_id, r.resolution.command.kind, r.resolution.command.change,
                conflict_id, r.resolution.target, issued_ns);
  c.waypoint = r.resolution.waypoint;
  return c;
}

// immediate(), with the searches on the engine's search thread, as the service runs them.
EngineSettings threaded() {
  EngineSettings s = immediate();
  s.search_on_thread = true;
  return s;
}

// The service's settings with its settling, each search run to its end when it starts.
EngineSettings settling() {
  EngineSettings s;
  s.search_on_thread = false;
  return s;
}

// One second of the feed: every aircraft's plan and track, then the engine's tick.
EngineOutput feed(AdvisoryEngine& engine, Flight& flight, double t_s) {
  flight.fly_to(t_s);
  EngineOutput all;
  for (std::size_t i = 0; i < flight.size(); ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    all.append(engine.on_track(flight.sample(i), flight.now_ns()));
  }
  all.append(engine.tick(flight.now_ns()));
  return all;
}

TEST(AdvisoryEngine, AHeadOnConflictGetsAVerifiedAdvisoryAtOnce) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  const EngineOutput out = feed(engine, flight, 0.0);
  ASSERT_EQ(out.conflicts.size(), 1U);
  const icd::Conflict& c = out.conflicts[0];
  EXPECT_EQ(c.state, ConflictState::kPredicted);
  EXPECT_EQ(c.conflict_id, "encounterA~encounterB");
  EXPECT_EQ(c.callsign_a, "encounterA");
  ASSERT_EQ(out.advisories.size(), 1U);
  const AdvisoryUpdate& a = out.advisories[0];
  EXPECT_EQ(a.basis, Basis::kDqn);
  ASSERT_FALSE(a.ranked.empty());
  EXPECT_TRUE(a.ranked[0].resolution.verified);
  EXPECT_EQ(a.trigger.track_id, "encounterB");  // its sample revealed the conflict
  EXPECT_EQ(a.trigger.time_ns, kT0);
  // The next second changes nothing a controller would see: nothing is republished.
  const EngineOutput next = feed(engine, flight, 1.0);
  EXPECT_TRUE(next.advisories.empty());
  EXPECT_GT(engine.counters().conforming_samples, 0U);
}

TEST(AdvisoryEngine, TheClearedResolutionResolvesTheConflictAndAResumeEndsIt) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  const EngineOutput first = feed(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 1U);
  const PublishedResolution cleared = first.advisories[0].ranked.at(0);
  ASSERT_TRUE(cleared.resolution.verified);
  flight.obey(cleared.callsign, cleared.resolution.command);
  engine.on_clearance(clearance_of(cleared, "encounterA~encounterB", flight.now_ns()));

  bool resolving = false, resume = false, ended = false, loss = false;
  int resumes_not_yet = 0;  // resume advisories not verified yet, checked again each 5 s
  for (int t = 1; t <= 900 && !ended; ++t) {
    const EngineOutput out = feed(engine, flight, t);
    loss = loss || flight.in_loss();
    for (const AdvisoryUpdate& a : out.advisories) {
      if (a.state == ConflictState::kResolving && !a.ended) resolving = true;
      if (a.basis != Basis::kResume || a.ended || resume) continue;
      ASSERT_EQ(a.ranked.size(), 1U);
      EXPECT_EQ(a.ranked[0].resolution.command.kind, simulator::CommandKind::kResume);
      EXPECT_EQ(a.ranked[0].resolution.text, cleared.callsign + " resume own navigation");
      if (!a.ranked[0].resolution.verified) {
        ++resumes_not_yet;  // just past the closest approach the pair is too close still
        continue;
      }
      resume = true;
      flight.obey(cleared.callsign, {simulator::CommandKind::kResume, 0.0});
      const EngineOutput after = engine.on_clearance(
          clearance(cleared.callsign, cleared.track_id, simulator::CommandKind::kResume, 0.0,
                    "encounterA~encounterB", 0.0, flight.now_ns()));
      ASSERT_EQ(after.conflicts.size(), 1U);
      EXPECT_EQ(after.conflicts[0].state, ConflictState::kEnded);
      ASSERT_EQ(after.advisories.size(), 1U);
      EXPECT_TRUE(after.advisories[0].ended);
      ended = true;
    }
  }
  EXPECT_TRUE(resolving);
  EXPECT_TRUE(resume) << resumes_not_yet << " resume advisories, none verified";
  EXPECT_LE(resumes_not_yet, 6) << "a resume verified within 30 s of the closest approach";
  EXPECT_TRUE(ended);
  EXPECT_FALSE(loss);
  EXPECT_TRUE(engine.book().conflicts().empty());
  EXPECT_TRUE(engine.advisories().empty());
}

// The simulator's plan and the controller's clearance come on two topics from two writers: the
// plan showing a cleared level may be taken first (the service, busy for 1.4 s, took both in one
// batch, plans first). Taken then as the filed level (no clearance known), the level made the
// resume predicted to stay there: verified at once, it flew back down into the loss
// (atc_loop_safety's quick controller, on a loaded machine).
TEST(AdvisoryEngine, APlanHeardBeforeItsClearanceLeavesTheFiledLevelAlone) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  const std::string id = "encounterA~encounterB";
  const EngineOutput first = feed(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 1U);
  const std::vector<PublishedResolution>& ranked = first.advisories[0].ranked;
  const auto level = std::find_if(ranked.begin(), ranked.end(), [](const PublishedResolution& r) {
    return r.resolution.verified && (r.resolution.command.kind == simulator::CommandKind::kClimb ||
                                     r.resolution.command.kind == simulator::CommandKind::kDescend);
  });
  ASSERT_NE(level, ranked.end()) << "no verified level change to clear";
  const PublishedResolution& cleared = *level;
  flight.obey(cleared.callsign, cleared.resolution.command);
  const std::int64_t issued_ns = flight.now_ns();
  // One batch a second later, as the service takes it from DDS: the plan first, then the clearance.
  flight.fly_to(1.0);
  for (std::size_t i = 0; i < flight.size(); ++i)
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
  engine.on_clearance(clearance_of(cleared, id, issued_ns));
  for (std::size_t i = 0; i < flight.size(); ++i)
    engine.on_track(flight.sample(i), flight.now_ns());

  std::optional<int> resumed_t;
  bool loss = false;
  for (int t = 2; t <= 900 && (!resumed_t || t <= *resumed_t + 300); ++t) {
    const EngineOutput out = feed(engine, flight, t);
    loss = loss || flight.in_loss();
    for (const AdvisoryUpdate& a : out.advisories) {
      if (resumed_t || a.basis != Basis::kResume || a.ended || a.ranked.empty() ||
          !a.ranked[0].resolution.verified)
        continue;
      flight.obey(cleared.callsign, {simulator::CommandKind::kResume, 0.0});
      engine.on_clearance(clearance(cleared.callsign, cleared.track_id,
                                    simulator::CommandKind::kResume, 0.0, id, 0.0,
                                    flight.now_ns()));
      resumed_t = t;
    }
  }
  ASSERT_TRUE(resumed_t) << "no verified resume";
  EXPECT_FALSE(loss) << "the resume, verified at the cleared level, flew back into the loss";
}

// A slow overtake on one track: B, faster, descends under A. At the closest approach of the
// detection window (the real one comes later) B is still behind A: resuming (back to the level
// the plan held before the clearance, which the service must work out, as plans carry the
// cleared level only) would take it into A's path. The resume is not verified, and the conflict
// ends with no loss and no new conflict (which the service would advise again at once).
TEST(AdvisoryEngine, AClearedResumeDoesNotLeadBackIntoTheConflict) {
  simulator::EncounterSpec spec;
  spec.angle_deg = 0.0;
  spec.trail_m = 11'000.0;  // the loss 385 s ahead, the closest approach about 900 s
  spec.type_a = "A320";     // M0.78, ahead
  spec.type_b = "B77W";     // M0.84, behind
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight(simulator::make_encounter(spec));
  const std::string id = "encounterA~encounterB";
  bool cleared = false, resumed = false, predicted_after_resume = false, loss = false;
  for (int t = 0; t <= 1800; ++t) {
    const EngineOutput out = feed(engine, flight, t);
    loss = loss || flight.in_loss();
    for (const icd::Conflict& c : out.conflicts)
      if (resumed && c.state == ConflictState::kPredicted) predicted_after_resume = true;
    for (const AdvisoryUpdate& a : out.advisories) {
      if (a.ended || a.conflict_id != id || a.ranked.empty()) continue;
      const PublishedResolution& first = a.ranked[0];
      if (!first.resolution.verified) continue;
      const bool resume = a.basis == Basis::kResume;
      if (cleared && !resume) continue;
      flight.obey(first.callsign, first.resolution.command);
      engine.on_clearance(clearance_of(first, id, flight.now_ns()));
      cleared = true;
      resumed = resumed || resume;
    }
  }
  ASSERT_TRUE(cleared) << "no verified advice to clear";
  EXPECT_FALSE(loss);
  EXPECT_FALSE(predicted_after_resume) << "the resume led back into a conflict";
}

TEST(AdvisoryEngine, AStoppedFeedEndsEveryConflictAndAdvisory) {
  EngineSettings settings = immediate();
  settings.input_timeout_s = 10.0;
  AdvisoryEngine engine(settings, &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().size(), 1U);
  EXPECT_TRUE(engine.tick(flight.now_ns() + 9 * kSecond).empty());
  const EngineOutput out = engine.tick(flight.now_ns() + 10 * kSecond);
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].state, ConflictState::kEnded);
  ASSERT_EQ(out.advisories.size(), 1U);
  EXPECT_TRUE(out.advisories[0].ended);
  EXPECT_TRUE(engine.input_timed_out());
  EXPECT_TRUE(engine.tick(flight.now_ns() + 11 * kSecond).empty());  // ended once
}

// With a publisher, each advisory goes out as it is made, with the conflicts before it; what the
// engine returns is the rest. The same advice either way, in the same order.
TEST(AdvisoryEngine, WithAPublisherEachAdvisoryGoesOutAsItIsMadeAndTheAdviceIsTheSame) {
  AdvisoryEngine returned(immediate(), &shipped_policy());
  AdvisoryEngine streamed(immediate(), &shipped_policy());
  std::vector<EngineOutput> published;
  streamed.set_publisher([&](const EngineOutput& out) { published.push_back(out); });
  Flight a, b;
  EngineOutput all_returned, all_streamed;
  for (int t = 0; t <= 30; ++t) {
    all_returned.append(feed(returned, a, t));
    all_streamed.append(feed(streamed, b, t));
  }
  EXPECT_TRUE(all_streamed.advisories.empty()) << "every advisory went to the publisher";
  ASSERT_FALSE(published.empty());
  EngineOutput given;
  for (const EngineOutput& out : published) {
    ASSERT_FALSE(out.advisories.empty()) << "a publication without an advisory";
    given.append(out);
  }
  given.append(all_streamed);
  ASSERT_EQ(given.advisories.size(), all_returned.advisories.size());
  for (std::size_t i = 0; i < given.advisories.size(); ++i) {
    EXPECT_EQ(given.advisories[i].conflict_id, all_returned.advisories[i].conflict_id) << i;
    ASSERT_EQ(given.advisories[i].ranked.size(), all_returned.advisories[i].ranked.size()) << i;
    for (std::size_t r = 0; r < given.advisories[i].ranked.size(); ++r)
      EXPECT_EQ(given.advisories[i].ranked[r].resolution.text,
                all_returned.advisories[i].ranked[r].resolution.text);
  }
  ASSERT_EQ(given.conflicts.size(), all_returned.conflicts.size());
  EXPECT_EQ(published.front().conflicts.size(), 1U) << "the conflict before its first advisory";
}

// A feed that stops for minutes (a night without aircraft, an outage) and comes back: the first
// samples after it are new traffic, not a data time far ahead of a picture that is gone.
TEST(AdvisoryEngine, AFeedBackAfterItsInputTimeoutIsAcceptedAsANewPicture) {
  EngineSettings settings = immediate();
  settings.input_timeout_s = 10.0;
  AdvisoryEngine engine(settings, &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  const std::int64_t stopped_ns = flight.now_ns();
  engine.tick(stopped_ns + 10 * kSecond);
  ASSERT_TRUE(engine.input_timed_out());
  flight.fly_to(400.0);  // 400 s on, past the picture's max_ahead_s of data time
  for (std::size_t i = 0; i < flight.size(); ++i)
    engine.on_track(flight.sample(i), flight.now_ns());
  EXPECT_EQ(engine.picture().rejected(), 0U) << "the samples after the outage were refused";
  EXPECT_FALSE(engine.input_timed_out());
  ASSERT_NE(engine.picture().find("encounterA"), nullptr);
  EXPECT_EQ(engine.picture().find("encounterA")->sample.time_ns, flight.now_ns());
}

// Replayed in fast time the wall clock all but stands still: a silence of the whole feed (up to
// 604 s on the Kansai night) is seen in data time, and the samples after it start a new picture.
TEST(AdvisoryEngine, InFastTimeAFeedBackAfterASilenceOfTheInputTimeoutStartsANewPicture) {
  AdvisoryEngine engine(in_fast_time(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().size(), 1U);
  flight.fly_to(400.0);
  const std::int64_t wall_ns = kT0 + kSecond;  // a second of wall time since
  EngineOutput out = engine.on_track(flight.sample(0), wall_ns);
  EXPECT_TRUE(out.conflicts.empty()) << "one sample alone is held";
  out.append(engine.on_track(flight.sample(1), wall_ns));
  EXPECT_EQ(engine.picture().rejected(), 0U);
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].state, ConflictState::kEnded) << "the input timeout's end";
  ASSERT_NE(engine.picture().find("encounterA"), nullptr);
  EXPECT_EQ(engine.picture().find("encounterA")->sample.time_ns, flight.now_ns());
  EXPECT_EQ(engine.picture().find("encounterB")->sample.time_ns, flight.now_ns());
}

// A lone aircraft at the edge of a receiver's range, heard every 110 s or so in fast time: each
// of its samples is a new picture, as the wall clock's input timeout makes it live.
TEST(AdvisoryEngine, InFastTimeALoneAircraftHeardRarelyIsNeverRefused) {
  AdvisoryEngine engine(in_fast_time(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  for (const double t : {400.0, 510.0, 548.0, 563.0}) {
    flight.fly_to(t);
    engine.on_track(flight.sample(0), kT0 + kSecond);
  }
  EXPECT_EQ(engine.picture().rejected(), 0U);
  ASSERT_NE(engine.picture().find("encounterA"), nullptr);
  EXPECT_EQ(engine.picture().find("encounterA")->sample.time_ns, flight.now_ns());
  EXPECT_EQ(engine.picture().find("encounterB"), nullptr) << "gone with the first silence";
}

// In fast time one sample far ahead among a feed that goes on is refused, not a new picture.
TEST(AdvisoryEngine, InFastTimeOneSampleWithABadTimeIsRefusedAndThePictureKept) {
  AdvisoryEngine engine(in_fast_time(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  flight.fly_to(1.0);
  TrackSample bad = flight.sample(0);
  bad.time_ns += 3600 * kSecond;
  EngineOutput out = engine.on_track(bad, kT0 + kSecond);
  out.append(engine.on_track(flight.sample(1), kT0 + kSecond));
  EXPECT_EQ(
      engine.picture().rejected_by_reason()[static_cast<std::size_t>(RejectReason::kTimeAhead)],
      1U);
  EXPECT_EQ(engine.book().conflicts().size(), 1U) << "the conflict goes on";
  EXPECT_EQ(engine.picture().size(), 2U);
}

TEST(AdvisoryEngine, AnEndedTrackEndsItsConflicts) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().size(), 1U);
  const EngineOutput out = engine.on_track_ended("encounterB");
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].state, ConflictState::kEnded);
  ASSERT_EQ(out.advisories.size(), 1U);
  EXPECT_TRUE(out.advisories[0].ended);
  EXPECT_EQ(engine.picture().find("encounterB"), nullptr);
}

TEST(AdvisoryEngine, ATrackSilentForTheInputTimeoutIsDropped) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().size(), 1U);
  // Only A reports from now on: B's last sample arrived at t = 0.
  EngineOutput out;
  for (int t = 1; t <= 10; ++t) {
    flight.fly_to(t);
    engine.on_track(flight.sample(0), flight.now_ns());
    out = engine.tick(flight.now_ns());
    if (t < 10) {
      EXPECT_NE(engine.picture().find("encounterB"), nullptr) << t;
    }
  }
  EXPECT_EQ(engine.picture().find("encounterB"), nullptr);
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].state, ConflictState::kEnded);
  EXPECT_FALSE(engine.input_timed_out());  // A still reports
}

// Replayed in fast time (wall time nearly still), a track that stopped reporting is dropped by
// the data time of the newest sample, so that the median data clock does not stay with it and
// refuse the others' samples as too far ahead.
TEST(AdvisoryEngine, InFastTimeASilentTrackIsDroppedByTheNewestSamplesDataTime) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  flight.fly_to(0.0);
  // A and a second aircraft beside it (C) stop reporting at once: two of three, the median.
  TrackSample c = flight.sample(0);
  c.track_id = c.callsign = "encounterC";
  c.lat_deg += 0.5;
  engine.on_track(flight.sample(0), kT0);
  engine.on_track(c, kT0);
  for (int t = 0; t <= 120; t += 10) {
    flight.fly_to(t);
    const std::int64_t wall_ns =
        kT0 + t * std::int64_t{1'000'000};  // a millisecond of wall time a step
    engine.on_track(flight.sample(1), wall_ns);
    engine.tick(wall_ns);
  }
  EXPECT_EQ(engine.picture().rejected(), 0U) << "a sample of B refused as too far ahead";
  EXPECT_EQ(engine.picture().find("encounterA"), nullptr) << "A is 120 s behind the newest";
  EXPECT_EQ(engine.picture().find("encounterC"), nullptr);
  EXPECT_NE(engine.picture().find("encounterB"), nullptr);
}

// A feed that updates every 12 s (a radar's scan) and carries no flight plans: with the Europe
// example's timeouts the conflict is detected from the states and stays up between updates;
// with the 1 Hz defaults each track is given up 10 s after its last sample, before its next.
TEST(AdvisoryEngine, ATwelveSecondFeedKeepsItsConflictWithTheTimeoutsOfTheEuropeExample) {
  const auto run = [](const EngineSettings& settings) {
    AdvisoryEngine engine(settings, &shipped_policy());
    Flight flight;
    std::vector<icd::Conflict> conflicts;
    for (int t = 0; t <= 120; ++t) {
      flight.fly_to(t);
      EngineOutput out;
      if (t % 12 == 0)
        for (std::size_t i = 0; i < flight.size(); ++i)
          out.append(engine.on_track(flight.sample(i), flight.now_ns()));
      out.append(engine.tick(flight.now_ns()));
      conflicts.insert(conflicts.end(), out.conflicts.begin(), out.conflicts.end());
    }
    return conflicts;
  };
  EngineSettings europe = EngineSettings::from(service::read_advisor_config(
      std::string(ATC_PROJECT_DIR) + "/deploy/config/advisor-europe.toml"));
  europe.search_on_thread = false;
  const std::vector<icd::Conflict> kept = run(europe);
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front().method, icd::Method::kState) << "no plans: predicted from the states";
  for (const icd::Conflict& c : kept) EXPECT_NE(c.state, ConflictState::kEnded) << c.conflict_id;
  EngineSettings hertz = immediate();
  const std::vector<icd::Conflict> given_up = run(hertz);
  EXPECT_TRUE(std::any_of(given_up.begin(), given_up.end(), [](const icd::Conflict& c) {
    return c.state == ConflictState::kEnded;
  })) << "the 1 Hz input timeout ends the tracks between updates";
}

// Real feeds bring no flight plans: the conflict is predicted from the states, and its
// resolutions are still flown and verified in fast time, on the intent assumed from each
// aircraft's state (a route straight ahead, its level held), and the advice says so. Flown by
// the pilot as advised, the first keeps the pair separated.
TEST(AdvisoryEngine, WithoutFlightPlansResolutionsAreVerifiedOnTheAssumedIntent) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  flight.fly_to(0.0);
  EngineOutput out;
  for (std::size_t i = 0; i < flight.size(); ++i)
    out.append(engine.on_track(flight.sample(i), flight.now_ns()));
  out.append(engine.tick(flight.now_ns()));
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].method, icd::Method::kState);
  ASSERT_EQ(out.advisories.size(), 1U);
  const AdvisoryUpdate& a = out.advisories[0];
  EXPECT_EQ(a.unverified, Unverified::kNone);
  ASSERT_FALSE(a.ranked.empty());
  const PublishedResolution first = a.ranked[0];
  EXPECT_TRUE(first.resolution.verified) << first.resolution.text;
  EXPECT_TRUE(first.resolution.intent_assumed);
  for (const PublishedResolution& r : a.ranked)
    EXPECT_NE(r.resolution.command.kind, simulator::CommandKind::kDirectTo)
        << "no route to go direct on";
  const icd::Advisory published = advisory_message(a, *engine.epoch_ns());
  const std::string& text = published.ranked.at(0).text;
  ASSERT_GE(text.size(), kIntentAssumedNote.size());
  EXPECT_EQ(text.substr(text.size() - kIntentAssumedNote.size()), kIntentAssumedNote) << text;
  EXPECT_EQ(text.rfind(first.resolution.text, 0), 0U) << text;

  flight.obey(first.callsign, first.resolution.command);
  for (int t = 1; t <= static_cast<int>(a.los_t_s) + 300; ++t) {
    flight.fly_to(t);
    ASSERT_FALSE(flight.in_loss()) << "at " << t << " s, flying " << first.resolution.text;
  }
}

// The head-on encounter with C 40 km behind B on B's route: two conflicts sharing A.
simulator::Scenario two_conflicts_sharing_a() {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit c = s.aircraft.at(1);
  c.callsign = "encounterC";
  c.position = simulator::destination(c.position, std::fmod(c.heading_deg + 180.0, 360.0), 40e3);
  s.aircraft.push_back(c);
  return s;
}

// B and then C, 40 km behind B on B's route, meet A head-on: two conflicts sharing A. Solved in
// the order of their losses, the second is verified with the first's first-ranked resolution
// as flown, and no aircraft is given two different first-ranked instructions.
TEST(AdvisoryEngine, TwoConflictsSharingAnAircraftGetConsistentAdvice) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight(two_conflicts_sharing_a());
  for (int t = 0; t <= 90; ++t) feed(engine, flight, t);
  const std::map<std::string, AdvisoryUpdate>& advisories = engine.advisories();
  ASSERT_EQ(advisories.count("encounterA~encounterB"), 1U);
  ASSERT_EQ(advisories.count("encounterA~encounterC"), 1U);
  const AdvisoryUpdate& first = advisories.at("encounterA~encounterB");
  const AdvisoryUpdate& second = advisories.at("encounterA~encounterC");
  ASSERT_LT(first.los_t_s, second.los_t_s);
  ASSERT_FALSE(first.ranked.empty());
  ASSERT_TRUE(first.ranked[0].resolution.verified);
  const std::string& instructed = first.ranked[0].track_id;
  for (const PublishedResolution& r : second.ranked) {
    const bool same_aircraft = r.track_id == instructed;
    const bool same_command =
        r.resolution.command.kind == first.ranked[0].resolution.command.kind &&
        r.resolution.command.change == first.ranked[0].resolution.command.change;
    EXPECT_TRUE(!same_aircraft || same_command) << instructed << " would get " << r.resolution.text
                                                << " after " << first.ranked[0].resolution.text;
  }
  ASSERT_FALSE(second.ranked.empty());
  EXPECT_TRUE(second.ranked[0].resolution.verified);
}

// The same two conflicts: when the earlier one's advisory goes (B's track ends), the later one,
// verified with that advisory's instruction as flown, is verified again without it.
TEST(AdvisoryEngine, ALaterConflictIsVerifiedAgainWhenTheEarlierAdviceGoes) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight(two_conflicts_sharing_a());
  for (int t = 0; t <= 90; ++t) feed(engine, flight, t);
  ASSERT_EQ(engine.advisories().count("encounterA~encounterB"), 1U);
  ASSERT_EQ(engine.advisories().count("encounterA~encounterC"), 1U);
  ASSERT_TRUE(engine.advisories().at("encounterA~encounterB").ranked.at(0).resolution.verified);
  const EngineCounters before = engine.counters();

  engine.on_track_ended("encounterB");
  EXPECT_EQ(engine.advisories().count("encounterA~encounterB"), 0U);
  EXPECT_EQ(engine.counters().dependants_reverified, before.dependants_reverified + 1);
  EXPECT_EQ(engine.counters().advisories_computed, before.advisories_computed + 1);
  ASSERT_EQ(engine.advisories().count("encounterA~encounterC"), 1U);
  const AdvisoryUpdate& later = engine.advisories().at("encounterA~encounterC");
  ASSERT_FALSE(later.ranked.empty());
  EXPECT_TRUE(later.ranked[0].resolution.verified);

  // An advisory with no instruction before or after changes nothing for the others.
  const EngineCounters after = engine.counters();
  engine.on_track_ended("encounterNobody");
  EXPECT_EQ(engine.counters().dependants_reverified, after.dependants_reverified);
}

// two_conflicts_sharing_a with D 400 m above them on B's track, meeting A head-on some 320 s
// after the centre: past the window of A's conflict with B (its loss + 300 s), inside that of
// A's later conflict with C.
simulator::Scenario sharing_a_with_d_above() {
  simulator::Scenario s = two_conflicts_sharing_a();
  const simulator::AircraftInit& a = s.aircraft.at(0);
  simulator::AircraftInit d = s.aircraft.at(1);
  const simulator::LatLon centre = d.route.at(d.active_waypoint).position;
  const double gs_mps = simulator::distance_m(a.position, centre) / 330.0;
  d.callsign = "encounterD";
  d.alt_m = d.cleared_alt_m = a.alt_m + 400.0;
  d.position = simulator::destination(d.position, std::fmod(d.heading_deg + 180.0, 360.0),
                                      320.0 * 2 * gs_mps);
  s.aircraft.push_back(d);
  return s;
}

// A's climb of 300 m, which separates A from B and C, meets D just past the first conflict's
// window: the first resolution is verified through the later conflict's window too (the later
// one is checked with it as flown), so that the later conflict has a verified resolution (else
// every check of it met D, and nothing verified for it until the climb was cleared).
TEST(AdvisoryEngine, AResolutionIsVerifiedThroughTheWindowsOfItsAircraftsLaterConflicts) {
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(sharing_a_with_d_above());
  for (int t = 0; t <= 90; ++t) feed(engine, flight, t);
  const std::map<std::string, AdvisoryUpdate>& advisories = engine.advisories();
  ASSERT_EQ(advisories.count("encounterA~encounterB"), 1U);
  ASSERT_EQ(advisories.count("encounterA~encounterC"), 1U);
  EXPECT_EQ(advisories.count("encounterA~encounterD"), 0U);  // D meets no one as predicted
  for (const char* id : {"encounterA~encounterB", "encounterA~encounterC"}) {
    const AdvisoryUpdate& a = advisories.at(id);
    ASSERT_FALSE(a.ranked.empty()) << id;
    EXPECT_TRUE(a.ranked.front().resolution.verified)
        << id << ": " << a.ranked.front().resolution.text;
  }
}

// Two head-on encounters at one level, the second `east_m` east of the first and 15 s later.
simulator::Scenario two_encounters_apart(double east_m) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::EncounterSpec far;
  far.id = "far";
  far.centre = simulator::destination(far.centre, 90.0, east_m);
  far.t_centre_s += 15.0;
  const simulator::Scenario f = simulator::make_encounter(far);
  s.aircraft.insert(s.aircraft.end(), f.aircraft.begin(), f.aircraft.end());
  return s;
}

// An instruction bears on a later conflict only as far as the commands can take the aircraft:
// both conflicts advised a level change, the earlier one's going changes nothing 30 km away
// (by a searched command's reach, 50 km, the later one was advised again).
TEST(AdvisoryEngine, AnInstructionBeyondALaterConflictsReachLeavesItsAdviceAlone) {
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(two_encounters_apart(30e3));
  for (int t = 0; t <= 5; ++t) feed(engine, flight, t);
  ASSERT_EQ(engine.advisories().count("encounterA~encounterB"), 1U);
  ASSERT_EQ(engine.advisories().count("farA~farB"), 1U);
  const AdvisoryUpdate& earlier = engine.advisories().at("encounterA~encounterB");
  const AdvisoryUpdate& later = engine.advisories().at("farA~farB");
  ASSERT_LT(earlier.los_t_s, later.los_t_s);
  for (const AdvisoryUpdate* a : {&earlier, &later}) {
    ASSERT_FALSE(a->ranked.empty());
    ASSERT_TRUE(a->ranked.front().resolution.verified);
    ASSERT_EQ(a->ranked.front().resolution.command.kind, simulator::CommandKind::kClimb);
  }
  const EngineCounters before = engine.counters();
  engine.on_track_ended("encounterB");
  EXPECT_EQ(engine.advisories().count("encounterA~encounterB"), 0U);
  EXPECT_EQ(engine.counters().dependants_reverified, before.dependants_reverified);
  EXPECT_EQ(engine.counters().advisories_computed, before.advisories_computed);
}

// Three aircraft converging on one point 120 degrees apart: three conflicts in mutual conflict,
// a cluster. The network, trained on pairs, is not asked: each is searched and says so, or,
// once the instructions advised for the earlier ones separate it, needs no further instruction.
// Every first resolution is verified, with one instruction per aircraft at most (two advisories
// may advise one instruction: a first resolution kept while an earlier conflict's now gives it).
TEST(AdvisoryEngine, AClusterOfThreeIsSolvedBySearchAndSaysSo) {
  const simulator::Scenario s = test::three_converging();
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight(s);
  for (int t = 0; t <= 5; ++t) feed(engine, flight, t);
  ASSERT_EQ(engine.advisories().size(), 3U) << "A~B, A~C and B~C";
  std::map<std::string, std::pair<simulator::CommandKind, double>> instructed;
  std::size_t instructions = 0;
  for (const auto& [id, a] : engine.advisories()) {
    ASSERT_FALSE(a.ranked.empty()) << id;
    const PublishedResolution& first = a.ranked[0];
    EXPECT_TRUE(first.resolution.verified) << id;
    EXPECT_FLOAT_EQ(first.resolution.q_value, 0.0F) << id << ": a search result";
    if (first.resolution.command.kind == simulator::CommandKind::kNone) {
      EXPECT_EQ(a.basis, Basis::kSearch) << id;
      EXPECT_NE(first.resolution.text.find("no further instruction"), std::string::npos);
      continue;
    }
    EXPECT_EQ(a.basis, Basis::kCluster) << id << " asked at " << a.t_s;
    const std::pair command{first.resolution.command.kind, first.resolution.command.change};
    const auto [given, added] = instructed.emplace(first.track_id, command);
    EXPECT_TRUE(added || given->second == command) << first.track_id << " instructed twice";
    ++instructions;
  }
  EXPECT_GE(instructions, 1U);
}

// Two commands together ("A climb, with C descend" for A~B): the other command was advised by
// C's next conflict, A~C, which A's climb alone ends; B~C's "no further instruction", relying on
// it, then advised C's descent as its own before the controller's second clearance came (the
// dense loop set, g3001_000028: two clearances of one batch, heard one after the other). The
// other command is the conflict's with the pair's other aircraft, B~C, and nothing advised
// changes when only A's climb is cleared.
TEST(AdvisoryEngine, TheOtherCommandOfTwoStaysAdvisedWhenTheFirstIsClearedAlone) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight(test::three_converging());
  for (int t = 0; t <= 5; ++t) feed(engine, flight, t);
  const auto two =
      std::find_if(engine.advisories().begin(), engine.advisories().end(), [](const auto& entry) {
        return !entry.second.ranked.empty() && entry.second.ranked[0].resolution.verified &&
               entry.second.ranked[0].resolution.with.has_value();
      });
  ASSERT_NE(two, engine.advisories().end()) << "no resolution of two commands";
  const std::string cluster_id = two->first;
  const PublishedResolution first = two->second.ranked[0];
  const std::string other_pair_aircraft =
      two->second.track_a == first.track_id ? two->second.track_b : two->second.track_a;
  const std::string with_track = first.resolution.with->track_id;
  ASSERT_NE(with_track, other_pair_aircraft) << "the other command is for a third aircraft";
  const std::string gives_with =
      std::min(with_track, other_pair_aircraft) + "~" + std::max(with_track, other_pair_aircraft);

  // What each conflict advises first (aircraft, command kind, change), by conflict.
  using Instruction = std::tuple<std::string, simulator::CommandKind, double>;
  const auto firsts = [&engine] {
    std::map<std::string, Instruction> out;
    for (const auto& [id, a] : engine.advisories())
      if (!a.ranked.empty() && a.ranked[0].resolution.verified)
        out.emplace(id, Instruction{a.ranked[0].track_id, a.ranked[0].resolution.command.kind,
                                    a.ranked[0].resolution.command.change});
    return out;
  };
  const auto before = firsts();
  ASSERT_EQ(before.size(), engine.advisories().size()) << "every conflict verified";
  ASSERT_EQ(before.count(gives_with), 1U);
  EXPECT_EQ(before.at(gives_with), (Instruction{with_track, first.resolution.with->command.kind,
                                                first.resolution.with->command.change}));

  flight.obey(first.callsign, first.resolution.command);
  engine.on_clearance(clearance_of(first, cluster_id, flight.now_ns()));
  for (int t = 6; t <= 15; ++t) {
    feed(engine, flight, t);
    for (const auto& [id, advised] : firsts()) {
      if (id == cluster_id) continue;  // cleared
      ASSERT_EQ(before.count(id), 1U) << id << " is new";
      EXPECT_EQ(advised, before.at(id)) << id << " at " << t << " s";
    }
  }
  ASSERT_EQ(engine.advisories().count(gives_with), 1U) << "the other command is not advised";
}

TEST(AdvisoryEngine, ARejectedSampleIsCountedAndChangesNothing) {
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight;
  feed(engine, flight, 0.0);
  TrackSample bad = flight.sample(0);
  bad.time_ns += kSecond;
  bad.alt_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(engine.on_track(bad, bad.time_ns).empty());
  EXPECT_EQ(engine.picture().rejected_by_reason()[static_cast<std::size_t>(RejectReason::kNan)],
            1U);
  EXPECT_EQ(engine.picture().find("encounterA")->sample.time_ns, kT0);
}

TEST(AdvisoryEngine, WithoutAModelTheAdviceIsSearched) {
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight;
  const EngineOutput out = feed(engine, flight, 0.0);
  ASSERT_EQ(out.advisories.size(), 1U);
  EXPECT_EQ(out.advisories[0].basis, Basis::kSearch);
  EXPECT_TRUE(out.advisories[0].ranked.at(0).resolution.verified);
  EXPECT_EQ(out.advisories[0].unverified, Unverified::kNone);
  EXPECT_EQ(engine.unverified_conflicts(), 0U);
}

TEST(AdvisoryEngine, AConflictTooNearToActOnSaysSoAndIsCounted) {
  EngineSettings settings = immediate();
  settings.advice.act_delay_s = 3600.0;  // every loss is nearer than that
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  const EngineOutput out = feed(engine, flight, 0.0);
  ASSERT_EQ(out.advisories.size(), 1U);
  EXPECT_FALSE(out.advisories[0].ranked.at(0).resolution.verified);
  EXPECT_EQ(out.advisories[0].unverified, Unverified::kTooLate);
  EXPECT_EQ(engine.unverified_conflicts(), 1U);
}

TEST(AdvisoryEngine, ProcessedThroughIsTheNewestAcceptedSample) {
  AdvisoryEngine engine(immediate(), nullptr);
  EXPECT_EQ(engine.processed_through_ns(kT0), 0);
  Flight flight;
  feed(engine, flight, 0.0);
  feed(engine, flight, 1.0);
  EXPECT_EQ(engine.processed_through_ns(kT0 + 2 * kSecond), kT0 + kSecond);
  TrackSample bad = flight.sample(0);  // rejected: it must not move the time
  bad.time_ns += 5 * kSecond;
  bad.alt_m = std::numeric_limits<double>::quiet_NaN();
  engine.on_track(bad, bad.time_ns);
  EXPECT_EQ(engine.processed_through_ns(kT0 + 2 * kSecond), kT0 + kSecond);
}

TEST(AdvisoryEngine, ASearchUnderWayHoldsProcessedThroughToItsWallTime) {
  // Verified at 1,000 m vertically (detected at 300 m): the search runs on its thread, and its
  // result is not taken (no tick) while the samples come.
  EngineSettings settings = threaded();
  settings.advice.minima.vertical_m = 1000.0;
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  EngineOutput first;  // the samples without the tick, which would take the search's result
  for (std::size_t i = 0; i < flight.size(); ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    first.append(engine.on_track(flight.sample(i), flight.now_ns()));
  }
  ASSERT_FALSE(first.advisories.empty());
  ASSERT_EQ(first.advisories.back().basis, Basis::kPending);
  // The data runs ahead of the wall clock (a paced loop): 3 data seconds in 30 ms of wall.
  for (std::int64_t s = 1; s <= 3; ++s) {
    flight.fly_to(static_cast<double>(s));
    for (std::size_t i = 0; i < flight.size(); ++i)
      engine.on_track(flight.sample(i), kT0 + s * 10'000'000);
  }
  // Begun at the newest sample of t = 0 (kT0), 30 ms of wall ago: 30 ms of data done.
  EXPECT_EQ(engine.processed_through_ns(kT0 + 30'000'000), kT0 + 30'000'000);
  // Later on the wall clock, no further than the samples.
  EXPECT_EQ(engine.processed_through_ns(kT0 + 10 * kSecond), kT0 + 3 * kSecond);
}

// One second of the feed of the aircraft from index `from` on only.
EngineOutput feed_from(AdvisoryEngine& engine, Flight& flight, double t_s, std::size_t from) {
  flight.fly_to(t_s);
  EngineOutput all;
  for (std::size_t i = from; i < flight.size(); ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    all.append(engine.on_track(flight.sample(i), flight.now_ns()));
  }
  all.append(engine.tick(flight.now_ns()));
  return all;
}

// The last advisory of `conflict_id` in `out` (which must outlive the pointer), or nullptr.
const AdvisoryUpdate* advisory_of(const EngineOutput& out, const std::string& conflict_id) {
  const AdvisoryUpdate* found = nullptr;
  for (const AdvisoryUpdate& a : out.advisories)
    if (a.conflict_id == conflict_id) found = &a;
  return found;
}

// The head-on encounter with NBR0 flying A's route 300 m above it (at 9500 m), and where in the
// aircraft list it goes.
enum class NeighbourOrder { kFirst, kLast };
simulator::Scenario encounter_with_neighbour(NeighbourOrder order) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit neighbour = s.aircraft.at(0);
  neighbour.callsign = "NBR0";
  neighbour.alt_m = neighbour.cleared_alt_m = 9500.0;
  s.aircraft.insert(order == NeighbourOrder::kFirst ? s.aircraft.begin() : s.aircraft.end(),
                    neighbour);
  return s;
}

// The one advisory of the head-on pair in `out`, verified, its first resolution not A's climb
// into NBR0's level.
void expect_advised_clear_of_the_neighbour(const EngineOutput& out) {
  std::vector<const AdvisoryUpdate*> advised;
  for (const AdvisoryUpdate& a : out.advisories)
    if (a.conflict_id == "encounterA~encounterB") advised.push_back(&a);
  ASSERT_EQ(advised.size(), 1U);
  ASSERT_TRUE(advised[0]->ranked.at(0).resolution.verified);
  EXPECT_NE(advised[0]->ranked[0].resolution.text, "encounterA climb to 9500 m");
}

// Head on at 9200 m with a neighbour on A's route 300 m above: the search's first choice
// without it is blocked, and another is published. Once the neighbour's track has ended and the
// conflict is advised again (a minute later), the search alone would choose otherwise; the
// published resolution still verifies, so it stays first.
TEST(AdvisoryEngine, APublishedVerifiedResolutionStaysFirstWhileItVerifies) {
  const std::string id = "encounterA~encounterB";
  AdvisoryEngine unblocked(immediate(), nullptr);
  Flight plain;
  const EngineOutput free_out = feed(unblocked, plain, 0.0);
  const AdvisoryUpdate* free_choice = advisory_of(free_out, id);
  ASSERT_NE(free_choice, nullptr);
  const simulator::AtcCommand preferred = free_choice->ranked.at(0).resolution.command;

  simulator::Scenario s = encounter_with_neighbour(NeighbourOrder::kFirst);  // before the pair
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(s);
  const EngineOutput first_out = feed(engine, flight, 0.0);
  const AdvisoryUpdate* first = advisory_of(first_out, id);
  ASSERT_NE(first, nullptr);
  const PublishedResolution published = first->ranked.at(0);
  ASSERT_TRUE(published.resolution.verified);
  ASSERT_FALSE(published.resolution.command.kind == preferred.kind &&
               published.resolution.command.change == preferred.change)
      << "the neighbour must change the search's choice for this test to mean anything: "
      << published.resolution.text;

  engine.on_track_ended("NBR0");
  for (int t = 1; t <= 70; ++t) {
    const EngineOutput out = feed_from(engine, flight, t, 1);
    const AdvisoryUpdate* a = advisory_of(out, id);
    if (a == nullptr || a->ended) continue;
    ASSERT_FALSE(a->ranked.empty());
    EXPECT_EQ(a->ranked[0].track_id, published.track_id) << "at " << t << " s";
    EXPECT_EQ(a->ranked[0].resolution.command.kind, published.resolution.command.kind);
    EXPECT_DOUBLE_EQ(a->ranked[0].resolution.command.change, published.resolution.command.change);
  }
  EXPECT_GE(engine.counters().verified_kept, 1U) << "the conflict was not advised again";
  EXPECT_EQ(engine.counters().verified_lost, 0U);
}

// The same encounter with the neighbour reported after the pair: the conflict is advised
// before the neighbour is known (the search's first choice, A's climb into its level); when it
// comes in, the advice is verified again and no longer leads into it.
TEST(AdvisoryEngine, AnAircraftNewToThePictureGetsTheAdviceNearItVerifiedAgain) {
  const std::string id = "encounterA~encounterB";
  simulator::Scenario s = encounter_with_neighbour(NeighbourOrder::kLast);  // after the pair
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(s);
  const EngineOutput out = feed(engine, flight, 0.0);
  std::vector<const AdvisoryUpdate*> advised;
  for (const AdvisoryUpdate& a : out.advisories)
    if (a.conflict_id == id) advised.push_back(&a);
  ASSERT_GE(advised.size(), 2U) << "advised once the pair was known, again once NBR0 came";
  const PublishedResolution& before = advised.front()->ranked.at(0);
  EXPECT_EQ(before.resolution.text, "encounterA climb to 9500 m");
  const PublishedResolution& after = advised.back()->ranked.at(0);
  EXPECT_TRUE(after.resolution.verified);
  EXPECT_NE(after.resolution.text, before.resolution.text);
  EXPECT_GE(engine.counters().newcomers_reverified, 1U);
}

// A new picture settles before anything is advised: the head-on pair with its neighbour
// reported last, at the default settle_s (1 s). The conflict is published at once, its
// advisory a second later, with every aircraft known: its first resolution needs no change.
TEST(AdvisoryEngine, ANewPictureSettlesBeforeItsConflictsAreAdvised) {
  AdvisoryEngine engine(settling(), nullptr);
  Flight flight(encounter_with_neighbour(NeighbourOrder::kLast));
  const EngineOutput at_start = feed(engine, flight, 0.0);
  EXPECT_FALSE(at_start.conflicts.empty());
  EXPECT_TRUE(at_start.advisories.empty());
  expect_advised_clear_of_the_neighbour(feed(engine, flight, 1.0));
  EXPECT_EQ(engine.counters().newcomers_reverified, 0U);
}

// The same when the picture is not empty: a new scenario's aircraft arrive while an aircraft of
// the last one is still reported (its end is best effort). Settling counts from each aircraft's
// first sample, not from the picture's.
TEST(AdvisoryEngine, AircraftNewToABusyPictureSettleBeforeTheirConflictsAreAdvised) {
  simulator::Scenario s = encounter_with_neighbour(NeighbourOrder::kLast);
  simulator::AircraftInit earlier = s.aircraft.at(0);  // the last scenario's, far to the south
  earlier.callsign = "OLD0";
  earlier.position.lat_deg -= 3.0;
  for (simulator::Waypoint& w : earlier.route) w.position.lat_deg -= 3.0;
  s.aircraft.push_back(earlier);
  AdvisoryEngine engine(settling(), nullptr);
  Flight flight(s);
  const std::size_t old_index = flight.size() - 1;
  for (const double t : {0.0, 1.0, 2.0}) {  // the earlier aircraft alone, long settled
    flight.fly_to(t);
    engine.on_flight_plan(flight.plan(old_index));
    engine.on_track(flight.sample(old_index), flight.now_ns());
    engine.tick(flight.now_ns());
  }
  const EngineOutput arrival = feed(engine, flight, 3.0);
  EXPECT_FALSE(arrival.conflicts.empty());
  EXPECT_TRUE(arrival.advisories.empty());
  expect_advised_clear_of_the_neighbour(feed(engine, flight, 4.0));
}

// A cleared command is in its aircraft's plan: a later conflict of that aircraft must not fly
// it a second time. A and B head on at 9200 m; D flies B's route 300 m above, so far behind that
// it meets A just after A~B's window. Without a model A~B is advised A's climb to 9500 m; once it
// is cleared, A~D is predicted at 9500 m and advised while A~B still resolves. Flown twice, the
// climb would take A to 9800 m and A~D would look separated ("no further instruction"); it must
// get a command of its own.
TEST(AdvisoryEngine, AClearedCommandIsNotFlownAgainForALaterConflict) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit d = s.aircraft.at(1);  // B, 640 s further back on its route
  d.callsign = "encounterD";
  d.alt_m = d.cleared_alt_m = 9500.0;
  d.position = simulator::destination(d.position, d.heading_deg + 180.0, d.tas_mps * 640.0);
  s.aircraft.push_back(d);
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(s);
  const EngineOutput first = feed(engine, flight, 0.0);
  const AdvisoryUpdate* ab = advisory_of(first, "encounterA~encounterB");
  ASSERT_NE(ab, nullptr);
  const PublishedResolution cleared = ab->ranked.at(0);
  ASSERT_TRUE(cleared.resolution.verified);
  ASSERT_EQ(cleared.resolution.text, "encounterA climb to 9500 m");
  flight.obey(cleared.callsign, cleared.resolution.command);
  engine.on_clearance(clearance_of(cleared, "encounterA~encounterB", flight.now_ns()));
  const AdvisoryUpdate* ad = nullptr;
  for (int t = 1; t <= 400 && ad == nullptr; ++t) {
    feed(engine, flight, t);
    const auto found = engine.advisories().find("encounterA~encounterD");
    if (found != engine.advisories().end()) ad = &found->second;
  }
  ASSERT_NE(ad, nullptr) << "A~D was never advised";
  ASSERT_FALSE(ad->ranked.empty());
  EXPECT_NE(ad->ranked[0].resolution.command.kind, simulator::CommandKind::kNone)
      << ad->ranked[0].resolution.text;
}

// The conflicts of one aircraft that become advisable together are advised in the order of
// their losses: A meets C (on B's route, 80 s ahead of B) before it meets B. A~C first, then A~B
// with A~C's instruction in place, and A~B's first resolution is not replaced in the seconds
// after (advised first, it would be advised again at once once A~C's instruction came).
TEST(AdvisoryEngine, ConflictsOfOneAircraftAreAdvisedInTheOrderOfTheirLosses) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit c = s.aircraft.at(1);
  c.callsign = "encounterC";
  c.position = simulator::destination(c.position, c.heading_deg, c.tas_mps * 80.0);
  s.aircraft.push_back(c);
  EngineSettings settings = settling();  // both become advisable at 1 s
  AdvisoryEngine engine(settings, nullptr);
  Flight flight(s);
  std::vector<AdvisoryUpdate> published;
  for (int t = 0; t <= 5; ++t)
    for (AdvisoryUpdate& a : feed(engine, flight, t).advisories) published.push_back(std::move(a));
  const auto first_of = [&published](const std::string& id) {
    return std::find_if(published.begin(), published.end(),
                        [&id](const AdvisoryUpdate& a) { return a.conflict_id == id; });
  };
  const auto ac = first_of("encounterA~encounterC");
  const auto ab = first_of("encounterA~encounterB");
  ASSERT_NE(ac, published.end());
  ASSERT_NE(ab, published.end());
  EXPECT_LT(ac->los_t_s, ab->los_t_s);
  EXPECT_LT(ac - published.begin(), ab - published.begin()) << "A~B advised before A~C";
  std::set<std::string> ab_firsts;
  for (const AdvisoryUpdate& a : published)
    if (a.conflict_id == "encounterA~encounterB" && !a.ranked.empty())
      ab_firsts.insert(a.ranked[0].resolution.text);
  EXPECT_EQ(ab_firsts.size(), 1U) << testing::PrintToString(ab_firsts);
}

// "No further instruction" relies on the instructions advised for the earlier conflicts: when
// one of them goes uncleared with its conflict, the relying conflict advises it as its own while
// it verifies (the held-out loop set, g1001_000028: the conflict ended by another clearance).
// B meets C (on A's route, 80 s ahead of A) before it meets A. B~C is advised B's climb (a
// controller's first without a model); A~B, with it in place, no further instruction. C's track
// ends: A~B's own search would put A's climb first, a withdrawal of the instruction the
// controller was about to give; it advises B's climb.
TEST(AdvisoryEngine, AnInstructionReliedOnIsAdvisedByTheRelyingConflictWhenItsOwnEnds) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit c = s.aircraft.at(0);
  c.callsign = "encounterC";
  c.position = simulator::destination(c.position, c.heading_deg, c.tas_mps * 80.0);
  s.aircraft.insert(s.aircraft.begin(), c);  // first, so that feed_from(.., 1) leaves it out
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(s);
  for (int t = 0; t <= 3; ++t) feed(engine, flight, t);
  ASSERT_EQ(engine.advisories().count("encounterB~encounterC"), 1U);
  ASSERT_EQ(engine.advisories().count("encounterA~encounterB"), 1U);
  const PublishedResolution relied = engine.advisories().at("encounterB~encounterC").ranked.at(0);
  ASSERT_TRUE(relied.resolution.verified);
  ASSERT_EQ(relied.resolution.text, "encounterB climb to 9500 m");
  const PublishedResolution none = engine.advisories().at("encounterA~encounterB").ranked.at(0);
  ASSERT_TRUE(none.resolution.verified);
  ASSERT_EQ(none.resolution.command.kind, simulator::CommandKind::kNone);

  const EngineOutput out = engine.on_track_ended("encounterC");
  EXPECT_EQ(engine.advisories().count("encounterB~encounterC"), 0U);
  const AdvisoryUpdate* ab = advisory_of(out, "encounterA~encounterB");
  ASSERT_NE(ab, nullptr) << "A~B not advised again";
  ASSERT_FALSE(ab->ranked.empty());
  EXPECT_TRUE(ab->ranked[0].resolution.verified);
  EXPECT_EQ(ab->ranked[0].resolution.text, "encounterB climb to 9500 m");
  for (int t = 4; t <= 8; ++t) {
    feed_from(engine, flight, t, 1);
    EXPECT_EQ(engine.advisories().at("encounterA~encounterB").ranked.at(0).resolution.text,
              "encounterB climb to 9500 m")
        << t << " s";
  }
}

// The samples of one second without the engine's tick (which takes the search thread's results).
EngineOutput samples_only(AdvisoryEngine& engine, Flight& flight, double t_s) {
  flight.fly_to(t_s);
  EngineOutput all;
  for (std::size_t i = 0; i < flight.size(); ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    all.append(engine.on_track(flight.sample(i), flight.now_ns()));
  }
  return all;
}

// A second level change of the same size is another instruction than the one in force: A, cleared
// to climb 300 m to 9500 m for A~B, meets D there and is advised to climb 300 m again, to 9800 m.
// Taken for the clearance in force, that advice was not kept when advised again: a search ran
// and the advisory went pending meanwhile (the blocked loop set, g2001_000140, without the
// model: a verified first resolution withdrawn).
TEST(AdvisoryEngine, ASecondClimbOfTheSameSizeIsNotTheClearanceInForce) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit d = s.aircraft.at(1);  // as in AClearedCommandIsNotFlownAgain...
  d.callsign = "encounterD";
  d.alt_m = d.cleared_alt_m = 9500.0;
  d.position = simulator::destination(d.position, d.heading_deg + 180.0, d.tas_mps * 640.0);
  s.aircraft.push_back(d);
  EngineSettings settings = threaded();
  settings.reask_interval_s = 0.0;  // advised again at every sample
  AdvisoryEngine engine(settings, nullptr);
  Flight flight(s);
  const auto settle = [&engine] {
    engine.wait_for_searches();
    engine.collect_searches();
  };
  feed(engine, flight, 0.0);
  settle();
  const PublishedResolution cleared = engine.advisories().at("encounterA~encounterB").ranked.at(0);
  ASSERT_EQ(cleared.resolution.text, "encounterA climb to 9500 m");
  flight.obey(cleared.callsign, cleared.resolution.command);
  engine.on_clearance(clearance_of(cleared, "encounterA~encounterB", flight.now_ns()));
  std::optional<int> verified_at;
  for (int t = 1; t <= 400 && !verified_at; ++t) {
    feed(engine, flight, t);
    settle();
    const auto ad = engine.advisories().find("encounterA~encounterD");
    if (ad != engine.advisories().end() && !ad->second.ranked.empty() &&
        ad->second.ranked[0].resolution.verified)
      verified_at = t;
  }
  ASSERT_TRUE(verified_at) << "A~D never verified";
  ASSERT_EQ(engine.advisories().at("encounterA~encounterD").ranked[0].resolution.text,
            "encounterA climb to 9800 m");
  for (int t = *verified_at + 1; t <= *verified_at + 5; ++t) {
    samples_only(engine, flight, t);
    const AdvisoryUpdate& ad = engine.advisories().at("encounterA~encounterD");
    EXPECT_NE(ad.basis, Basis::kPending) << t << " s";
    ASSERT_FALSE(ad.ranked.empty()) << t << " s";
    EXPECT_EQ(ad.ranked[0].resolution.text, "encounterA climb to 9800 m") << t << " s";
    EXPECT_TRUE(ad.ranked[0].resolution.verified) << t << " s";
    settle();
  }
}

TEST(AdvisoryEngine, ASearchOnItsThreadReplacesTheAdvisoryWhenItFinishes) {
  const EngineSettings settings = threaded();
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  const EngineOutput first = samples_only(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 1U);
  EXPECT_EQ(first.advisories[0].basis, Basis::kPending);
  EXPECT_EQ(first.advisories[0].unverified, Unverified::kSearching);
  EXPECT_EQ(engine.unverified_conflicts(), 0U);  // a search under way is not counted
  engine.wait_for_searches();
  const EngineOutput result = engine.collect_searches();
  ASSERT_EQ(result.advisories.size(), 1U);
  const AdvisoryUpdate& a = result.advisories[0];
  EXPECT_EQ(a.basis, Basis::kSearch);
  EXPECT_EQ(a.unverified, Unverified::kNone);
  EXPECT_TRUE(a.republication);
  ASSERT_FALSE(a.ranked.empty());
  EXPECT_TRUE(a.ranked[0].resolution.verified);
  EXPECT_EQ(a.ranked[0].resolution.text, "encounterA climb to 9500 m");  // a controller's first
  EXPECT_EQ(engine.counters().searches_finished, 1U);
  EXPECT_EQ(engine.counters().search_results_refuted, 0U);
  EXPECT_TRUE(engine.collect_searches().empty());  // taken once
}

// A search started by a sample waits until the advice it came with is published
// (release_searches), so that it does not take a core from that advice's computation and
// publication: held, it does not run.
TEST(AdvisoryEngine, ASearchRunsOnlyOnceItsAdviceIsOut) {
  const EngineSettings settings = threaded();
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  const EngineOutput first = samples_only(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 1U);
  ASSERT_EQ(first.advisories[0].basis, Basis::kPending);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a search takes milliseconds
  EXPECT_TRUE(engine.collect_searches().empty()) << "it ran before it was released";
  EXPECT_EQ(engine.counters().searches_finished, 0U);
  engine.release_searches();
  engine.wait_for_searches();
  EXPECT_EQ(engine.collect_searches().advisories.size(), 1U);
}

// Results taken one at a time (the service's loop, one a batch) come in the order of their
// losses, each at its own call (the conflicts 80 km apart: neither bears on the other).
TEST(AdvisoryEngine, SearchResultsTakenOneAtATimeComeInTheOrderOfTheirLosses) {
  const EngineSettings settings = threaded();
  AdvisoryEngine engine(settings, nullptr);
  Flight flight(two_encounters_apart(80e3));
  const EngineOutput first = samples_only(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 2U);
  std::vector<std::string> results;
  engine.release_searches();
  engine.wait_for_searches();
  for (int call = 0; call < 3; ++call) {
    std::size_t taken = 0;
    for (const AdvisoryUpdate& a : engine.collect_searches(1).advisories) {
      if (!a.republication) continue;
      results.push_back(a.conflict_id);
      ++taken;
    }
    EXPECT_LE(taken, 1U) << "call " << call;
  }
  EXPECT_EQ(results, (std::vector<std::string>{"encounterA~encounterB", "farA~farB"}));
}

TEST(AdvisoryEngine, ASearchResultIsDroppedWhenTheConflictWasAdvisedAgainMeanwhile) {
  const EngineSettings settings = threaded();
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  samples_only(engine, flight, 0.0);
  // Asked again at the re-ask interval, while the first result waits: a second search (its
  // pending advisory the same as the first's, not published again).
  for (double t = 1.0; t <= settings.reask_interval_s + 1.0; t += 1.0)
    samples_only(engine, flight, t);
  ASSERT_EQ(engine.counters().advisories_computed, 2U);
  engine.wait_for_searches();
  const EngineOutput result = engine.collect_searches();
  EXPECT_EQ(result.advisories.size(), 1U);  // the second search's, not the first's
  EXPECT_EQ(engine.counters().searches_finished, 1U);
  // A conflict that ends drops its search.
  for (double t = settings.reask_interval_s + 2.0; t <= 2.0 * settings.reask_interval_s + 2.0;
       t += 1.0)
    samples_only(engine, flight, t);
  ASSERT_EQ(engine.counters().advisories_computed, 3U);
  engine.on_track_ended("encounterA");
  engine.wait_for_searches();
  for (const AdvisoryUpdate& a : engine.collect_searches().advisories) EXPECT_TRUE(a.ended);
}

// A clearance is in its aircraft's prediction at once, not at its next sample: the conflict it
// answers resolves in the clearance's own output (before, the conflicts around were advised
// again from the prediction without it, "no further instruction" an instant before the end).
TEST(AdvisoryEngine, AClearanceIsPredictedAtOnce) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  const EngineOutput first = feed(engine, flight, 0.0);
  ASSERT_EQ(first.advisories.size(), 1U);
  const PublishedResolution cleared = first.advisories[0].ranked.at(0);
  ASSERT_TRUE(cleared.resolution.verified);
  const std::uint64_t predictions = engine.counters().predictions;
  // Issued after the plan the service holds (which therefore does not hold it yet).
  const EngineOutput out = engine.on_clearance(
      clearance_of(cleared, "encounterA~encounterB", flight.now_ns() + kSecond / 2));
  EXPECT_EQ(engine.counters().predictions, predictions + 1);
  const auto resolving =
      std::find_if(out.conflicts.begin(), out.conflicts.end(),
                   [](const icd::Conflict& c) { return c.state == ConflictState::kResolving; });
  EXPECT_NE(resolving, out.conflicts.end()) << "the conflict resolves with the clearance";
}

// A conflict waits for the aircraft near it to settle too: the head-on pair reports from 0 s,
// the neighbour 300 m above A's route from 1 s (its sample first). At 1 s the pair has settled
// but the neighbour has not: nothing is advised; at 2 s the advice is clear of the neighbour.
TEST(AdvisoryEngine, AConflictWaitsForTheAircraftNearItToSettle) {
  AdvisoryEngine engine(settling(), nullptr);
  Flight flight(encounter_with_neighbour(NeighbourOrder::kLast));
  const std::size_t neighbour = flight.size() - 1;
  flight.fly_to(0.0);
  for (std::size_t i = 0; i < neighbour; ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    EXPECT_TRUE(engine.on_track(flight.sample(i), flight.now_ns()).advisories.empty());
  }
  flight.fly_to(1.0);
  for (const std::size_t i : {neighbour, std::size_t{0}, std::size_t{1}}) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    EXPECT_TRUE(engine.on_track(flight.sample(i), flight.now_ns()).advisories.empty())
        << "advised before NBR0 settled";
  }
  expect_advised_clear_of_the_neighbour(feed(engine, flight, 2.0));
  EXPECT_EQ(engine.counters().newcomers_reverified, 0U);
}

// A and B head on at 9200 m; P flies A's route 600 m above it, R 300 m above P (P cannot
// climb), and Q flies B's route at P's level, 20 km nearer: P~Q's loss comes before A~B's. A
// climb for A~B and a descent for P~Q each verify alone, not together.
simulator::Scenario stacked_encounters() {
  simulator::Scenario s = simulator::make_encounter({});
  const simulator::AircraftInit a = s.aircraft.at(0), b = s.aircraft.at(1);
  simulator::AircraftInit p = a, r = a, q = b;
  p.callsign = "encounterP";
  p.alt_m = p.cleared_alt_m = a.alt_m + 600.0;
  r.callsign = "encounterR";
  r.alt_m = r.cleared_alt_m = a.alt_m + 900.0;
  q.callsign = "encounterQ";
  q.alt_m = q.cleared_alt_m = p.alt_m;
  q.position = simulator::destination(q.position, q.heading_deg, 20e3);
  s.aircraft.insert(s.aircraft.end(), {p, r, q});
  return s;
}

// Searched on the thread, a later conflict's result is published after an earlier conflict's
// near it, never before: published first, it was verified without the earlier one's
// instruction and replaced a moment later, when that came (the first seconds of a held-out
// scenario, g1001_000191: "climb to 7500 m" published, then "climb to 7800 m" 1 s later). A~B
// is searched first; Q's sample then brings P~Q, with the earlier loss. Every verified first
// resolution published stays first, and the two hold together.
TEST(AdvisoryEngine, ALaterConflictsSearchResultWaitsForAnEarlierOnesNearIt) {
  const EngineSettings settings = threaded();
  AdvisoryEngine engine(settings, nullptr);
  Flight flight(stacked_encounters());
  const std::size_t q = flight.size() - 1;
  std::vector<AdvisoryUpdate> published;
  const auto keep = [&published](const EngineOutput& out) {
    published.insert(published.end(), out.advisories.begin(), out.advisories.end());
  };
  flight.fly_to(0.0);
  for (std::size_t i = 0; i < q; ++i) {
    EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
    keep(engine.on_track(flight.sample(i), flight.now_ns()));
  }
  ASSERT_EQ(engine.advisories().count("encounterA~encounterB"), 1U);
  engine.wait_for_searches();  // A~B's result is in, not yet taken
  EXPECT_FALSE(engine.on_flight_plan(flight.plan(q)));
  keep(engine.on_track(flight.sample(q), flight.now_ns()));
  ASSERT_EQ(engine.advisories().count("encounterP~encounterQ"), 1U);
  keep(engine.collect_searches());  // P~Q's search is under way, or done
  for (double t = 1.0; t <= 20.0; t += 1.0) {
    keep(samples_only(engine, flight, t));
    engine.wait_for_searches();
    keep(engine.collect_searches());
  }
  ASSERT_LT(engine.advisories().at("encounterP~encounterQ").los_t_s,
            engine.advisories().at("encounterA~encounterB").los_t_s);
  std::map<std::string, std::string> first_verified;
  for (const AdvisoryUpdate& a : published) {
    if (a.ranked.empty() || !a.ranked.front().resolution.verified) {
      EXPECT_EQ(first_verified.count(a.conflict_id), 0U) << a.conflict_id << " withdrawn";
      continue;
    }
    const auto [known, inserted] =
        first_verified.emplace(a.conflict_id, a.ranked.front().resolution.text);
    EXPECT_EQ(known->second, a.ranked.front().resolution.text) << a.conflict_id << " replaced";
  }
  ASSERT_EQ(first_verified.size(), 2U) << "both verified";
  // Together: P's descent takes it to 9500 m, right above A, and A~B is verified with it in
  // place (P was not near A by its prediction, 600 m above, and A~B was not checked again).
  if (first_verified.at("encounterP~encounterQ") == "encounterP descend to 9500 m") {
    EXPECT_NE(first_verified.at("encounterA~encounterB"), "encounterA climb to 9500 m");
  }
}

// The three converging (a cluster, searched) and a head-on pair 25 km east whose loss comes 8 s
// after theirs: the network verifies the later pair's descent at once, but published while the
// cluster was searched, it was verified without the cluster's instructions, and replaced when
// they came (g2001_000062: an offset published, withdrawn a moment later for the other side's).
// It is published as not verified until the cluster's advice is out, then verified, and stays,
// with its own trigger.
TEST(AdvisoryEngine, ALaterConflictsFirstAdviceWaitsForAnEarlierSearchNearIt) {
  simulator::Scenario s = test::three_converging();
  simulator::EncounterSpec spec;
  spec.id = "later";
  spec.centre = simulator::destination(spec.centre, 90.0, 25e3);
  spec.t_centre_s = 335.0;
  for (const simulator::AircraftInit& a : simulator::make_encounter(spec).aircraft)
    s.aircraft.push_back(a);
  AdvisoryEngine engine(threaded(), &shipped_policy());
  Flight flight(s);
  const std::string later = "laterA~laterB";
  std::set<std::string> verified;  // conflicts with a verified first resolution published
  std::optional<std::string> first_verified;
  for (double t = 0.0; t <= 10.0; t += 1.0) {
    EngineOutput out = feed(engine, flight, t);
    engine.wait_for_searches();
    out.append(engine.collect_searches());
    for (const AdvisoryUpdate& a : out.advisories) {
      const bool v = !a.ranked.empty() && a.ranked.front().resolution.verified;
      if (a.conflict_id != later) {
        if (v) verified.insert(a.conflict_id);
        continue;
      }
      ASSERT_FALSE(a.ended);
      // Advised again when the cluster's search result came, it keeps its own trigger: the
      // cluster's (an older sample) made it read as that sample's first advice, late.
      EXPECT_TRUE(a.trigger.track_id == "laterA" || a.trigger.track_id == "laterB")
          << a.trigger.track_id << " at " << t << " s";
      if (!v) {
        EXPECT_FALSE(first_verified) << "withdrawn at " << t << " s";
        continue;
      }
      if (!first_verified) {
        EXPECT_EQ(verified.size(), 3U) << "verified before the cluster's advice was out";
        first_verified = a.ranked.front().resolution.text;
      }
      EXPECT_EQ(a.ranked.front().resolution.text, *first_verified) << "replaced at " << t << " s";
    }
  }
  ASSERT_LT(engine.advisories().at("encounterA~encounterB").los_t_s,
            engine.advisories().at(later).los_t_s);
  EXPECT_TRUE(first_verified) << "never verified";
  EXPECT_GE(engine.counters().advice_held_for_earlier, 1U);
}

// "crossA~crossB": a pair head on at alt_m, crossA flying west, meeting 7 km east of the default
// encounter's meeting point 30 s before it (t = 300 s).
simulator::EncounterSpec cross_pair(double alt_m) {
  simulator::EncounterSpec cross;
  cross.id = "cross";
  cross.track_a_deg = 270.0;
  cross.alt_a_m = cross.alt_b_m = cross.cleared_a_m = cross.cleared_b_m = alt_m;
  cross.centre = simulator::destination(cross.centre, 90.0, 7e3);
  cross.t_centre_s = 300.0;
  return cross;
}

// The head-on pair at 9200 m, and 7 km east a pair head on at 9800 m whose loss comes 30 s
// earlier, first reported half a second later (g2001_000035, g3001_000054: at a picture's first
// second the later pair was advised a climb while the earlier one's aircraft were settling; 0.5
// to 0.8 s later the earlier one was advised a descent into that level and the climb was
// replaced). 600 m apart, neither pair is near the other by its prediction, but within a
// command's reach: the later pair's first advice waits for the earlier's, then is verified.
TEST(AdvisoryEngine, ALaterConflictsFirstAdviceWaitsForAnEarlierOneSettling) {
  simulator::Scenario s = simulator::make_encounter({});
  for (const simulator::AircraftInit& a : simulator::make_encounter(cross_pair(9800.0)).aircraft)
    s.aircraft.push_back(a);
  AdvisoryEngine engine(settling(), &shipped_policy());
  Flight flight(s);
  const std::string later = "encounterA~encounterB", earlier = "crossA~crossB";
  std::vector<AdvisoryUpdate> published;
  bool earlier_detected_first = false;
  for (double t = 0.0; t <= 6.0; t += 0.5) {
    flight.fly_to(t);
    EngineOutput out;
    for (std::size_t i = 0; i < flight.size(); ++i) {
      if (i >= 2 && t < 0.5) continue;  // the cross pair is first reported at 0.5 s
      EXPECT_FALSE(engine.on_flight_plan(flight.plan(i)));
      out.append(engine.on_track(flight.sample(i), flight.now_ns()));
    }
    out.append(engine.tick(flight.now_ns()));
    for (const icd::Conflict& c : out.conflicts)
      if (c.conflict_id == earlier && published.empty()) earlier_detected_first = true;
    published.insert(published.end(), out.advisories.begin(), out.advisories.end());
  }
  ASSERT_TRUE(earlier_detected_first) << "the earlier conflict was known before any advice";
  ASSERT_LT(engine.advisories().at(earlier).los_t_s, engine.advisories().at(later).los_t_s);
  bool earlier_advised = false;
  std::optional<std::string> first_verified;
  for (const AdvisoryUpdate& a : published) {
    if (a.conflict_id == earlier) earlier_advised = true;
    if (a.conflict_id != later) continue;
    const bool v = !a.ranked.empty() && a.ranked.front().resolution.verified;
    if (!v) {
      EXPECT_FALSE(first_verified) << "withdrawn";
      continue;
    }
    EXPECT_TRUE(earlier_advised) << "verified before the earlier conflict was advised";
    if (!first_verified) first_verified = a.ranked.front().resolution.text;
    EXPECT_EQ(a.ranked.front().resolution.text, *first_verified) << "replaced";
  }
  EXPECT_TRUE(first_verified) << "never verified";
  EXPECT_GE(engine.counters().advice_held_for_earlier, 1U);
}

// Two aircraft head on at 9500 m, 7 km east of the head-on pair at 9200 m, 30 s earlier: the one
// flying west crosses A~B's meeting point at 9500 m. Its conflict comes first and is advised
// first: "crossA climb to 9800 m". A~B's climb to 9500 m is safe only if that is flown; the
// conflict may end before it is cleared (resolved by another's clearance, or here its other
// aircraft gone), and a resolution verified only with the instruction in place was withdrawn then
// (g1001_000093 on a loaded machine). A~B is verified with crossA flying it or not.
TEST(AdvisoryEngine, ALaterResolutionHoldsWhetherOrNotAnEarlierInstructionIsFlown) {
  simulator::Scenario s = simulator::make_encounter(cross_pair(9500.0));
  for (const simulator::AircraftInit& a : simulator::make_encounter({}).aircraft)
    s.aircraft.push_back(a);
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(s);
  feed(engine, flight, 0.0);
  const AdvisoryUpdate& earlier = engine.advisories().at("crossA~crossB");
  ASSERT_FALSE(earlier.ranked.empty());
  ASSERT_TRUE(earlier.ranked.front().resolution.verified);
  ASSERT_EQ(earlier.ranked.front().resolution.text, "crossA climb to 9800 m");
  const AdvisoryUpdate& later = engine.advisories().at("encounterA~encounterB");
  ASSERT_LT(earlier.los_t_s, later.los_t_s);
  ASSERT_FALSE(later.ranked.empty());
  const Resolution first = later.ranked.front().resolution;
  ASSERT_TRUE(first.verified);
  EXPECT_NE(first.text, "encounterA climb to 9500 m") << "safe only if crossA climbs";

  const EngineOutput gone = engine.on_track_ended("crossB");
  EXPECT_EQ(engine.advisories().count("crossA~crossB"), 0U);
  const AdvisoryUpdate& after = engine.advisories().at("encounterA~encounterB");
  ASSERT_FALSE(after.ranked.empty());
  EXPECT_TRUE(after.ranked.front().resolution.verified);
  EXPECT_EQ(after.ranked.front().resolution.text, first.text) << "withdrawn";
}

// A plan that changes its aircraft's intent is predicted at once, as a clearance is, not at the
// aircraft's next sample (a report period later: 4 to 5 s from a radar): here A's new plan
// climbs it to 9800 m, and the head-on conflict ends when the plan comes.
TEST(AdvisoryEngine, ANewPlanIsPredictedWhenItComes) {
  AdvisoryEngine engine(immediate(), &shipped_policy());
  Flight flight;
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().size(), 1U);
  icd::FlightPlan climbing = flight.plan(0);
  climbing.cleared_alt_m = 9800.0;
  climbing.time_ns += kSecond / 2;
  EXPECT_FALSE(engine.on_flight_plan(climbing));
  const std::uint64_t predictions = engine.counters().predictions;
  const EngineOutput out = engine.predict_new_plans();
  EXPECT_EQ(engine.counters().predictions, predictions + 1);
  ASSERT_EQ(out.conflicts.size(), 1U);
  EXPECT_EQ(out.conflicts[0].state, ConflictState::kEnded);
  EXPECT_TRUE(engine.book().conflicts().empty());
  EXPECT_TRUE(engine.predict_new_plans().empty()) << "predicted once";
  // A plan that ends brings no manoeuvre: its aircraft is predicted at its next sample, not
  // by straight line the instant before its track ends too (a scenario's end showed conflicts
  // that were never there, advised "no flight plan" and ended at once).
  engine.on_flight_plan_ended(flight.plan(1).callsign);
  EXPECT_TRUE(engine.predict_new_plans().empty());
  EXPECT_EQ(engine.counters().predictions, predictions + 1);
}

// P flies east and A north, to cross at X (30N 114E) 400 s from now at 9200 m; each first meets
// an aircraft head on (R, B) at 9200 m, and is cleared 600 m away from it: P up, A down. Past
// those conflicts each may resume, but not both: back at 9200 m they meet at X. B starts 100 m
// further out than R, so A~B's loss comes just after P~R's, and A~B's resume is advised first.
simulator::Scenario two_resumes_into_one_level() {
  const simulator::LatLon x{30.0, 114.0};
  const auto aircraft = [](const char* callsign, simulator::LatLon at, double heading_deg) {
    simulator::AircraftInit a;
    a.callsign = callsign;
    a.type = "A320";
    a.position = at;
    a.alt_m = a.cleared_alt_m = 9200.0;
    a.tas_mps = 230.0;
    a.heading_deg = heading_deg;
    a.route = {{"FROM", simulator::destination(at, heading_deg + 180.0, 50e3)},
               {"TO", simulator::destination(at, heading_deg, 400e3)}};
    return a;
  };
  const simulator::LatLon p = simulator::destination(x, 270.0, 92e3);
  const simulator::LatLon q = simulator::destination(x, 180.0, 92e3);
  simulator::Scenario s;
  s.aircraft = {
      aircraft("A1", q, 0.0), aircraft("B1", simulator::destination(q, 0.0, 79.1e3), 180.0),
      aircraft("P1", p, 90.0), aircraft("R1", simulator::destination(p, 90.0, 79e3), 270.0)};
  return s;
}

// Two resumes, each verified with the other aircraft still at its cleared level, are not both
// verified (cleared together, two resumes flew both aircraft back to one level: blocked set, no
// model, g2001_000034): each is checked against the other instructed aircraft as it will fly,
// though 600 m from either's prediction now. The one published first stays: the earlier
// conflict's resume waits for the later one's, as for any resolution advised (verified without
// it, it replaced the later one's a moment after it was published: held-out, no model,
// g1001_000043).
TEST(AdvisoryEngine, TwoResumesIntoOneLevelAreNotBothVerified) {
  AdvisoryEngine engine(immediate(), nullptr);
  Flight flight(two_resumes_into_one_level());
  feed(engine, flight, 0.0);
  ASSERT_EQ(engine.book().conflicts().count("P1~R1"), 1U);
  ASSERT_EQ(engine.book().conflicts().count("A1~B1"), 1U);
  ASSERT_LT(engine.book().conflicts().at("P1~R1").detected.loss.los_t_s,
            engine.book().conflicts().at("A1~B1").detected.loss.los_t_s);
  const auto clear = [&](const char* callsign, simulator::CommandKind kind, double change,
                         const char* conflict_id) {
    flight.obey(callsign, {kind, change});
    engine.on_clearance(
        clearance(callsign, callsign, kind, change, conflict_id, 9200.0 + change, flight.now_ns()));
  };
  clear("P1", simulator::CommandKind::kClimb, 600.0, "P1~R1");
  clear("A1", simulator::CommandKind::kDescend, -600.0, "A1~B1");
  const auto resume_verified = [&engine](const std::string& id) {
    const auto a = engine.advisories().find(id);
    return a != engine.advisories().end() && a->second.basis == Basis::kResume &&
           !a->second.ranked.empty() && a->second.ranked.front().resolution.verified;
  };
  bool one = false;
  std::set<std::string> resume_published;  // a verified resume, by conflict
  for (int t = 1; t <= 240; ++t) {
    for (const AdvisoryUpdate& u : feed(engine, flight, t).advisories) {
      const bool verified_resume =
          u.basis == Basis::kResume && !u.ranked.empty() && u.ranked.front().resolution.verified;
      if (verified_resume) resume_published.insert(u.conflict_id);
      EXPECT_TRUE(u.ended || verified_resume || resume_published.count(u.conflict_id) == 0)
          << u.conflict_id << "'s verified resume withdrawn at " << t << " s";
    }
    const bool p = resume_verified("P1~R1"), q = resume_verified("A1~B1");
    EXPECT_FALSE(p && q) << "both resumes verified at " << t << " s";
    one = one || p || q;
  }
  EXPECT_TRUE(one) << "a resume was verified";
}

// A's altitude predicted `after_s` after a 600 m climb clearance issued at 0.5 s, with the
// pilot's reaction `reaction_s` (the service's clock starts at the first sample, 0 s).
double climb_predicted(double reaction_s, double after_s) {
  EngineSettings settings = immediate();
  settings.pilot_reaction_s = reaction_s;
  AdvisoryEngine engine(settings, nullptr);
  Flight flight;
  feed(engine, flight, 0.0);
  engine.on_clearance(clearance("encounterA", "encounterA", simulator::CommandKind::kClimb, 600.0,
                                "", 9800.0, flight.now_ns() + kSecond / 2));
  const simulator::Trajectory* p = engine.monitor().prediction_of("encounterA");
  EXPECT_NE(p, nullptr);
  if (p == nullptr) return 0.0;
  const auto k = static_cast<std::size_t>(std::lround((0.5 + after_s - p->t0_s) / p->dt_s));
  return p->samples.at(k).alt_m;
}

// A clearance is predicted flown a pilot's reaction after it was issued, until the plan shows it
// (applied at once, an offset was predicted 1.1 km ahead of its flight at 60 s, p95 of the
// held-out set's offsets and resumes): level through the reaction, then climbing.
TEST(AdvisoryEngine, AClearanceIsPredictedFlownAPilotsReactionAfterIt) {
  EXPECT_NEAR(climb_predicted(10.0, 9.5), 9200.0, 1.0) << "level until the pilot acts";
  EXPECT_GT(climb_predicted(10.0, 39.5), 9200.0 + 50.0) << "then climbing";
  EXPECT_GT(climb_predicted(0.0, 9.5), 9200.0 + 30.0) << "at once without a reaction";
  EXPECT_LT(climb_predicted(10.0, 39.5), climb_predicted(0.0, 39.5) - 30.0);
}

// The head-on encounter at 9200 m, and ALONG flying the route of the pair's `member` (0: A,
// 1: B) `right_m` to its right, `above_m` above (or below): separated from the pair, but, if
// right_m is under the minimum, not from that member changing level by 300 m towards it. (310 m
// away, so that only the what-if of that level change comes near it.) `first`: ALONG's samples
// come before the pair's, or else after them.
simulator::Scenario head_on_with_one_alongside(std::size_t member, double right_m, double above_m,
                                               bool first) {
  simulator::Scenario s = simulator::make_encounter({});
  simulator::AircraftInit n = s.aircraft.at(member);
  n.callsign = "ALONG";
  const double right_deg = std::fmod(n.heading_deg + 90.0, 360.0);
  n.position = simulator::destination(n.position, right_deg, right_m);
  for (simulator::Waypoint& w : n.route)
    w.position = simulator::destination(w.position, right_deg, right_m);
  n.alt_m = n.cleared_alt_m = n.alt_m + above_m;
  s.aircraft.insert(first ? s.aircraft.begin() : s.aircraft.end(), n);
  return s;
}

// The first resolution advised for the pair after the first second of `s`.
Resolution first_advised(const EngineSettings& settings, const policy::Policy* policy,
                         const simulator::Scenario& s) {
  AdvisoryEngine engine(settings, policy);
  Flight flight(s);
  feed(engine, flight, 0.0);
  EXPECT_EQ(engine.book().conflicts().size(), 1U);  // ALONG is in conflict with no one
  const auto advisory = engine.advisories().find("encounterA~encounterB");
  EXPECT_NE(advisory, engine.advisories().end());
  if (advisory == engine.advisories().end() || advisory->second.ranked.empty()) return {};
  return advisory->second.ranked.front().resolution;
}

bool is(const Resolution& r, policy::PairMember member, simulator::CommandKind kind,
        double change) {
  return r.member == member && r.command.kind == kind && r.command.change == change;
}

// A resolution is verified only if it keeps the buffer beyond the horizontal minimum (detection
// stays at the minimum). The first choice, the search's A up 300 m or the network's B down
// 300 m, would pass ALONG 10.25 km away: with a 500 m buffer it is not advised, with none it is.
TEST(AdvisoryEngine, AResolutionKeepsTheBufferBeyondTheMinimum) {
  struct Case {
    const policy::Policy* policy;
    std::size_t member;
    simulator::CommandKind kind;
    double change_m;
  };
  const std::array<Case, 2> cases{
      Case{nullptr, 0, simulator::CommandKind::kClimb, 300.0},
      Case{&shipped_policy(), 1, simulator::CommandKind::kDescend, -300.0}};
  for (const Case& c : cases) {
    for (const double buffer_m : {0.0, 500.0}) {
      AdvisorConfig config;
      config.separation_buffer_h_m = buffer_m;
      EngineSettings settings = EngineSettings::from(config);
      settings.settle_s = 0.0;
      settings.search_on_thread = false;
      EXPECT_DOUBLE_EQ(settings.monitor.minima.horizontal_m, 10000.0);
      const Resolution r =
          first_advised(settings, c.policy,
                        head_on_with_one_alongside(
                            c.member, 10250.0, c.change_m + std::copysign(10.0, c.change_m), true));
      EXPECT_TRUE(r.verified);
      const policy::PairMember m = c.member == 0 ? policy::PairMember::kA : policy::PairMember::kB;
      EXPECT_EQ(is(r, m, c.kind, c.change_m), buffer_m == 0.0)
          << "buffer " << buffer_m << " m, " << (c.policy != nullptr ? "the network" : "search");
    }
  }
}

// An aircraft first seen after a conflict was advised has the advice verified again if it
// flies within a command's reach of the pair: A up 300 m, advised before ALONG was known, would
// pass it 9.9 km away.
TEST(AdvisoryEngine, AnAircraftNewBesideAResolutionsPathHasItVerifiedAgain) {
  const auto a_up_300 = [](const Resolution& r) {
    return is(r, policy::PairMember::kA, simulator::CommandKind::kClimb, 300.0);
  };
  EXPECT_TRUE(a_up_300(first_advised(immediate(), nullptr, simulator::make_encounter({}))));
  const Resolution r =
      first_advised(immediate(), nullptr, head_on_with_one_alongside(0, 9900.0, 310.0, false));
  EXPECT_TRUE(r.verified);
  EXPECT_FALSE(a_up_300(r));
}

}  // namespace
}  // namespace atc::service
