// Time-shifted conflicts: the planner makes crossings at the drawn closest approach on the ground
// truth's own grid, the same for a seed and another for another, never at two levels or between
// near-parallel tracks; the copies go into a recording whole, under reserved ids, with their
// `shifted` table; the evaluation leaves them out of the real figures and counts a detected, a
// late and a missed copy; on the Swiss day, 200 copies.
#include "atc/shadow/time_shift.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "atc/recording/recording_edit.hpp"
#include "atc/recording/recording_error.hpp"
#include "atc/recording/recording_writer.hpp"
#include "atc/shadow/report_files.hpp"
#include "atc/shadow/shadow_report.hpp"
#include "atc/simulator/geodesy.hpp"
#include "atc/surveillance/opensky_file.hpp"
#include "flown_tracks.hpp"

namespace atc::shadow {
namespace {

constexpr std::int64_t kS = 1'000'000'000;
constexpr std::int64_t kT0 = 1'533'099'600 * kS;  // 2018-08-01T05:00:00Z
constexpr std::int64_t kLag = kS / 10;            // the recorder hears a sample 0.1 s late
constexpr double kLevelM = 11'000.0;
constexpr double kSpeedMps = 220.0;
constexpr double kQuantumM = 7.62;

/// A flight on a geodesic at 220 m/s, sampled every 10 s for an hour from t0_s.
struct Flight {
  std::string id;
  simulator::LatLon start;
  double course_deg = 0.0;
  double t0_s = 0.0;
  double alt_m = kLevelM;
};

FlownTrack flown(const Flight& f) {
  return test::flown(
      f.id, f.t0_s, f.t0_s + 3600.0, 10.0,
      [&](double t) {
        return simulator::destination(f.start, f.course_deg, kSpeedMps * (t - f.t0_s));
      },
      [&](double) { return f.alt_m; }, kQuantumM);
}

// Eastbound flights E0.. from 2.5 E, 0.3 degrees of latitude apart, from t = 0; northbound N0..
// from 43 N, 0.4 degrees of longitude apart, from t = 1800 s: the paths cross at right angles
// 1700-2400 s into each flight, the real pairs there 1400 s or more apart in time.
Flight east(int i) { return {"E" + std::to_string(i), {46.8 + 0.3 * i, 2.5}, 90.0, 0.0}; }
Flight north(int j) { return {"N" + std::to_string(j), {43.0, 7.5 + 0.4 * j}, 0.0, 1800.0}; }

RecordedTraffic traffic_of(const std::vector<Flight>& flights) {
  RecordedTraffic t;
  t.epoch_ns = kT0;
  for (const Flight& f : flights) t.tracks.push_back(flown(f));
  std::sort(t.tracks.begin(), t.tracks.end(),
            [](const FlownTrack& a, const FlownTrack& b) { return a.id < b.id; });
  return t;
}

const FlownTrack& track_of(const RecordedTraffic& t, const std::string& id) {
  return t.tracks[track_index(t, id).value()];
}

/// The copy as the evaluation will see it: the original's samples moved by the shift as written.
FlownTrack shifted(const FlownTrack& original, const ShiftedCopy& c) {
  FlownTrack copy = original;
  copy.id = c.copy_id;
  for (FlownSample& s : copy.samples) s.t_s += static_cast<double>(c.shift_ns) * 1e-9;
  return copy;
}

double seconds(std::int64_t ns) { return static_cast<double>(ns - kT0) * 1e-9; }

TEST(TimeShift, ReservedIdsAndCallSignsFitTheIdlBounds) {
  EXPECT_EQ(shifted_track_id(7, "4CA7A8"), "shift0007/4CA7A8");
  EXPECT_EQ(shifted_track_id(9999, "nonicao/4CA7A8"), "shift9999/nonicao/4CA7A8");
  EXPECT_EQ(shifted_track_id(9999, "nonicao/4CA7A8").size(), 24U) << "string<24> track_id";
  const std::string longest(24, 'X');
  EXPECT_EQ(shifted_track_id(12, longest), "shift0012/" + longest.substr(0, 14));
  EXPECT_NE(shifted_track_id(1, longest), shifted_track_id(2, longest)) << "the number tells";
  EXPECT_EQ(shifted_callsign(7), "SHFT0007");
  EXPECT_EQ(shifted_callsign(9999).size(), 8U) << "string<8> callsign";
}

TEST(TimeShift, PlansACrossingAtTheDrawnClosestApproach) {
  const RecordedTraffic traffic = traffic_of({east(0), north(0)});
  const simulator::SeparationMinima minima;
  // Half a second of the met flight's travel: how near a 1 s grid lets a target under it come.
  const double grid_reach_m = 0.5 * kSpeedMps + 1.0;
  std::vector<std::uint64_t> seeds{191};  // its target, 4.8 m, is under the grid's reach
  for (std::uint64_t seed = 1; seed <= 20; ++seed) seeds.push_back(seed);
  for (const std::uint64_t seed : seeds) {
    TimeShiftSettings settings;
    settings.copies = 1;
    settings.seed = seed;
    const std::vector<ShiftedCopy> plan = plan_time_shift(traffic, settings);
    ASSERT_EQ(plan.size(), 1U) << "seed " << seed;
    const ShiftedCopy& c = plan.front();
    SCOPED_TRACE(c.copy_id + " meets " + c.met_id + ", seed " + std::to_string(seed));
    EXPECT_EQ(c.copy_id, shifted_track_id(1, c.original_id));
    EXPECT_EQ(c.callsign, shifted_callsign(1));
    EXPECT_NE(c.original_id, c.met_id);
    EXPECT_EQ(c.seed, seed);
    EXPECT_GE(c.target_cpa_m, 0.0);
    EXPECT_LT(c.target_cpa_m, 0.5 * minima.horizontal_m);
    if (seed == 191) {
      ASSERT_LT(c.target_cpa_m, 10.0);
    }
    EXPECT_NEAR(c.cpa_m, c.target_cpa_m, c.target_cpa_m > grid_reach_m ? 1.0 : grid_reach_m);
    EXPECT_NEAR(c.crossing_deg, 90.0, 5.0) << "the eastbound geodesic bends south";
    EXPECT_NEAR(c.level_m, kLevelM, 1e-6);
    // The ground truth of the copy as written and the met flight says what the plan says.
    const FlownTrack copy = shifted(track_of(traffic, c.original_id), c);
    const FlownTrack& met = track_of(traffic, c.met_id);
    const std::vector<Loss> losses = losses_of({copy, met}, minima, 1.0, kMaxGapS);
    ASSERT_EQ(losses.size(), 1U);
    EXPECT_NEAR(losses[0].min_h_m, c.cpa_m, 1e-6);
    EXPECT_NEAR(closest_approach(copy, met, minima).min_h_m.value_or(-1.0), c.cpa_m, 1e-6);
    EXPECT_DOUBLE_EQ(seconds(c.loss_time_ns), losses[0].begin_s);
    EXPECT_DOUBLE_EQ(seconds(c.cpa_time_ns), 0.5 * (losses[0].begin_s + losses[0].end_s));
    // Both seen from 600 s before the loss to 120 s after the closest approach.
    for (const FlownTrack* t : {&copy, &met}) {
      EXPECT_LE(t->samples.front().t_s, losses[0].begin_s - 600.0) << t->id;
      EXPECT_GE(t->samples.back().t_s, seconds(c.cpa_time_ns) + 120.0) << t->id;
    }
    // The whole original is copied (it has no gap).
    const FlownTrack& original = track_of(traffic, c.original_id);
    EXPECT_NEAR(seconds(c.original_from_ns), original.samples.front().t_s, 1.001e-3);
    EXPECT_NEAR(seconds(c.original_to_ns), original.samples.back().t_s, 1.001e-3);
  }
}

TEST(TimeShift, OnlyFlightsLevelAtOneLevelCrossingAndSeenLongEnoughArePaired) {
  TimeShiftSettings settings;
  settings.copies = 5;
  settings.seed = 3;
  const auto none = [&](const RecordedTraffic& t) { return plan_time_shift(t, settings).empty(); };
  Flight above = north(0);
  above.alt_m = kLevelM + 100.0;  // within the vertical minimum: a loss, but not at one level
  EXPECT_TRUE(none(traffic_of({east(0), above}))) << "two levels";
  const Flight shallow{"V", {43.5, 6.0}, 20.0, 1800.0};
  EXPECT_TRUE(none(traffic_of({north(0), shallow})))
      << "20 degrees apart: their paths cross, but as a same-track encounter";
  EXPECT_TRUE(none(traffic_of({east(0), east(1)}))) << "parallel";
  const Flight late{"N9", {46.2, 7.5}, 0.0, 1800.0};  // E0's path 53 km, 240 s, ahead
  EXPECT_TRUE(none(traffic_of({east(0), late}))) << "seen for under 600 s before the crossing";
  RecordedTraffic climbing = traffic_of({east(0), north(0)});
  for (FlownSample& s : climbing.tracks[1].samples) s.alt_m = kLevelM - 600.0 + 0.2 * s.t_s;
  EXPECT_TRUE(none(climbing)) << "N0 climbing all along, through E0's level";
  const std::vector<ShiftedCopy> both = plan_time_shift(traffic_of({east(0), north(0)}), settings);
  ASSERT_EQ(both.size(), 2U) << "level and crossing: each copied once, met once";
  EXPECT_NE(both[0].original_id, both[1].original_id);
}

TEST(TimeShift, TheSameForASeedAnotherForAnotherAndAsManyAsThereAre) {
  std::vector<Flight> flights;
  for (int i = 0; i < 4; ++i) {
    flights.push_back(east(i));
    flights.push_back(north(i));
  }
  flights.push_back({"V", {43.5, 6.0}, 20.0, 1800.0});                // crosses the Es only
  flights.push_back({"Z", {47.0, 2.5}, 90.0, 0.0, kLevelM + 600.0});  // another level
  const RecordedTraffic traffic = traffic_of(flights);
  TimeShiftSettings settings;
  settings.copies = 10;
  settings.seed = 7;
  const std::vector<ShiftedCopy> plan = plan_time_shift(traffic, settings);
  // Every pair has one eastbound flight, and each flight's stretch is copied once and met once:
  // the four Es copied, four of the other five met by them; four of those five copied to meet
  // the four Es.
  ASSERT_EQ(plan.size(), 8U);
  std::map<std::string, int> copied, met;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const ShiftedCopy& c = plan[k];
    EXPECT_EQ(c.copy_id, shifted_track_id(k + 1, c.original_id));
    EXPECT_EQ((c.original_id[0] == 'E') + (c.met_id[0] == 'E'), 1) << c.copy_id << " " << c.met_id;
    EXPECT_NE(c.original_id, "Z");
    EXPECT_NE(c.met_id, "Z");
    EXPECT_GE(c.crossing_deg, 45.0);
    EXPECT_LE(c.crossing_deg, 135.0);
    ++copied[c.original_id];
    ++met[c.met_id];
  }
  for (const std::map<std::string, int>& uses : {copied, met})
    for (const auto& [id, n] : uses) EXPECT_EQ(n, 1) << id;
  const std::vector<ShiftedCopy> again = plan_time_shift(traffic, settings);
  ASSERT_EQ(again.size(), plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k) {
    EXPECT_EQ(again[k].copy_id, plan[k].copy_id);
    EXPECT_EQ(again[k].met_id, plan[k].met_id);
    EXPECT_EQ(again[k].shift_ns, plan[k].shift_ns);
    EXPECT_EQ(again[k].target_cpa_m, plan[k].target_cpa_m);
  }
  settings.seed = 8;
  const std::vector<ShiftedCopy> other = plan_time_shift(traffic, settings);
  ASSERT_FALSE(other.empty());
  EXPECT_NE(other.front().target_cpa_m, plan.front().target_cpa_m);
  settings.copies = 0;
  EXPECT_TRUE(plan_time_shift(traffic, settings).empty());
}

// A recording of `flights` with every field of a track filled, a dispose after each last sample.
void record(recording::RecordingWriter& w, const std::vector<Flight>& flights) {
  std::uint32_t address = 0x4CA7A0;
  for (const Flight& f : flights) {
    const FlownTrack t = flown(f);
    for (std::size_t i = 0; i < t.samples.size(); ++i) {
      icd::Track s;
      s.track_id = t.id;
      s.callsign = "EZY" + t.id;
      s.icao24 = address;
      s.aircraft_type = "A320";
      s.time_ns = kT0 + static_cast<std::int64_t>(std::llround(t.samples[i].t_s * 1e9));
      s.lat_deg = t.samples[i].position.lat_deg;
      s.lon_deg = t.samples[i].position.lon_deg;
      s.alt_m = t.samples[i].alt_m;
      s.alt_quantum_m = kQuantumM;
      s.gs_mps = kSpeedMps + 0.01 * static_cast<double>(i);
      s.track_deg = f.course_deg;
      s.vs_mps = 0.1;
      s.source = icd::TrackSource::kAdsb;
      w.append(s, s.time_ns + kLag, false);
      if (i + 1 == t.samples.size()) w.append(s, s.time_ns + kLag, true);
    }
    ++address;
  }
}

std::vector<recording::RecordedSample> rows_of(const std::string& path) {
  const recording::RecordingReader reader(path);
  const std::array<const recording::TableSchema*, 1> tables{&recording::table_schema<icd::Track>()};
  recording::RecordingCursor cursor = reader.read(tables, {});
  std::vector<recording::RecordedSample> rows;
  while (std::optional<recording::RecordedSample> row = cursor.next()) rows.push_back(*row);
  return rows;
}

class TimeShiftedRecording : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string stem = std::filesystem::temp_directory_path() /
                             ("atc-time-shift-" + std::to_string(::getpid()) + "-");
    surveillance_ = stem + "surveillance.db";
    recording_ = stem + "recording.db";
    TearDown();
    recording::RecordingWriter w(surveillance_, {"test", "0", "", "{}", {"atm/tracks"}, kT0});
    record(w, {east(0), north(0), east(1), north(1), east(2), north(2)});
    w.commit(kT0 + 6000 * kS);
  }
  void TearDown() override {
    for (const std::string& p : {surveillance_, recording_})
      for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(p + tail);
    std::filesystem::remove_all(recording_ + ".report");
  }
  std::string surveillance_, recording_;
};

