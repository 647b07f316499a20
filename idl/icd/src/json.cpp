// The JSON form of every ICD message.
#include "atc/icd/json.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "atc/icd/names.hpp"

namespace atc::icd {

using json = nlohmann::ordered_json;

namespace {

// The fields of one JSON object, read by name: each must be there, and none may be left unread.
class Fields {
 public:
  Fields(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j.is_object()) throw JsonFormError(where() + "is not a JSON object");
  }

  std::string text(std::string_view key) {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "is not a string");
    return v.get<std::string>();
  }
  double real(std::string_view key) {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "is not a number");
    return v.get<double>();
  }
  bool boolean(std::string_view key) {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "is not true or false");
    return v.get<bool>();
  }
  std::int64_t int64(std::string_view key) {
    const json& v = at(key);
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() &&
         v.get<std::uint64_t>() > std::uint64_t{std::numeric_limits<std::int64_t>::max()})) {
      fail(key, "is not a 64-bit signed integer");
    }
    return v.get<std::int64_t>();
  }
  template <class U>
  U unsigned_int(std::string_view key) {
    const json& v = at(key);
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= std::numeric_limits<U>::max()
                          : v.is_number_integer() && v.get<std::int64_t>() >= 0 &&
                                static_cast<std::uint64_t>(v.get<std::int64_t>()) <=
                                    std::numeric_limits<U>::max();
    if (!fits) {
      fail(key, "is not an integer from 0 to " + std::to_string(std::numeric_limits<U>::max()));
    }
    return static_cast<U>(v.get<std::uint64_t>());
  }
  template <class E>
  E enumerated(std::string_view key, std::string_view type) {
    const json& v = at(key);
    const std::optional<E> e =
        v.is_string() ? from_idl_name<E>(v.get<std::string>()) : std::nullopt;
    if (!e) fail(key, v.dump() + " is not a name of " + std::string(type));
    return *e;
  }
  /// The array at `key`, and the path its elements are named by ("route[").
  const json& array(std::string_view key) {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "is not an array");
    return v;
  }
  std::string path_of(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  /// Throws if the object holds a field that was not read.
  void done() const {
    for (const auto& [key, value] : j_.items()) {
      if (std::find(read_.begin(), read_.end(), key) == read_.end())
        throw JsonFormError(where() + "unknown field \"" + key + "\"");
    }
  }

 private:
  std::string where() const { return path_.empty() ? std::string() : path_ + ": "; }
  [[noreturn]] void fail(std::string_view key, const std::string& problem) const {
    throw JsonFormError(path_of(key) + ": " + problem);
  }
  const json& at(std::string_view key) {
    const auto it = j_.find(std::string(key));
    if (it == j_.end()) fail(key, "missing");
    read_.emplace_back(key);
    return *it;
  }

  const json& j_;
  std::string path_;
  std::vector<std::string> read_;
};

std::string element_path(const Fields& f, std::string_view key, std::size_t i) {
  return f.path_of(key) + "[" + std::to_string(i) + "]";
}

Resolution resolution_from(const json& j, const std::string& path) {
  Fields f(j, path);
  Resolution s;
  s.track_id = f.text("track_id");
  s.callsign = f.text("callsign");
  s.kind = f.enumerated<CommandKind>("kind", "CommandKind");
  s.change = f.real("change");
  s.target = f.real("target");
  s.waypoint = f.text("waypoint");
  s.waypoint_index = f.unsigned_int<std::uint16_t>("waypoint_index");
  s.q_value = static_cast<float>(f.real("q_value"));
  s.verified = f.boolean("verified");
  s.min_h_sep_m = f.real("min_h_sep_m");
  s.min_v_sep_m = f.real("min_v_sep_m");
  s.text = f.text("text");
  f.done();
  return s;
}

}  // namespace

json to_json(const Track& s) {
  return {{"track_id", s.track_id},
          {"callsign", s.callsign},
          {"icao24", s.icao24},
          {"aircraft_type", s.aircraft_type},
          {"time_ns", s.time_ns},
          {"lat_deg", s.lat_deg},
          {"lon_deg", s.lon_deg},
          {"alt_m", s.alt_m},
          {"alt_quantum_m", s.alt_quantum_m},
          {"gs_mps", s.gs_mps},
          {"track_deg", s.track_deg},
          {"vs_mps", s.vs_mps},
          {"source", idl_name(s.source)}};
}

json to_json(const FlightPlan& s) {
  json route = json::array();
  for (const Waypoint& w : s.route) {
    route.push_back({{"name", w.name}, {"lat_deg", w.lat_deg}, {"lon_deg", w.lon_deg}});
  }
  return {{"callsign", s.callsign},           {"aircraft_type", s.aircraft_type},
          {"route", std::move(route)},        {"active_waypoint", s.active_waypoint},
          {"cleared_alt_m", s.cleared_alt_m}, {"cleared_cas_mps", s.cleared_cas_mps},
          {"offset_m", s.offset_m},           {"time_ns", s.time_ns}};
}

