// Type supports: the generated ones, each in a wrapper that refuses over-long strings and
// sequences (the generated fixed_string<N> deserialiser truncates them silently).
#include "type_support.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <exception>
#include <string>

#include "atmPubSubTypes.h"

namespace atc::dds::detail {
namespace fdds = eprosima::fastdds::dds;
using eprosima::fastcdr::Cdr;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

namespace {

thread_local std::uint64_t refused_here = 0;

// Reads a serialised sample field by field in IDL order and tells whether each string or
// sequence fits its bound. String bounds come from the generated fields' fixed_string<N> types,
// so they follow the IDL; the field order is written out below, and a change to it shows as
// refused samples in the round-trip tests. fastcdr throws on a truncated payload.
class BoundsWalk {
 public:
  explicit BoundsWalk(Cdr& cdr) : cdr_(cdr) {}

  /// Reads a string: whether it fits the bound of `field` (only its type is used).
  template <std::size_t N>
  bool string(const eprosima::fastrtps::fixed_string<N>& /*field*/) {
    cdr_ >> value_;
    return value_.size() <= N;
  }
  /// Reads past a field of type T (always true, to chain with the checks).
  template <class T>
  bool skip() {
    T value{};
    cdr_ >> value;
    return true;
  }
  /// Reads a sequence's element count into `count`: whether it is within `bound`.
  bool sequence(std::size_t bound, std::uint32_t& count) {
    cdr_ >> count;
    return count <= bound;
  }

 private:
  Cdr& cdr_;
  std::string value_;
};

// atm.idl field order, up to the last string of each type; `sample` only lends its field types.
bool track_fits(BoundsWalk& w, const atm::Track& sample) {
  return w.string(sample.track_id()) && w.string(sample.callsign()) &&
         w.skip<std::uint32_t>() /* icao24 */ && w.string(sample.aircraft_type());
}

bool flight_plan_fits(BoundsWalk& w, const atm::FlightPlan& sample) {
  std::uint32_t waypoints = 0;
  if (!(w.string(sample.callsign()) && w.string(sample.aircraft_type()) &&
        w.sequence(icd::kRouteWaypoints, waypoints))) {
    return false;
  }
  const atm::Waypoint waypoint;
  for (std::uint32_t i = 0; i < waypoints; ++i) {
    if (!(w.string(waypoint.name()) && w.skip<double>() && w.skip<double>())) {
      return false;
    }
  }
  return true;
}

bool clearance_fits(BoundsWalk& w, const atm::Clearance& sample) {
  return w.string(sample.callsign()) && w.string(sample.track_id()) &&
         w.skip<std::uint32_t>() /* kind */ && w.skip<double>() /* change */ &&
         w.skip<double>() /* target */ && w.string(sample.waypoint()) &&
         w.skip<std::uint16_t>() /* waypoint_index */ && w.skip<std::int64_t>() /* issued */ &&
         w.string(sample.conflict_id()) && w.string(sample.issued_by());
}

bool conflict_fits(BoundsWalk& w, const atm::Conflict& sample) {
  return w.string(sample.conflict_id()) && w.string(sample.track_a()) &&
         w.string(sample.track_b()) && w.string(sample.callsign_a()) &&
         w.string(sample.callsign_b());
}

bool resolution_fits(BoundsWalk& w, const atm::Resolution& sample) {
  return w.string(sample.track_id()) && w.string(sample.callsign()) &&
         w.skip<std::uint32_t>() /* kind */ && w.skip<double>() /* change */ &&
         w.skip<double>() /* target */ && w.string(sample.waypoint()) &&
         w.skip<std::uint16_t>() /* waypoint_index */ && w.skip<float>() /* q_value */ &&
         w.skip<bool>() /* verified */ && w.skip<double>() /* min_h_sep_m */ &&
         w.skip<double>() /* min_v_sep_m */ && w.string(sample.text());
}

bool advisory_fits(BoundsWalk& w, const atm::Advisory& sample) {
  std::uint32_t ranked = 0;
  if (!(w.string(sample.conflict_id()) && w.string(sample.track_a()) &&
        w.string(sample.track_b()) && w.skip<std::int64_t>() /* time */ &&
        w.skip<std::int64_t>() /* los_time */ && w.skip<std::uint32_t>() /* category */ &&
        w.skip<std::uint32_t>() /* state */ && w.skip<std::uint32_t>() /* basis */ &&
        w.skip<std::uint32_t>() /* unverified */ && w.string(sample.trigger_track_id()) &&
        w.skip<std::int64_t>() /* trigger_time */ && w.sequence(icd::kRankedResolutions, ranked))) {
    return false;
  }
  const atm::Resolution resolution;
  for (std::uint32_t i = 0; i < ranked; ++i) {
    if (!resolution_fits(w, resolution)) {
      return false;
    }
  }
  return w.string(sample.model_id());
}

bool health_fits(BoundsWalk& w, const atm::ServiceHealth& sample) {
  std::uint32_t reasons = 0;
  if (!(w.string(sample.instance()) && w.skip<std::int64_t>() /* time */ &&
        w.skip<std::int64_t>() /* data_time */ && w.skip<std::int64_t>() /* processed_through */ &&
        w.skip<std::uint32_t>() /* tracks */ && w.skip<std::uint32_t>() /* conflicts */ &&
        w.skip<std::uint32_t>() /* conflicts_unverified */ &&
        w.skip<std::uint64_t>() /* received */ && w.skip<std::uint64_t>() /* processed */ &&
        w.skip<std::uint64_t>() /* rejected */ && w.sequence(icd::kReasonCounts, reasons))) {
    return false;
  }
  const atm::ReasonCount reason;
  for (std::uint32_t i = 0; i < reasons; ++i) {
    if (!(w.string(reason.reason()) && w.skip<std::uint64_t>())) {
      return false;
    }
  }
  return w.skip<std::uint64_t>() /* advisories_published */ && w.skip<std::uint32_t>() /* p50 */ &&
         w.skip<std::uint32_t>() /* p99 */ && w.string(sample.model_id()) &&
         w.skip<std::uint32_t>() /* state */ && w.string(sample.state_reason());
}

enum class Walked { kFits, kTooLong, kMalformed };

// The generated type support with a bound check before deserialisation; everything else is
// the generated code's.
template <class Generated, bool (*Fits)(BoundsWalk&, const typename Generated::type&)>
class CheckedType final : public fdds::TopicDataType {
 public:
  using Sample = typename Generated::type;