TEST_F(TimeShiftedRecording, EachCopyIsItsOriginalsRowsUnderItsReservedIdentityShifted) {
  const std::vector<recording::RecordedSample> before = rows_of(surveillance_);
  TimeShiftSettings settings;
  settings.copies = 3;
  settings.seed = 11;
  const std::vector<ShiftedCopy> plan = add_time_shifted_copies(surveillance_, settings);
  ASSERT_EQ(plan.size(), 3U);
  const std::vector<recording::RecordedSample> after = rows_of(surveillance_);
  std::map<std::string, std::vector<const icd::Track*>> originals;
  std::map<std::string, std::vector<const recording::RecordedSample*>> copies;
  for (const recording::RecordedSample& r : before)
    originals[std::get<icd::Track>(r.message).track_id].push_back(&std::get<icd::Track>(r.message));
  for (const recording::RecordedSample& r : after)
    copies[std::get<icd::Track>(r.message).track_id].push_back(&r);
  EXPECT_EQ(after.size(), before.size() + std::size_t{3} * (361 + 1))
      << "every sample, the dispose";
  for (const ShiftedCopy& c : plan) {
    SCOPED_TRACE(c.copy_id);
    const std::vector<const icd::Track*>& o = originals.at(c.original_id);
    const std::vector<const recording::RecordedSample*>& k = copies.at(c.copy_id);
    ASSERT_EQ(k.size(), o.size());
    for (std::size_t i = 0; i < o.size(); ++i) {
      const auto& t = std::get<icd::Track>(k[i]->message);
      EXPECT_EQ(t.callsign, c.callsign);
      EXPECT_EQ(t.icao24, 0U) << "not the aircraft with the original's address";
      EXPECT_EQ(t.time_ns, o[i]->time_ns + c.shift_ns);
      EXPECT_EQ(k[i]->received_ns, t.time_ns + kLag) << "the original's delay";
      EXPECT_EQ(k[i]->disposed, i + 1 == o.size());
      EXPECT_EQ(t.aircraft_type, o[i]->aircraft_type);
      EXPECT_EQ(t.lat_deg, o[i]->lat_deg);
      EXPECT_EQ(t.lon_deg, o[i]->lon_deg);
      EXPECT_EQ(t.alt_m, o[i]->alt_m);
      EXPECT_EQ(t.alt_quantum_m, o[i]->alt_quantum_m);
      EXPECT_EQ(t.gs_mps, o[i]->gs_mps);
      EXPECT_EQ(t.track_deg, o[i]->track_deg);
      EXPECT_EQ(t.vs_mps, o[i]->vs_mps);
      EXPECT_EQ(t.source, o[i]->source);
    }
  }
  const std::optional<std::vector<ShiftedCopy>> table = read_shifted_copies(surveillance_);
  ASSERT_TRUE(table.has_value());
  ASSERT_EQ(table->size(), plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k) {
    const ShiftedCopy &a = plan[k], &b = (*table)[k];
    EXPECT_EQ(b.copy_id, a.copy_id);
    EXPECT_EQ(b.callsign, a.callsign);
    EXPECT_EQ(b.original_id, a.original_id);
    EXPECT_EQ(b.original_from_ns, a.original_from_ns);
    EXPECT_EQ(b.original_to_ns, a.original_to_ns);
    EXPECT_EQ(b.met_id, a.met_id);
    EXPECT_EQ(b.shift_ns, a.shift_ns);
    EXPECT_EQ(b.target_cpa_m, a.target_cpa_m);
    EXPECT_EQ(b.cpa_m, a.cpa_m);
    EXPECT_EQ(b.loss_time_ns, a.loss_time_ns);
    EXPECT_EQ(b.cpa_time_ns, a.cpa_time_ns);
    EXPECT_EQ(b.level_m, a.level_m);
    EXPECT_EQ(b.crossing_deg, a.crossing_deg);
    EXPECT_EQ(b.seed, a.seed);
  }
  EXPECT_THROW(add_time_shifted_copies(surveillance_, settings), recording::RecordingError)
      << "copies twice";
  EXPECT_EQ(rows_of(surveillance_).size(), after.size()) << "and nothing of the second";
}