json to_json(const Conflict& s) {
  return {{"conflict_id", s.conflict_id},
          {"track_a", s.track_a},
          {"track_b", s.track_b},
          {"callsign_a", s.callsign_a},
          {"callsign_b", s.callsign_b},
          {"detected_time_ns", s.detected_time_ns},
          {"los_time_ns", s.los_time_ns},
          {"los_end_time_ns", s.los_end_time_ns},
          {"cpa_time_ns", s.cpa_time_ns},
          {"cpa_h_m", s.cpa_h_m},
          {"cpa_v_m", s.cpa_v_m},
          {"los_lat_deg", s.los_lat_deg},
          {"los_lon_deg", s.los_lon_deg},
          {"los_alt_m", s.los_alt_m},
          {"category", idl_name(s.category)},
          {"method", idl_name(s.method)},
          {"state", idl_name(s.state)}};
}

json to_json(const Resolution& s) {
  return {{"track_id", s.track_id},
          {"callsign", s.callsign},
          {"kind", idl_name(s.kind)},
          {"change", s.change},
          {"target", s.target},
          {"waypoint", s.waypoint},
          {"waypoint_index", s.waypoint_index},
          {"q_value", s.q_value},
          {"verified", s.verified},
          {"min_h_sep_m", s.min_h_sep_m},
          {"min_v_sep_m", s.min_v_sep_m},
          {"text", s.text}};
}

json to_json(const Advisory& s) {
  json ranked = json::array();
  for (const Resolution& r : s.ranked) {
    ranked.push_back(to_json(r));
  }
  return {{"conflict_id", s.conflict_id},
          {"track_a", s.track_a},
          {"track_b", s.track_b},
          {"time_ns", s.time_ns},
          {"los_time_ns", s.los_time_ns},
          {"category", idl_name(s.category)},
          {"state", idl_name(s.state)},
          {"basis", idl_name(s.basis)},
          {"unverified", idl_name(s.unverified)},
          {"trigger_track_id", s.trigger_track_id},
          {"trigger_time_ns", s.trigger_time_ns},
          {"ranked", std::move(ranked)},
          {"model_id", s.model_id},
          {"compute_us", s.compute_us}};
}

json to_json(const Clearance& s) {
  return {{"callsign", s.callsign},
          {"track_id", s.track_id},
          {"kind", idl_name(s.kind)},
          {"change", s.change},
          {"target", s.target},
          {"waypoint", s.waypoint},
          {"waypoint_index", s.waypoint_index},
          {"issued_time_ns", s.issued_time_ns},
          {"conflict_id", s.conflict_id},
          {"issued_by", s.issued_by}};
}

json to_json(const ServiceHealth& s) {
  json reasons = json::array();
  for (const ReasonCount& r : s.rejected_by_reason) {
    reasons.push_back({{"reason", r.reason}, {"count", r.count}});
  }
  return {{"instance", s.instance},
          {"time_ns", s.time_ns},
          {"data_time_ns", s.data_time_ns},
          {"processed_through_ns", s.processed_through_ns},
          {"tracks", s.tracks},
          {"conflicts", s.conflicts},
          {"conflicts_unverified", s.conflicts_unverified},
          {"samples_received", s.samples_received},
          {"samples_processed", s.samples_processed},
          {"rejected_samples", s.rejected_samples},
          {"rejected_by_reason", std::move(reasons)},
          {"advisories_published", s.advisories_published},
          {"p50_compute_us", s.p50_compute_us},
          {"p99_compute_us", s.p99_compute_us},
          {"model_id", s.model_id},
          {"state", idl_name(s.state)},
          {"state_reason", s.state_reason}};
}

template <>
Track from_json(const json& j) {
  Fields f(j, "");
  Track s;
  s.track_id = f.text("track_id");
  s.callsign = f.text("callsign");
  s.icao24 = f.unsigned_int<std::uint32_t>("icao24");
  s.aircraft_type = f.text("aircraft_type");
  s.time_ns = f.int64("time_ns");
  s.lat_deg = f.real("lat_deg");
  s.lon_deg = f.real("lon_deg");
  s.alt_m = f.real("alt_m");
  s.alt_quantum_m = f.real("alt_quantum_m");
  s.gs_mps = f.real("gs_mps");
  s.track_deg = f.real("track_deg");
  s.vs_mps = f.real("vs_mps");
  s.source = f.enumerated<TrackSource>("source", "TrackSource");
  f.done();
  return s;
}