  CheckedType() {
    setName(generated_.getName());
    m_typeSize = generated_.m_typeSize;
    m_isGetKeyDefined = generated_.m_isGetKeyDefined;
  }

  bool serialize(void* data, SerializedPayload_t* payload) override {
    return generated_.serialize(data, payload);
  }

  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& sample = *static_cast<Sample*>(data);
    const Walked walked = walk(*payload, sample);
    if (walked == Walked::kFits && generated_.deserialize(payload, data)) {
      return true;
    }
    if (walked == Walked::kTooLong) {
      ++refused_here;
    }
    // Fast DDS 2.9 finds the key of a sample sent without a key hash (Cyclone DDS sends none)
    // by deserialising it into a scratch sample and ignoring a failure: the default sample
    // files every refused one under the empty key, which the service rejects anyway, instead
    // of the previous sample's key or a truncated id that a real track may have.
    sample = Sample();
    return false;
  }

  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return generated_.getSerializedSizeProvider(data);
  }
  void* createData() override { return generated_.createData(); }
  void deleteData(void* data) override { generated_.deleteData(data); }
  bool getKey(void* data, InstanceHandle_t* handle, bool force_md5) override {
    return generated_.getKey(data, handle, force_md5);
  }

 private:
  static Walked walk(SerializedPayload_t& payload, const Sample& sample) noexcept {
    try {
      eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload.data), payload.length);
      Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
      cdr.read_encapsulation();
      BoundsWalk w(cdr);
      return Fits(w, sample) ? Walked::kFits : Walked::kTooLong;
    } catch (const std::exception&) {
      // Truncated, or an unknown encapsulation (fastcdr's exceptions; the generated code would
      // let the latter escape into Fast DDS), or out of memory.
      return Walked::kMalformed;
    }
  }

  Generated generated_;
};

}  // namespace

fdds::TopicDataType* new_type_support(Topic topic) {
  switch (topic) {
    case Topic::kTracks:
      return new CheckedType<atm::TrackPubSubType, track_fits>();
    case Topic::kFlightPlans:
      return new CheckedType<atm::FlightPlanPubSubType, flight_plan_fits>();
    case Topic::kClearances:
      return new CheckedType<atm::ClearancePubSubType, clearance_fits>();
    case Topic::kConflicts:
      return new CheckedType<atm::ConflictPubSubType, conflict_fits>();
    case Topic::kAdvisories:
      return new CheckedType<atm::AdvisoryPubSubType, advisory_fits>();
    case Topic::kHealth:
      return new CheckedType<atm::ServiceHealthPubSubType, health_fits>();
  }
  return nullptr;
}

std::uint64_t refused_on_this_thread() noexcept { return refused_here; }

}  // namespace atc::dds::detail