TEST_F(TimeShiftedRecording, AnEditNotCommittedLeavesNothingAndATableIsMadeOnce) {
  const recording::ExtraTable table{
      "extra", {{"name", recording::ColumnKind::kText}, {"n", recording::ColumnKind::kInteger}}};
  {
    recording::RecordingEditor edit(surveillance_);
    edit.create_table(table);
    edit.append_row(table, {std::string("a"), std::int64_t{1}});
    EXPECT_EQ(edit.append_track_copy({"E0", {}, 5 * kS, "shift0001/E0", "SHFT0001", 0}), 362U);
  }
  EXPECT_FALSE(recording::read_extra_table(surveillance_, table).has_value());
  EXPECT_FALSE(read_shifted_copies(surveillance_).has_value());
  EXPECT_FALSE(copy_shifted_table(surveillance_, recording_)) << "no table to copy";
  EXPECT_FALSE(std::filesystem::exists(recording_));
  EXPECT_EQ(rows_of(surveillance_).size(), 6U * 362U);
  recording::RecordingEditor edit(surveillance_);
  edit.create_table(table);
  EXPECT_THROW(edit.create_table(table), recording::RecordingError);
  EXPECT_THROW(edit.append_row(table, {std::int64_t{1}, std::string("a")}), std::runtime_error)
      << "a text in an INTEGER column of a STRICT table";
  edit.append_row(table, {std::string("b"), std::int64_t{2}});
  edit.commit();
  const auto rows = recording::read_extra_table(surveillance_, table);
  ASSERT_TRUE(rows.has_value());
  ASSERT_EQ(rows->size(), 1U);
  EXPECT_EQ(std::get<std::string>((*rows)[0][0]), "b");
  EXPECT_THROW(recording::read_extra_table(surveillance_,
                                           {"extra", {{"missing", recording::ColumnKind::kReal}}}),
               recording::RecordingError);
}