template <>
FlightPlan from_json(const json& j) {
  Fields f(j, "");
  FlightPlan s;
  s.callsign = f.text("callsign");
  s.aircraft_type = f.text("aircraft_type");
  const json& route = f.array("route");
  for (std::size_t i = 0; i < route.size(); ++i) {
    Fields w(route[i], element_path(f, "route", i));
    s.route.push_back({w.text("name"), w.real("lat_deg"), w.real("lon_deg")});
    w.done();
  }
  s.active_waypoint = f.unsigned_int<std::uint16_t>("active_waypoint");
  s.cleared_alt_m = f.real("cleared_alt_m");
  s.cleared_cas_mps = f.real("cleared_cas_mps");
  s.offset_m = f.real("offset_m");
  s.time_ns = f.int64("time_ns");
  f.done();
  return s;
}

template <>
Conflict from_json(const json& j) {
  Fields f(j, "");
  Conflict s;
  s.conflict_id = f.text("conflict_id");
  s.track_a = f.text("track_a");
  s.track_b = f.text("track_b");
  s.callsign_a = f.text("callsign_a");
  s.callsign_b = f.text("callsign_b");
  s.detected_time_ns = f.int64("detected_time_ns");
  s.los_time_ns = f.int64("los_time_ns");
  s.los_end_time_ns = f.int64("los_end_time_ns");
  s.cpa_time_ns = f.int64("cpa_time_ns");
  s.cpa_h_m = f.real("cpa_h_m");
  s.cpa_v_m = f.real("cpa_v_m");
  s.los_lat_deg = f.real("los_lat_deg");
  s.los_lon_deg = f.real("los_lon_deg");
  s.los_alt_m = f.real("los_alt_m");
  s.category = f.enumerated<Category>("category", "Category");
  s.method = f.enumerated<Method>("method", "Method");
  s.state = f.enumerated<ConflictState>("state", "ConflictState");
  f.done();
  return s;
}

template <>
Resolution from_json(const json& j) {
  return resolution_from(j, "");
}

template <>
Advisory from_json(const json& j) {
  Fields f(j, "");
  Advisory s;
  s.conflict_id = f.text("conflict_id");
  s.track_a = f.text("track_a");
  s.track_b = f.text("track_b");
  s.time_ns = f.int64("time_ns");
  s.los_time_ns = f.int64("los_time_ns");
  s.category = f.enumerated<Category>("category", "Category");
  s.state = f.enumerated<ConflictState>("state", "ConflictState");
  s.basis = f.enumerated<Basis>("basis", "Basis");
  s.unverified = f.enumerated<Unverified>("unverified", "Unverified");
  s.trigger_track_id = f.text("trigger_track_id");
  s.trigger_time_ns = f.int64("trigger_time_ns");
  const json& ranked = f.array("ranked");
  for (std::size_t i = 0; i < ranked.size(); ++i)
    s.ranked.push_back(resolution_from(ranked[i], element_path(f, "ranked", i)));
  s.model_id = f.text("model_id");
  s.compute_us = f.unsigned_int<std::uint32_t>("compute_us");
  f.done();
  return s;
}

template <>
Clearance from_json(const json& j) {
  Fields f(j, "");
  Clearance s;
  s.callsign = f.text("callsign");
  s.track_id = f.text("track_id");
  s.kind = f.enumerated<CommandKind>("kind", "CommandKind");
  s.change = f.real("change");
  s.target = f.real("target");
  s.waypoint = f.text("waypoint");
  s.waypoint_index = f.unsigned_int<std::uint16_t>("waypoint_index");
  s.issued_time_ns = f.int64("issued_time_ns");
  s.conflict_id = f.text("conflict_id");
  s.issued_by = f.text("issued_by");
  f.done();
  return s;
}

template <>
ServiceHealth from_json(const json& j) {
  Fields f(j, "");
  ServiceHealth s;
  s.instance = f.text("instance");
  s.time_ns = f.int64("time_ns");
  s.data_time_ns = f.int64("data_time_ns");
  s.processed_through_ns = f.int64("processed_through_ns");
  s.tracks = f.unsigned_int<std::uint32_t>("tracks");
  s.conflicts = f.unsigned_int<std::uint32_t>("conflicts");
  s.conflicts_unverified = f.unsigned_int<std::uint32_t>("conflicts_unverified");
  s.samples_received = f.unsigned_int<std::uint64_t>("samples_received");
  s.samples_processed = f.unsigned_int<std::uint64_t>("samples_processed");
  s.rejected_samples = f.unsigned_int<std::uint64_t>("rejected_samples");
  const json& reasons = f.array("rejected_by_reason");
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    Fields r(reasons[i], element_path(f, "rejected_by_reason", i));
    s.rejected_by_reason.push_back({r.text("reason"), r.unsigned_int<std::uint64_t>("count")});
    r.done();
  }
  s.advisories_published = f.unsigned_int<std::uint64_t>("advisories_published");
  s.p50_compute_us = f.unsigned_int<std::uint32_t>("p50_compute_us");
  s.p99_compute_us = f.unsigned_int<std::uint32_t>("p99_compute_us");
  s.model_id = f.text("model_id");
  s.state = f.enumerated<HealthState>("state", "HealthState");
  s.state_reason = f.text("state_reason");
  f.done();
  return s;
}

}  // namespace atc::icd
