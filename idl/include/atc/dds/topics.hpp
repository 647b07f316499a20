// The ICD's topics: their names, the generated type each carries, and each one's QoS.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "atc/icd/types.hpp"

namespace atm {
class Track;
class FlightPlan;
class Clearance;
class Conflict;
class Advisory;
class ServiceHealth;
}  // namespace atm

namespace atc::dds {

/// Every topic of the ICD.
enum class Topic { kTracks, kFlightPlans, kClearances, kConflicts, kAdvisories, kHealth };

inline constexpr std::array<Topic, 6> kAllTopics = {Topic::kTracks,     Topic::kFlightPlans,
                                                    Topic::kClearances, Topic::kConflicts,
                                                    Topic::kAdvisories, Topic::kHealth};

/// The QoS the ICD gives a topic. History is always keep-last 1 per instance.
struct TopicQos {
  bool reliable = false;         ///< reliable, else best effort
  bool transient_local = false;  ///< transient local, else volatile
};

/// Resource limits set in code on every reader and writer (never taken from XML): enough for
/// at least 10,000 aircraft, with one sample kept per instance.
inline constexpr int kMaxInstances = 32768;
inline constexpr int kMaxSamples = kMaxInstances;
inline constexpr int kAllocatedSamples = 256;  ///< initial allocation; grows to kMaxSamples

/// "atm/tracks" etc. Thread safe.
std::string_view topic_name(Topic topic) noexcept;
/// The registered type name ("atm::Track"), the same for every DDS implementation. Thread safe.
std::string_view type_name(Topic topic) noexcept;
/// The ICD's QoS of a topic. Thread safe.
TopicQos topic_qos(Topic topic) noexcept;
/// "atm/tracks, atm/flight_plans, ...": every topic's name, for messages. Thread safe.
std::string known_topic_names();

/// The topic called `name` ("atm/tracks"), or nothing when the ICD has no such topic.
std::optional<Topic> topic_from_name(std::string_view name) noexcept;

/// The topic that carries T: an ICD message (atc/icd/types.hpp, `plain`) or the generated type
/// (specialised below for each).
template <class T>
struct TopicOf;

/// An ICD message in its plain type, which Writer and Reader convert per topic (atc/dds/codec.hpp).
template <class T>
concept PlainMessage = requires {
  requires TopicOf<T>::plain;
};

template <>
struct TopicOf<icd::Track> {
  static constexpr Topic value = Topic::kTracks;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<icd::FlightPlan> {
  static constexpr Topic value = Topic::kFlightPlans;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<icd::Clearance> {
  static constexpr Topic value = Topic::kClearances;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<icd::Conflict> {
  static constexpr Topic value = Topic::kConflicts;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<icd::Advisory> {
  static constexpr Topic value = Topic::kAdvisories;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<icd::ServiceHealth> {
  static constexpr Topic value = Topic::kHealth;
  static constexpr bool plain = true;
};
template <>
struct TopicOf<atm::Track> {
  static constexpr Topic value = Topic::kTracks;
};
template <>
struct TopicOf<atm::FlightPlan> {
  static constexpr Topic value = Topic::kFlightPlans;
};
template <>
struct TopicOf<atm::Clearance> {
  static constexpr Topic value = Topic::kClearances;
};
template <>
struct TopicOf<atm::Conflict> {
  static constexpr Topic value = Topic::kConflicts;
};
template <>
struct TopicOf<atm::Advisory> {
  static constexpr Topic value = Topic::kAdvisories;
};
template <>
struct TopicOf<atm::ServiceHealth> {
  static constexpr Topic value = Topic::kHealth;
};

/// Calls `f.template operator()<T>()` with T the plain ICD message `topic` carries (icd::Track
/// for kTracks, ...) and returns what it returns: one switch from a topic to its type for every
/// program that handles topics named at run time.
template <class F>
decltype(auto) visit_topic(Topic topic, F&& f) {
  switch (topic) {
    case Topic::kTracks:
      return f.template operator()<icd::Track>();
    case Topic::kFlightPlans:
      return f.template operator()<icd::FlightPlan>();
    case Topic::kClearances:
      return f.template operator()<icd::Clearance>();
    case Topic::kConflicts:
      return f.template operator()<icd::Conflict>();
    case Topic::kAdvisories:
      return f.template operator()<icd::Advisory>();
    case Topic::kHealth:
      break;
  }
  return f.template operator()<icd::ServiceHealth>();
}

}  // namespace atc::dds