// The lead's run: the surveillance recording's tracks, copies and all, replayed into the service
// and recorded again with its conflicts; the shifted table copied over.
TEST_F(TimeShiftedRecording, CopiesAreLeftOutOfTheRealFiguresAndJudgedApart) {
  TimeShiftSettings settings;
  settings.copies = 3;
  settings.seed = 11;
  std::vector<ShiftedCopy> plan = add_time_shifted_copies(surveillance_, settings);
  ASSERT_EQ(plan.size(), 3U);
  {
    recording::RecordingWriter w(recording_, {"test", "0", "", "{}", {}, kT0});
    std::uint64_t real_rows = 0;
    for (const recording::RecordedSample& r : rows_of(surveillance_)) {
      w.append(r.message, r.received_ns, r.disposed);
      if (!std::get<icd::Track>(r.message).track_id.starts_with("shift")) ++real_rows;
    }
    ASSERT_EQ(real_rows, 6U * 362U);
    const auto publish = [&](const std::string& a, const std::string& b, double detected_s,
                             double ended_s) {
      icd::Conflict c;
      c.conflict_id = a < b ? a + "~" + b : b + "~" + a;
      c.track_a = std::min(a, b);
      c.track_b = std::max(a, b);
      c.detected_time_ns = kT0 + static_cast<std::int64_t>(detected_s * 1e9);
      c.los_time_ns = c.detected_time_ns + 200 * kS;
      c.los_end_time_ns = c.los_time_ns + 60 * kS;
      c.state = icd::ConflictState::kPredicted;
      w.append(c, c.detected_time_ns + kLag, false);
      c.state = icd::ConflictState::kEnded;
      w.append(c, kT0 + static_cast<std::int64_t>(ended_s * 1e9) + kLag, true);
      icd::Advisory advice;
      advice.conflict_id = c.conflict_id;
      advice.track_a = c.track_a;
      advice.track_b = c.track_b;
      advice.time_ns = c.detected_time_ns;
      advice.compute_us = 1000;
      w.append(advice, advice.time_ns + kLag, false);
    };
    const auto loss_s = [&](const ShiftedCopy& c) { return seconds(c.loss_time_ns); };
    // The first copy alerted 300 s before its loss, the second 60 s before; the third never. The
    // first also alerted with a flight it was not planned to meet; E0 and E1 alerted, a nuisance.
    publish(plan[0].copy_id, plan[0].met_id, loss_s(plan[0]) - 300.0, loss_s(plan[0]) + 200.0);
    publish(plan[1].copy_id, plan[1].met_id, loss_s(plan[1]) - 60.0, loss_s(plan[1]) + 200.0);
    publish(plan[0].copy_id, plan[0].met_id == "N2" ? "N1" : "N2", 100.0, 110.0);
    publish("E0", "E1", 50.0, 60.0);
    w.commit(kT0 + 9000 * kS);
  }
  ASSERT_TRUE(copy_shifted_table(surveillance_, recording_));
  EXPECT_THROW(copy_shifted_table(surveillance_, recording_), recording::RecordingError);
  const std::optional<std::vector<ShiftedCopy>> table = read_shifted_copies(recording_);
  ASSERT_TRUE(table.has_value());
  ASSERT_EQ(table->size(), 3U);
  EXPECT_EQ((*table)[2].shift_ns, plan[2].shift_ns);

  const recording::RecordingReader reader(recording_);
  const ReportSettings report_settings;
  std::vector<ShiftedCopy> copies = *table;
  ShiftedCopy absent = copies[2];  // a copy the replay lost: its loss cannot have happened
  absent.copy_id = shifted_track_id(4, absent.original_id);
  copies.push_back(absent);
  const ShadowReport r = evaluate(reader, report_settings, copies);
  EXPECT_EQ(r.flights, 6U);
  EXPECT_EQ(r.track_samples, 6U * 361U);
  EXPECT_NEAR(r.flight_hours, 6.0, 1e-9);
  EXPECT_TRUE(r.actual_losses.empty()) << "the copies' losses are not real ones";
  EXPECT_EQ(r.epoch_ns, kT0) << "t = 0 is the first real sample's time";
  ASSERT_EQ(r.alerts.size(), 1U);
  EXPECT_EQ(r.alerts[0].alert.conflict_id, "E0~E1");
  EXPECT_EQ(r.advisories, 1U);
  EXPECT_EQ(r.missed_losses, 0U);
  ASSERT_TRUE(r.shifted.has_value());
  const ShiftedConflicts& s = *r.shifted;
  EXPECT_EQ(s.conflicts, 3U);
  EXPECT_EQ(s.detected, 1U);
  EXPECT_EQ(s.missed, 2U);
  EXPECT_EQ(s.no_loss, 1U);
  EXPECT_EQ(s.other_alerts, 1U);
  ASSERT_EQ(s.copies.size(), 4U);
  EXPECT_EQ(s.copies[0].outcome, ShiftedOutcome::kDetected);
  EXPECT_EQ(s.copies[1].outcome, ShiftedOutcome::kLate);
  EXPECT_EQ(s.copies[2].outcome, ShiftedOutcome::kMissed);
  EXPECT_EQ(s.copies[3].outcome, ShiftedOutcome::kNoLoss);
  EXPECT_NEAR(s.copies[0].lead_s().value_or(0.0), 300.0, 1e-6);
  EXPECT_NEAR(s.copies[1].lead_s().value_or(0.0), 60.0, 1e-6);
  EXPECT_FALSE(s.copies[2].lead_s().has_value());
  EXPECT_NEAR(s.lead_time_s_p50.value_or(0.0), 60.0, 1e-6) << "the lower middle of 60 and 300";
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(s.copies[k].loss->begin_s, seconds(plan[k].loss_time_ns), 1e-6);
    EXPECT_NEAR(s.copies[k].closest_h_m.value_or(-1.0), plan[k].cpa_m, 1e-6);
  }

  write_report_files(recording_ + ".report", r, read_traffic(reader, {}, copy_ids_of(copies)),
                     report_settings, {recording_, "abc", 1.0});
  std::ifstream json_file(recording_ + ".report/report.json");
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_EQ(j.at("shifted_copies"), 4);
  EXPECT_EQ(j.at("shifted_conflicts"), 3);
  EXPECT_EQ(j.at("shifted_detected"), 1);
  EXPECT_EQ(j.at("shifted_missed"), 2);
  EXPECT_EQ(j.at("shifted_no_loss"), 1);
  EXPECT_EQ(j.at("shifted_other_alerts"), 1);
  EXPECT_NEAR(j.at("shifted_lead_time_s_p50").get<double>(), 60.0, 1e-6);
  std::ifstream csv(recording_ + ".report/shifted.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(csv, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5U);
  EXPECT_TRUE(lines[0].starts_with("copy_track_id,original_track_id,met_track_id,"));
  EXPECT_TRUE(lines[1].starts_with(plan[0].copy_id + "," + plan[0].original_id + "," +
                                   plan[0].met_id + ","));
  EXPECT_TRUE(lines[1].ends_with(",300.0,detected"));
  EXPECT_TRUE(lines[2].ends_with(",60.0,late"));
  EXPECT_TRUE(lines[3].ends_with(",,,missed"));
  EXPECT_TRUE(lines[4].ends_with(",,,no_loss"));

  // Without its table the report has no shifted figures at all, and no shifted.csv.
  const ShadowReport plain = evaluate(reader, report_settings);
  EXPECT_FALSE(plain.shifted.has_value());
  write_report_files(recording_ + ".report", plain, read_traffic(reader), report_settings,
                     {recording_, "abc", 1.0});
  EXPECT_FALSE(report_json(plain, report_settings, {}).contains("shifted_conflicts"));
  EXPECT_FALSE(std::filesystem::exists(recording_ + ".report/shifted.csv"));
}

