// --topics LIST of atc-record and atc-replay: comma-separated ICD topic names.
#pragma once

#include <string>
#include <vector>

#include "atc/dds/topics.hpp"

namespace atc::service::record {

/// The topics of "atm/tracks,atm/flight_plans", in the ICD's order, each once. Throws
/// common::UsageError naming an unknown topic (and the known ones) or an empty list.
std::vector<dds::Topic> parse_topic_list(const std::string& list);

}  // namespace atc::service::record
