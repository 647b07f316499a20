// Over-long strings and sequences: a non-conforming writer (its strings and sequences unbounded)
// sends values over their IDL bounds; our readers of every topic drop and count them instead of
// delivering them truncated, and atc-advisor reports its input's as too_long in atm/health.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastrtps/utils/md5.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "atc/dds/bound_check.hpp"
#include "atc/dds/reader.hpp"
#include "atm.h"
#include "health_watch.hpp"
#include "raw_probe.hpp"
#include "test_support.hpp"

namespace atc::dds::test {
namespace {

namespace f = eprosima::fastdds::dds;
using eprosima::fastcdr::Cdr;
using namespace std::chrono_literals;

/// 2018-06-01T08:00:00Z: a replay's data time (far behind the wall clock, which is fine).
constexpr std::int64_t kStartNs = 1'527'840'000'000'000'000;
constexpr std::int64_t kSecondNs = 1'000'000'000;
/// Between two writes, so that best-effort samples are not lost in a burst.
constexpr auto kPause = 20ms;

/// One sample as a writer with unbounded strings sends it: its key and its fields, written in
/// IDL order.
struct LooseSample {
  std::string key;
  std::function<void(Cdr&)> fields;
};

/// Type support named as the ICD type of `kTopic`, with the same plain CDR layout but no
/// bounds: what another vendor's writer, or ours registered from an unbounded IDL, would send.
template <Topic kTopic>
class LooseType : public f::TopicDataType {
 public:
  LooseType() {
    setName(std::string(type_name(kTopic)).c_str());
    m_typeSize = kMaxSize;
    m_isGetKeyDefined = true;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
    payload->encapsulation = cdr.endianness() == Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    cdr.serialize_encapsulation();
    static_cast<LooseSample*>(data)->fields(cdr);
    payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* /*payload*/,
                   void* /*data*/) override {
    return false;  // it only writes
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* /*data*/) override {
    return [] { return kMaxSize; };
  }
  void* createData() override { return new LooseSample(); }
  void deleteData(void* data) override { delete static_cast<LooseSample*>(data); }
  // The key hash of an unbounded key: MD5 of the key in big-endian CDR.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle,
              bool /*force_md5*/) override {
    const std::string& key = static_cast<LooseSample*>(data)->key;
    std::vector<char> bytes(key.size() + 8);
    eprosima::fastcdr::FastBuffer buffer(bytes.data(), bytes.size());
    Cdr cdr(buffer, Cdr::BIG_ENDIANNESS);
    cdr << key;
    MD5 md5;
    md5.init();
    md5.update(reinterpret_cast<unsigned char*>(bytes.data()),
               static_cast<unsigned int>(cdr.getSerializedDataLength()));
    md5.finalize();
    for (std::size_t i = 0; i < 16; ++i) {
      handle->value[i] = md5.digest[i];
    }
    return true;
  }

