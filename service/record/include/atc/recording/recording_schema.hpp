// The recording's tables (docs/ICD.md "Recording"): one per ICD topic, its columns the message's
// fields in IDL order (a nested struct or a sequence as JSON text), then received_ns and
// disposed; and the row form of a message, both ways.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "atc/icd/types.hpp"

namespace atc::recording {

/// The recording format this build writes and reads (SQLite's user_version of the file).
inline constexpr int kRecordingFormat = 1;

/// How a column is stored (SQLite STRICT types; kJson is TEXT holding JSON).
enum class ColumnKind { kInteger, kReal, kText, kJson };

/// The column's SQLite STRICT type: "INTEGER", "REAL" or "TEXT".
std::string_view sql_type(ColumnKind kind);

struct Column {
  std::string name;  ///< the IDL field's name
  ColumnKind kind = ColumnKind::kText;
};

/// One topic's table.
struct TableSchema {
  std::string_view table;      ///< "tracks"
  std::string_view topic;      ///< "atm/tracks"
  std::string_view data_time;  ///< the column holding the message's data time ("time_ns")
  std::vector<Column> fields;  ///< the message's fields, in IDL order
};

/// Every ICD message that has a topic, in the order of all_tables() (a test holds them to it).
using Message = std::variant<icd::Track, icd::FlightPlan, icd::Clearance, icd::Conflict,
                             icd::Advisory, icd::ServiceHealth>;

/// The table of message type T (one of Message's). Thread safe (built once).
template <class T>
const TableSchema& table_schema();

/// Every table, in the ICD's topic order.
std::vector<const TableSchema*> all_tables();

/// The table called `name` ("tracks") or whose topic is `name` ("atm/tracks"); nullptr if none.
const TableSchema* find_table(std::string_view name);

/// The message's data time (its table's data_time column), ns.
std::int64_t data_time_of(const Message& m);

/// The message as its row's field values (to_json's object: one value per field, in order).
nlohmann::ordered_json row_of(const Message& m);

/// The message of `table` from its row's field values. Throws icd::JsonFormError naming the
/// field.
Message message_of(const TableSchema& table, const nlohmann::ordered_json& row);

}  // namespace atc::recording
