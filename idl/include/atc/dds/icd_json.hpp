// The JSON form of every ICD sample (atc-echo's lines, atc-loop's records): field names as in
// atm.idl and in its order, enums by their IDL names, 64-bit integers as JSON integers.
#pragma once

#include <nlohmann/json.hpp>

namespace atm {
class Track;
class FlightPlan;
class Conflict;
class Resolution;
class Advisory;
class Clearance;
class ServiceHealth;
}  // namespace atm

namespace atc::dds {

nlohmann::ordered_json to_json(const atm::Track& s);
nlohmann::ordered_json to_json(const atm::FlightPlan& s);
nlohmann::ordered_json to_json(const atm::Conflict& s);
nlohmann::ordered_json to_json(const atm::Resolution& s);
nlohmann::ordered_json to_json(const atm::Advisory& s);
nlohmann::ordered_json to_json(const atm::Clearance& s);
nlohmann::ordered_json to_json(const atm::ServiceHealth& s);

}  // namespace atc::dds