 private:
  static constexpr std::uint32_t kMaxSize = 16384;
};

/// The atm::Track fields, strings unbounded.
struct LooseTrack {
  std::string track_id;
  std::string callsign;
  std::string aircraft_type = "A320";
  std::int64_t time_ns = kStartNs;
  double lat_deg = 30.0;
  double lon_deg = 114.0;
  double alt_m = 9000.0;
  double gs_mps = 230.0;
  double track_deg = 90.0;
};

LooseSample loose(const LooseTrack& t) {
  return {t.track_id, [t](Cdr& cdr) {
            cdr << t.track_id << t.callsign << std::uint32_t{0x780A3B} << t.aircraft_type
                << t.time_ns << t.lat_deg << t.lon_deg << t.alt_m << 7.62 << t.gs_mps << t.track_deg
                << 0.0 << static_cast<std::uint32_t>(atm::SOURCE_ADSB);
          }};
}

/// What a conforming reader must deliver for `t` (its strings within their bounds).
atm::Track expected(const LooseTrack& t) {
  atm::Track x;
  BoundCheck check;
  check.set(x.track_id(), t.track_id, "Track.track_id");
  check.set(x.callsign(), t.callsign, "Track.callsign");
  check.set(x.aircraft_type(), t.aircraft_type, "Track.aircraft_type");
  EXPECT_TRUE(check.ok()) << check.message();
  x.icao24(0x780A3B);
  x.time_ns(t.time_ns);
  x.lat_deg(t.lat_deg);
  x.lon_deg(t.lon_deg);
  x.alt_m(t.alt_m);
  x.alt_quantum_m(7.62);
  x.gs_mps(t.gs_mps);
  x.track_deg(t.track_deg);
  x.vs_mps(0.0);
  x.source(atm::SOURCE_ADSB);
  return x;
}

/// A flight plan whose waypoints are named `names` (strings unbounded, no sequence bound).
LooseSample loose_plan(const std::string& callsign, const std::vector<std::string>& names) {
  return {callsign, [callsign, names](Cdr& cdr) {
            cdr << callsign << std::string("B738") << static_cast<std::uint32_t>(names.size());
            for (std::size_t i = 0; i < names.size(); ++i) {
              cdr << names[i] << 30.0 + 0.01 * static_cast<double>(i) << 114.0;
            }
            cdr << std::uint16_t{1} << 9800.0 << 0.0 << 0.0 << kStartNs;
          }};
}

/// `n` waypoint names of exactly 8 characters (the bound).
std::vector<std::string> waypoint_names(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string number = std::to_string(i);
    names.push_back("WPT" + std::string(5 - number.size(), '0') + number);
  }
  return names;
}

LooseSample loose_clearance(const std::string& callsign, const std::string& conflict_id,
                            const std::string& issued_by) {
  return {callsign, [callsign, conflict_id, issued_by](Cdr& cdr) {
            cdr << callsign << callsign << static_cast<std::uint32_t>(atm::CMD_CLIMB) << 600.0
                << 9800.0 << std::string() << std::uint16_t{0} << kStartNs << conflict_id
                << issued_by;
          }};
}

/// A reliable, transient-local writer (the QoS of atm/flight_plans and atm/clearances).
f::DataWriter* reliable_writer(f::Topic* topic) {
  f::Publisher* publisher = topic->get_participant()->create_publisher(f::PUBLISHER_QOS_DEFAULT);
  f::DataWriterQos qos = publisher->get_default_datawriter_qos();
  qos.reliability().kind = f::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = f::TRANSIENT_LOCAL_DURABILITY_QOS;
  return publisher->create_datawriter(topic, qos);
}

