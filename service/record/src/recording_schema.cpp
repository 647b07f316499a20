// The recording's tables, their columns taken from the ICD messages' JSON form (atc/icd/json.hpp)
// so that the names and order are the IDL's in one place.
#include "atc/recording/recording_schema.hpp"

#include "atc/common/contract.hpp"
#include "atc/icd/json.hpp"

namespace atc::recording {
namespace {

template <class T>
std::vector<Column> fields_of() {
  std::vector<Column> out;
  const nlohmann::ordered_json fields = icd::to_json(T{});
  for (const auto& [key, value] : fields.items()) {
    ColumnKind kind = ColumnKind::kJson;
    if (value.is_number_float()) {
      kind = ColumnKind::kReal;
    } else if (value.is_number() || value.is_boolean()) {
      kind = ColumnKind::kInteger;
    } else if (value.is_string()) {
      kind = ColumnKind::kText;
    }
    out.push_back({key, kind});
  }
  return out;
}

template <class T>
TableSchema schema(std::string_view table, std::string_view topic, std::string_view data_time) {
  return {table, topic, data_time, fields_of<T>()};
}

template <class T>
bool is(const TableSchema& table) {
  return &table == &table_schema<T>();
}

}  // namespace

std::string_view sql_type(ColumnKind kind) {
  return kind == ColumnKind::kInteger ? "INTEGER" : kind == ColumnKind::kReal ? "REAL" : "TEXT";
}

template <>
const TableSchema& table_schema<icd::Track>() {
  static const TableSchema s = schema<icd::Track>("tracks", "atm/tracks", "time_ns");
  return s;
}
template <>
const TableSchema& table_schema<icd::FlightPlan>() {
  static const TableSchema s =
      schema<icd::FlightPlan>("flight_plans", "atm/flight_plans", "time_ns");
  return s;
}
template <>
const TableSchema& table_schema<icd::Clearance>() {
  static const TableSchema s =
      schema<icd::Clearance>("clearances", "atm/clearances", "issued_time_ns");
  return s;
}
template <>
const TableSchema& table_schema<icd::Conflict>() {
  static const TableSchema s =
      schema<icd::Conflict>("conflicts", "atm/conflicts", "detected_time_ns");
  return s;
}
template <>
const TableSchema& table_schema<icd::Advisory>() {
  static const TableSchema s = schema<icd::Advisory>("advisories", "atm/advisories", "time_ns");
  return s;
}
template <>
const TableSchema& table_schema<icd::ServiceHealth>() {
  static const TableSchema s = schema<icd::ServiceHealth>("health", "atm/health", "data_time_ns");
  return s;
}

std::int64_t data_time_of(const Message& m) {
  struct DataTime {
    std::int64_t operator()(const icd::Track& t) const { return t.time_ns; }
    std::int64_t operator()(const icd::FlightPlan& p) const { return p.time_ns; }
    std::int64_t operator()(const icd::Clearance& c) const { return c.issued_time_ns; }
    std::int64_t operator()(const icd::Conflict& c) const { return c.detected_time_ns; }
    std::int64_t operator()(const icd::Advisory& a) const { return a.time_ns; }
    std::int64_t operator()(const icd::ServiceHealth& h) const { return h.data_time_ns; }
  };
  return std::visit(DataTime{}, m);
}

std::vector<const TableSchema*> all_tables() {
  return {&table_schema<icd::Track>(),     &table_schema<icd::FlightPlan>(),
          &table_schema<icd::Clearance>(), &table_schema<icd::Conflict>(),
          &table_schema<icd::Advisory>(),  &table_schema<icd::ServiceHealth>()};
}

const TableSchema* find_table(std::string_view name) {
  for (const TableSchema* t : all_tables())
    if (t->table == name || t->topic == name) return t;
  return nullptr;
}

nlohmann::ordered_json row_of(const Message& m) {
  return std::visit([](const auto& s) { return icd::to_json(s); }, m);
}

Message message_of(const TableSchema& table, const nlohmann::ordered_json& row) {
  if (is<icd::Track>(table)) return icd::from_json<icd::Track>(row);
  if (is<icd::FlightPlan>(table)) return icd::from_json<icd::FlightPlan>(row);
  if (is<icd::Clearance>(table)) return icd::from_json<icd::Clearance>(row);
  if (is<icd::Conflict>(table)) return icd::from_json<icd::Conflict>(row);
  if (is<icd::Advisory>(table)) return icd::from_json<icd::Advisory>(row);
  if (is<icd::ServiceHealth>(table)) return icd::from_json<icd::ServiceHealth>(row);
  common::contract_failure("message_of", "a table that is not one of all_tables()");
}

}  // namespace atc::recording
