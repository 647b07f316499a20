// The ICD's topic table.
#include "atc/dds/topics.hpp"

namespace atc::dds {

std::string_view topic_name(Topic topic) noexcept {
  switch (topic) {
    case Topic::kTracks:
      return "atm/tracks";
    case Topic::kFlightPlans:
      return "atm/flight_plans";
    case Topic::kClearances:
      return "atm/clearances";
    case Topic::kConflicts:
      return "atm/conflicts";
    case Topic::kAdvisories:
      return "atm/advisories";
    case Topic::kHealth:
      return "atm/health";
  }
  return "";
}

std::string_view type_name(Topic topic) noexcept {
  switch (topic) {
    case Topic::kTracks:
      return "atm::Track";
    case Topic::kFlightPlans:
      return "atm::FlightPlan";
    case Topic::kClearances:
      return "atm::Clearance";
    case Topic::kConflicts:
      return "atm::Conflict";
    case Topic::kAdvisories:
      return "atm::Advisory";
    case Topic::kHealth:
      return "atm::ServiceHealth";
  }
  return "";
}

TopicQos topic_qos(Topic topic) noexcept {
  switch (topic) {
    case Topic::kTracks:
    case Topic::kHealth:
      return TopicQos{.reliable = false, .transient_local = false};
    case Topic::kFlightPlans:
    case Topic::kClearances:
    case Topic::kConflicts:
    case Topic::kAdvisories:
      return TopicQos{.reliable = true, .transient_local = true};
  }
  return {};
}

std::string known_topic_names() {
  std::string out;
  for (const Topic t : kAllTopics) out += (out.empty() ? "" : ", ") + std::string(topic_name(t));
  return out;
}

std::optional<Topic> topic_from_name(std::string_view name) noexcept {
  for (Topic t : kAllTopics) {
    if (topic_name(t) == name) {
      return t;
    }
  }
  return std::nullopt;
}

}  // namespace atc::dds