void send(f::DataWriter* writer, LooseSample sample) {
  EXPECT_EQ(writer->write(&sample, f::HANDLE_NIL),
            eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  std::this_thread::sleep_for(kPause);
}

/// The keys of `samples` ("A B"), for failure messages.
template <class T, class Key>
std::string keys(const std::vector<T>& samples, Key key) {
  std::string out;
  for (const T& s : samples) {
    out += (out.empty() ? "" : " ") + key(s).to_string();
  }
  return out;
}

/// Takes from `reader` into `out` (valid data only) until `done` or 5 s.
template <class T>
bool take_until(Reader<T>& reader, std::vector<T>& out, const std::function<bool()>& done) {
  return eventually([&] {
    for (auto& r : reader.take(10ms)) {
      if (r.meta.valid_data) {
        out.push_back(std::move(r.data));
      }
    }
    return done();
  });
}

// 24 characters: exactly the bound of track_id. Two ids of 29 that begin with it would both
// be truncated to it, merging two aircraft into this one.
const std::string kPrefix = "SAC123/SIC045/TRACK-0000";

TEST(TooLong, ReadersDropAndCountOverlongValuesAndDeliverTheNextSample) {
  ASSERT_EQ(kPrefix.size(), 24U);
  const int domain = domain_id(kTooLong);
  Participant ours(local_options(domain));
  Reader<atm::Track> tracks(ours);
  Reader<atm::FlightPlan> plans(ours);
  Reader<atm::Clearance> clearances(ours);
  RawProbe probe(domain);
  f::DataWriter* track_writer =
      probe.best_effort_writer(probe.topic<LooseType<Topic::kTracks>>(Topic::kTracks));
  f::DataWriter* plan_writer =
      reliable_writer(probe.topic<LooseType<Topic::kFlightPlans>>(Topic::kFlightPlans));
  f::DataWriter* clearance_writer =
      reliable_writer(probe.topic<LooseType<Topic::kClearances>>(Topic::kClearances));
  ASSERT_NE(track_writer, nullptr);
  ASSERT_NE(plan_writer, nullptr);
  ASSERT_NE(clearance_writer, nullptr);
  ASSERT_TRUE(tracks.wait_for_writers(1, 5s));
  ASSERT_TRUE(plans.wait_for_writers(1, 5s));
  ASSERT_TRUE(clearances.wait_for_writers(1, 5s));
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(track_writer) == 1; }));

  // Tracks: an over-long track_id (twice, sharing the 24-character prefix), then an over-long
  // callsign (one over its bound of 8), then a good sample with every string at its bound.
  send(track_writer, loose({.track_id = kPrefix + "00001", .callsign = "CES5678"}));
  send(track_writer, loose({.track_id = kPrefix + "00002", .callsign = "CES5679"}));
  send(track_writer, loose({.track_id = "780A3B", .callsign = "CSN345678"}));
  const LooseTrack good{.track_id = kPrefix, .callsign = "CCA12345", .aircraft_type = "B77W"};
  send(track_writer, loose(good));
  std::vector<atm::Track> taken;
  EXPECT_TRUE(take_until(tracks, taken, [&] { return !taken.empty(); })) << "no good track";
  ASSERT_EQ(taken.size(), 1U) << keys(taken, [](const atm::Track& t) { return t.track_id(); });
  EXPECT_TRUE(taken[0] == expected(good))
      << taken[0].track_id().to_string() << " " << taken[0].callsign().to_string();
  EXPECT_EQ(tracks.refused_too_long(), 3U);
  EXPECT_EQ(tracks.known_instances(), 1U) << "a refused sample became an instance";

  // Flight plans: a waypoint name over its bound, a route over its 128 waypoints; then a
  // route of exactly 128 waypoints named with 8 characters.
  std::vector<std::string> long_name = waypoint_names(3);
  long_name[1] = "WPTABCDEF";
  send(plan_writer, loose_plan("CCA1001", long_name));
  send(plan_writer, loose_plan("CCA1002", waypoint_names(129)));
  send(plan_writer, loose_plan("CCA1003", waypoint_names(128)));
  std::vector<atm::FlightPlan> taken_plans;
  EXPECT_TRUE(take_until(plans, taken_plans, [&] { return !taken_plans.empty(); }));
  ASSERT_EQ(taken_plans.size(), 1U)
      << keys(taken_plans, [](const atm::FlightPlan& p) { return p.callsign(); });
  EXPECT_EQ(taken_plans[0].callsign().to_string(), "CCA1003");
  ASSERT_EQ(taken_plans[0].route().size(), 128U);
  EXPECT_EQ(taken_plans[0].route()[127].name().to_string(), "WPT00127");
  EXPECT_EQ(taken_plans[0].time_ns(), kStartNs);
  EXPECT_EQ(plans.refused_too_long(), 2U);

  // Clearances: a conflict id over its 49 characters; issued_by (the last field) over its 16.
  const std::string conflict_id_49 = kPrefix + "~" + kPrefix;
  ASSERT_EQ(conflict_id_49.size(), 49U);
  send(clearance_writer, loose_clearance("CCA2001", conflict_id_49 + "X", "atc-controller"));
  send(clearance_writer, loose_clearance("CCA2002", conflict_id_49, "atc-controller-01"));
  send(clearance_writer, loose_clearance("CCA2003", conflict_id_49, "atc-controller-0"));
  std::vector<atm::Clearance> taken_clearances;
  EXPECT_TRUE(take_until(clearances, taken_clearances, [&] { return !taken_clearances.empty(); }));
  ASSERT_EQ(taken_clearances.size(), 1U)
      << keys(taken_clearances, [](const atm::Clearance& c) { return c.callsign(); });
  EXPECT_EQ(taken_clearances[0].callsign().to_string(), "CCA2003");
  EXPECT_EQ(taken_clearances[0].conflict_id().to_string(), conflict_id_49);
  EXPECT_EQ(taken_clearances[0].issued_by().to_string(), "atc-controller-0");
  EXPECT_EQ(taken_clearances[0].issued_time_ns(), kStartNs);
  EXPECT_EQ(clearances.refused_too_long(), 2U);

  // Refused samples only: the wait-set is not left triggered (the service's loop would spin).
  send(track_writer, loose({.track_id = kPrefix + "00003", .callsign = "CES5680"}));
  EXPECT_TRUE(eventually([&] {
    tracks.take(0ms);
    return tracks.refused_too_long() == 4U;
  })) << tracks.refused_too_long();
  const auto before = std::chrono::steady_clock::now();
  EXPECT_TRUE(tracks.take(300ms).empty());
  EXPECT_GE(std::chrono::steady_clock::now() - before, 250ms);
}

