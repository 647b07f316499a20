// The JSON form of every ICD message (atc-echo's lines, atc-loop's records, a recording's nested
// columns): field names as in atm.idl and in its order, enums by their IDL names, 64-bit integers
// as JSON integers; and back.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "atc/icd/types.hpp"

namespace atc::icd {

nlohmann::ordered_json to_json(const Track& s);
nlohmann::ordered_json to_json(const FlightPlan& s);
nlohmann::ordered_json to_json(const Conflict& s);
nlohmann::ordered_json to_json(const Resolution& s);
nlohmann::ordered_json to_json(const Advisory& s);
nlohmann::ordered_json to_json(const Clearance& s);
nlohmann::ordered_json to_json(const ServiceHealth& s);

/// A JSON value that is not the form to_json writes; what() names the field ("ranked[2].kind").
class JsonFormError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The message (Track, ..., ServiceHealth, Resolution) of a JSON object in the form to_json
/// writes: every field and no other, integers in their field's range, enums by their IDL names.
/// The ICD's bounds and validity limits are not checked here (writers and readers do). Throws
/// JsonFormError naming the field and what is wrong with it.
template <class T>
T from_json(const nlohmann::ordered_json& j);

template <>
Track from_json(const nlohmann::ordered_json& j);
template <>
FlightPlan from_json(const nlohmann::ordered_json& j);
template <>
Conflict from_json(const nlohmann::ordered_json& j);
template <>
Resolution from_json(const nlohmann::ordered_json& j);
template <>
Advisory from_json(const nlohmann::ordered_json& j);
template <>
Clearance from_json(const nlohmann::ordered_json& j);
template <>
ServiceHealth from_json(const nlohmann::ordered_json& j);

}  // namespace atc::icd