// The OpenSky Switzerland day (../shared/realdata) as the gateway records it: 200 copies asked.
TEST(SwissDayTimeShift, PlansCrossingsOnRealTracksAndLeavesTheRealFiguresAsTheyWere) {
  const std::string day =
      std::string(ATC_SHARED_DIR) + "/realdata/opensky_switzerland_2018/switzerland.json.gz";
  if (!std::filesystem::exists(day)) GTEST_SKIP() << day << " is absent";
  const std::string path = std::filesystem::temp_directory_path() /
                           ("atc-time-shift-swiss-" + std::to_string(::getpid()) + ".db");
  for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(path + tail);
  {
    const surveillance::OpenSkyFile file = surveillance::read_opensky(day, kQuantumM);
    recording::RecordingWriter w(path, {"test", "0", "", "{}", {"atm/tracks"}, kT0});
    for (const icd::Track& t : file.samples) w.append(t, t.time_ns, false);
    w.commit(kT0);
  }
  const ReportSettings report_settings;
  ShadowReport before;
  {
    const recording::RecordingReader reader(path);
    before = evaluate(reader, report_settings);
  }
  TimeShiftSettings settings;
  settings.copies = 200;
  settings.seed = 1;
  const std::vector<ShiftedCopy> plan = add_time_shifted_copies(path, settings);
  EXPECT_EQ(plan.size(), 200U);
  for (const ShiftedCopy& c : plan) {
    EXPECT_NEAR(c.cpa_m, c.target_cpa_m, c.target_cpa_m > 200.0 ? 1.0 : 200.0) << c.copy_id;
    EXPECT_GE(c.crossing_deg, 45.0) << c.copy_id;
    EXPECT_LE(c.crossing_deg, 135.0) << c.copy_id;
  }
  const recording::RecordingReader reader(path);
  const ShadowReport after = evaluate(reader, report_settings, read_shifted_copies(path));
  EXPECT_EQ(after.flights, before.flights);
  EXPECT_EQ(after.track_samples, before.track_samples);
  EXPECT_DOUBLE_EQ(after.flight_hours, before.flight_hours);
  EXPECT_EQ(after.actual_losses.size(), before.actual_losses.size());
  EXPECT_EQ(after.epoch_ns, before.epoch_ns);
  ASSERT_TRUE(after.shifted.has_value());
  EXPECT_EQ(after.shifted->conflicts, plan.size()) << "every planned loss happens";
  EXPECT_EQ(after.shifted->missed, plan.size()) << "no service ran: nothing alerted";
  for (const char* tail : {"", "-wal", "-shm"}) std::filesystem::remove(path + tail);
}

}  // namespace
}  // namespace atc::shadow