/// A conflict with these strings (unbounded), the other fields fixed.
LooseSample loose_conflict(const std::string& id, const std::string& callsign_b) {
  return {id, [id, callsign_b](Cdr& cdr) {
            cdr << id << kPrefix << kPrefix << std::string("CCA12345") << callsign_b << kStartNs
                << kStartNs + 300 * kSecondNs << kStartNs + 330 * kSecondNs
                << kStartNs + 315 * kSecondNs << 1200.0 << 0.0 << 30.0 << 114.0 << 9800.0
                << static_cast<std::uint32_t>(atm::CATEGORY_CROSSING)
                << static_cast<std::uint32_t>(atm::METHOD_INTENT)
                << static_cast<std::uint32_t>(atm::CONFLICT_PREDICTED);
          }};
}

/// An advisory whose resolutions say `texts` (one each), from model `model_id`.
LooseSample loose_advisory(const std::string& id, const std::vector<std::string>& texts,
                           const std::string& model_id) {
  return {id, [id, texts, model_id](Cdr& cdr) {
            cdr << id << kPrefix << kPrefix << kStartNs << kStartNs + 300 * kSecondNs
                << static_cast<std::uint32_t>(atm::CATEGORY_CROSSING)
                << static_cast<std::uint32_t>(atm::CONFLICT_PREDICTED)
                << static_cast<std::uint32_t>(atm::BASIS_DQN)
                << static_cast<std::uint32_t>(atm::UNVERIFIED_NONE) << kPrefix << kStartNs
                << static_cast<std::uint32_t>(texts.size());
            for (const std::string& text : texts) {
              cdr << kPrefix << std::string("CCA12345")
                  << static_cast<std::uint32_t>(atm::CMD_CLIMB) << 600.0 << 9800.0 << std::string()
                  << std::uint16_t{0} << 1.5F << true << 12000.0 << 600.0 << text;
            }
            cdr << model_id << std::uint32_t{900};
          }};
}

/// A health sample with these rejection reasons (a count of 1 each) and state reason.
LooseSample loose_health(const std::string& instance, const std::vector<std::string>& reasons,
                         const std::string& state_reason) {
  return {instance, [instance, reasons, state_reason](Cdr& cdr) {
            cdr << instance << kStartNs << kStartNs << kStartNs << std::uint32_t{12}
                << std::uint32_t{1} << std::uint32_t{0} << std::uint64_t{100} << std::uint64_t{100}
                << std::uint64_t{0} << static_cast<std::uint32_t>(reasons.size());
            for (const std::string& reason : reasons) {
              cdr << reason << std::uint64_t{1};
            }
            cdr << std::uint64_t{3} << std::uint32_t{40} << std::uint32_t{900}
                << std::string("417e3817b9e3") << static_cast<std::uint32_t>(atm::HEALTH_DEGRADED)
                << state_reason;
          }};
}

