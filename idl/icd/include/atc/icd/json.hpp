// The JSON form of every ICD message (atc-echo's lines, atc-loop's records): field names as in
// atm.idl and in its order, enums by their IDL names, 64-bit integers as JSON integers.
#pragma once

#include <nlohmann/json.hpp>

#include "atc/icd/types.hpp"

namespace atc::icd {

nlohmann::ordered_json to_json(const Track& s);
nlohmann::ordered_json to_json(const FlightPlan& s);
nlohmann::ordered_json to_json(const Conflict& s);
nlohmann::ordered_json to_json(const Resolution& s);
nlohmann::ordered_json to_json(const Advisory& s);
nlohmann::ordered_json to_json(const Clearance& s);
nlohmann::ordered_json to_json(const ServiceHealth& s);

}  // namespace atc::icd