/// `n` copies of a string of `length` characters ending in `last`.
std::vector<std::string> strings(std::size_t n, std::size_t length, char last) {
  return std::vector<std::string>(n, std::string(length - 1, 'x') + last);
}

TEST(TooLong, DisplaysDropAndCountOverlongConflictsAdvisoriesAndHealth) {
  const int domain = domain_id(kTooLongDisplay);
  Participant ours(local_options(domain));
  Reader<atm::Conflict> conflicts(ours);
  Reader<atm::Advisory> advisories(ours);
  Reader<atm::ServiceHealth> health(ours);
  RawProbe probe(domain);
  f::DataWriter* conflict_writer =
      reliable_writer(probe.topic<LooseType<Topic::kConflicts>>(Topic::kConflicts));
  f::DataWriter* advisory_writer =
      reliable_writer(probe.topic<LooseType<Topic::kAdvisories>>(Topic::kAdvisories));
  f::DataWriter* health_writer =
      probe.best_effort_writer(probe.topic<LooseType<Topic::kHealth>>(Topic::kHealth));
  ASSERT_NE(conflict_writer, nullptr);
  ASSERT_NE(advisory_writer, nullptr);
  ASSERT_NE(health_writer, nullptr);
  ASSERT_TRUE(conflicts.wait_for_writers(1, 5s));
  ASSERT_TRUE(advisories.wait_for_writers(1, 5s));
  ASSERT_TRUE(health.wait_for_writers(1, 5s));
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(health_writer) == 1; }));
  // Each sample an instance of its own: keep last 1 would let a good sample replace a refused
  // one of its instance before the take (never read, never counted).
  const auto id_49 = [](char last) { return kPrefix + "~" + kPrefix.substr(0, 23) + last; };

  // Conflicts: a call sign (the last string) one over its 8; then every string at its bound.
  send(conflict_writer, loose_conflict(id_49('1'), "CES567890"));
  send(conflict_writer, loose_conflict(id_49('2'), "CES56789"));
  std::vector<atm::Conflict> taken_conflicts;
  EXPECT_TRUE(take_until(conflicts, taken_conflicts, [&] { return !taken_conflicts.empty(); }));
  ASSERT_EQ(taken_conflicts.size(), 1U);
  EXPECT_EQ(taken_conflicts[0].conflict_id().to_string(), id_49('2'));
  EXPECT_EQ(taken_conflicts[0].callsign_b().to_string(), "CES56789");
  EXPECT_EQ(taken_conflicts[0].state(), atm::CONFLICT_PREDICTED);
  EXPECT_EQ(conflicts.refused_too_long(), 1U);

  // Advisories: an instruction's text over its 96 characters (it would be cut mid-word), nine
  // resolutions (bound 8), a model id over its 16; then eight texts of exactly 96.
  std::vector<std::string> texts = strings(3, 96, 'a');
  texts[1] = std::string(96, 'x') + "b";
  send(advisory_writer, loose_advisory(id_49('3'), texts, "417e3817b9e3"));
  send(advisory_writer, loose_advisory(id_49('4'), strings(9, 96, 'c'), "417e3817b9e3"));
  send(advisory_writer, loose_advisory(id_49('5'), strings(1, 96, 'd'), std::string(17, 'f')));
  send(advisory_writer, loose_advisory(id_49('6'), strings(8, 96, 'e'), std::string(16, 'f')));
  std::vector<atm::Advisory> taken_advisories;
  EXPECT_TRUE(take_until(advisories, taken_advisories, [&] { return !taken_advisories.empty(); }));
  ASSERT_EQ(taken_advisories.size(), 1U);
  ASSERT_EQ(taken_advisories[0].ranked().size(), 8U);
  EXPECT_EQ(taken_advisories[0].ranked()[7].text().to_string(), strings(1, 96, 'e')[0]);
  EXPECT_TRUE(taken_advisories[0].ranked()[7].verified());
  EXPECT_EQ(taken_advisories[0].model_id().to_string(), std::string(16, 'f'));
  EXPECT_EQ(taken_advisories[0].compute_us(), 900U);
  EXPECT_EQ(advisories.refused_too_long(), 3U);

  // Health: a state reason over its 64, seventeen rejection reasons (bound 16), a reason over
  // its 15; then sixteen reasons of 15 and a state reason of 64.
  send(health_writer, loose_health("vm-1", {"too_long"}, std::string(65, 'r')));
  send(health_writer, loose_health("vm-2", strings(17, 15, 's'), "no model"));
  send(health_writer, loose_health("vm-3", strings(1, 16, 't'), "no model"));
  send(health_writer, loose_health("vm-4", strings(16, 15, 'u'), std::string(64, 'r')));
  std::vector<atm::ServiceHealth> taken_health;
  EXPECT_TRUE(take_until(health, taken_health, [&] { return !taken_health.empty(); }));
  ASSERT_EQ(taken_health.size(), 1U);
  ASSERT_EQ(taken_health[0].rejected_by_reason().size(), 16U);
  EXPECT_EQ(taken_health[0].rejected_by_reason()[15].reason().to_string(), strings(1, 15, 'u')[0]);
  EXPECT_EQ(taken_health[0].state_reason().to_string(), std::string(64, 'r'));
  EXPECT_EQ(taken_health[0].state(), atm::HEALTH_DEGRADED);
  EXPECT_EQ(health.refused_too_long(), 3U);
}

TEST(TooLong, AtcControllerSaysItRefusedAnOverlongAdvisory) {
  const int domain = domain_id(kTooLongController);
  RawProbe probe(domain);
  f::DataWriter* writer =
      reliable_writer(probe.topic<LooseType<Topic::kAdvisories>>(Topic::kAdvisories));
  ASSERT_NE(writer, nullptr);
  Child controller({ATC_CONTROLLER_PATH, "--domain", std::to_string(domain), "--profile", "local"},
                   {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(writer) == 1; }, 20s))
      << "atc-controller did not come up";
  // A verified first resolution whose instruction is one character over its bound: cut, it
  // could read as another level.
  send(writer,
       loose_advisory(kPrefix + "~" + kPrefix, {std::string(96, '9') + "0"}, "417e3817b9e3"));
  std::string line;
  bool said = false;
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (!said && std::chrono::steady_clock::now() < until && controller.read_error_line(line, 1s))
    said = line ==
           "atc-controller: advisories refused, a string or sequence over its IDL bound: 1 (1 so "
           "far)";
  EXPECT_TRUE(said) << controller.stderr_text();
  controller.signal(SIGTERM);
  EXPECT_EQ(controller.wait(5s), 0) << controller.stderr_text();
}

std::map<std::string, std::uint64_t> counts_by_reason(const atm::ServiceHealth& h) {
  std::map<std::string, std::uint64_t> counts;
  for (const atm::ReasonCount& rc : h.rejected_by_reason()) {
    counts[rc.reason().to_string()] += rc.count();
  }
  return counts;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(TooLong, AtcAdvisorReportsOverlongTracksAsTooLongAndKeepsRunning) {
  const int domain = domain_id(kTooLongAdvisor);
  Participant feed(local_options(domain));
  Reader<atm::ServiceHealth> health(feed);
  RawProbe probe(domain);
  f::DataWriter* writer =
      probe.best_effort_writer(probe.topic<LooseType<Topic::kTracks>>(Topic::kTracks));
  ASSERT_NE(writer, nullptr);
  const std::string d = std::to_string(domain);
  Child advisor({ATC_ADVISOR_PATH, "--domain", d, "--profile", "local", "--model", ATC_MODEL_PATH,
                 "--log-level", "warn"},
                {"ATC_DDS_PROFILES=" ATC_DDS_PROFILE_DIR});
  ASSERT_TRUE(eventually([&] { return RawProbe::matched(writer) == 1; }, 20s))
      << "atc-advisor did not come up";

  HealthWatch watch(health);
  const atm::ServiceHealth& last = watch.last();
  ASSERT_TRUE(watch.until([](const atm::ServiceHealth&) { return true; })) << "no atm/health";
  ASSERT_EQ(last.samples_received(), 0U) << "someone else feeds domain " << d;

  const std::vector<LooseTrack> good{
      {.track_id = "780A3B", .callsign = "CCA1234", .lat_deg = 30.0},
      {.track_id = "7804C2", .callsign = "CES5678", .lat_deg = 30.4, .track_deg = 270.0}};
  std::int64_t clock_ns = kStartNs;
  const auto fly = [&] {
    for (LooseTrack t : good) {
      t.time_ns = clock_ns;
      send(writer, loose(t));
    }
  };
  // This writer's participant is not the health reader's: until the service has discovered
  // it, a best-effort sample is lost. Fly until both aircraft are in the picture.
  bool flying = false;
  for (int round = 0; round < 10 && !flying; ++round) {
    clock_ns += kSecondNs;
    fly();
    flying =
        watch.until([&](const atm::ServiceHealth& h) { return h.tracks() == good.size(); }, 1500ms);
  }
  ASSERT_TRUE(flying) << "the good flights are not in the picture: " << last.tracks() << " tracks";
  // A health sample published after the last of those reports: the counts before the faults.
  const std::int64_t settled_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      std::chrono::system_clock::now().time_since_epoch())
                                      .count();
  ASSERT_TRUE(watch.until([&](const atm::ServiceHealth& h) { return h.time_ns() > settled_ns; }));
  const atm::ServiceHealth before = last;
  ASSERT_EQ(before.rejected_samples(), 0U);

  // Over-long track ids (two sharing a 24-character prefix), call sign and aircraft type.
  const std::vector<LooseTrack> overlong{
      {.track_id = kPrefix + "00001", .callsign = "CES5679"},
      {.track_id = kPrefix + "00002", .callsign = "CES5680"},
      {.track_id = "780A3C", .callsign = "CSN345678"},
      {.track_id = "780A3D", .callsign = "CSN3457", .aircraft_type = "B738X"}};
  for (LooseTrack t : overlong) {
    t.time_ns = clock_ns;
    send(writer, loose(t));
  }
  clock_ns += kSecondNs;
  fly();
  const std::uint64_t received = before.samples_received() + overlong.size() + good.size();
  EXPECT_TRUE(watch.until([&](const atm::ServiceHealth& h) {
    return h.samples_received() == received;
  })) << last.samples_received()
      << " samples received of " << received;
  const std::map<std::string, std::uint64_t> too_long{{"too_long", overlong.size()}};
  EXPECT_EQ(counts_by_reason(last), too_long);
  EXPECT_EQ(last.rejected_samples(), overlong.size());
  EXPECT_EQ(last.samples_processed(), before.samples_processed() + good.size())
      << "refused samples never reach the engine";
  EXPECT_EQ(last.tracks(), good.size()) << "an over-long id made a track";
  EXPECT_EQ(last.data_time_ns(), clock_ns);
  EXPECT_EQ(last.state(), atm::HEALTH_RUNNING) << last.state_reason().to_string();
  ASSERT_FALSE(advisor.poll().has_value()) << "atc-advisor exited: " << advisor.stderr_text();

  advisor.signal(SIGTERM);
  const int exit_code = advisor.wait(5s);
  const std::string log = advisor.stderr_text();
  EXPECT_EQ(exit_code, 0) << log;
  // Logged once a minute: one line in a run this short.
  EXPECT_EQ(occurrences(log, "track samples rejected (too_long)"), 1U) << log;
}

}  // namespace
}  // namespace atc::dds::test
