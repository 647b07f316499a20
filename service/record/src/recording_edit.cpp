// An existing recording edited in one transaction, and its extra tables read back.
#include "atc/recording/recording_edit.hpp"

#include <algorithm>
#include <limits>
#include <string_view>

#include "atc/common/contract.hpp"
#include "atc/common/log.hpp"
#include "atc/recording/recording_error.hpp"
#include "sqlite_db.hpp"

namespace atc::recording {
namespace {

std::string sql_name(std::string_view name) { return "\"" + std::string(name) + "\""; }

/// The columns of table `name` in the file; empty if there is no such table.
std::vector<std::string> columns_of(const SqliteDb& db, const std::string& name) {
  Statement info(db, "SELECT name FROM pragma_table_info(?1)");
  info.bind(1, std::string_view(name));
  std::vector<std::string> have;
  while (info.step()) have.emplace_back(info.text(0));
  return have;
}

void check_kinds(const ExtraTable& table) {
  for (const Column& c : table.columns)
    if (c.kind == ColumnKind::kJson)
      common::contract_failure("atc::recording extra table", "a kJson column: " + c.name);
}

/// The SQL of `copy`'s INSERT ... SELECT: the copy's identity bound as ?1 (track_id), ?2
/// (callsign), ?3 (icao24), the shift as ?4, the original and its window as ?5, ?6, ?7.
std::string track_copy_sql() {
  const TableSchema& t = table_schema<icd::Track>();
  std::string names, values;
  int replaced = 0;
  for (const Column& c : t.fields) {
    names += sql_name(c.name) + ", ";
    if (c.name == "track_id" || c.name == "callsign" || c.name == "icao24") {
      values += c.name == "track_id" ? "?1, " : c.name == "callsign" ? "?2, " : "?3, ";
      ++replaced;
    } else if (c.name == t.data_time) {
      values += sql_name(c.name) + " + ?4, ";
      ++replaced;
    } else {
      values += sql_name(c.name) + ", ";
    }
  }
  // A field renamed in the IDL would otherwise be copied unchanged: the copy would carry the
  // original's identity or time.
  if (replaced != 4)
    common::contract_failure("atc::recording track copy", "the tracks table lost a field it sets");
  const std::string table(t.table), time = sql_name(t.data_time);
  return "INSERT INTO " + table + " (" + names + "received_ns, disposed) SELECT " + values +
         "received_ns + ?4, disposed FROM " + table + " WHERE \"track_id\" = ?5 AND " + time +
         " BETWEEN ?6 AND ?7 ORDER BY " + time + ", rowid";
}

}  // namespace

struct RecordingEditor::Impl {
  // RecordingReader's mode opens read-write where the file allows it (sqlite_db.hpp); the
  // constructor refuses a connection that could not.
  explicit Impl(const std::string& path) : db(path, SqliteDb::Mode::kReadOnly) {}
  SqliteDb db;
  bool committed = false;
};

RecordingEditor::RecordingEditor(const std::string& path) {
  { const RecordingReader is_a_recording(path); }  // checked, and closed again
  impl_ = std::make_unique<Impl>(path);
  if (sqlite3_db_readonly(impl_->db.handle(), "main") != 0)
    throw RecordingError(common::InputLocation{path, 0, ""}, "cannot be written");
  // The write lock now, not at the first row: a recorder still writing the file is found here.
  impl_->db.exec("BEGIN IMMEDIATE");
}

RecordingEditor::~RecordingEditor() {
  if (impl_->committed) return;
  try {
    impl_->db.exec("ROLLBACK");
  } catch (const std::exception& e) {
    common::log_error("{}", e.what());
  }
}

std::uint64_t RecordingEditor::append_track_copy(const TrackCopy& copy) {
  if (impl_->committed) common::contract_failure("RecordingEditor", "changed after commit()");
  Statement s(impl_->db, track_copy_sql());
  s.bind(1, std::string_view(copy.track_id));
  s.bind(2, std::string_view(copy.callsign));
  s.bind(3, static_cast<std::int64_t>(copy.icao24));
  s.bind(4, copy.shift_ns);
  s.bind(5, std::string_view(copy.original_track_id));
  s.bind(6, copy.original_window.from_ns.value_or(std::numeric_limits<std::int64_t>::min()));
  s.bind(7, copy.original_window.to_ns.value_or(std::numeric_limits<std::int64_t>::max()));
  s.step();
  return static_cast<std::uint64_t>(sqlite3_changes64(impl_->db.handle()));
}

void RecordingEditor::create_table(const ExtraTable& table) {
  if (impl_->committed) common::contract_failure("RecordingEditor", "changed after commit()");
  check_kinds(table);
  if (!columns_of(impl_->db, table.name).empty())
    throw RecordingError(common::InputLocation{impl_->db.path(), 0, table.name},
                         "the recording has this table already");
  std::string sql = "CREATE TABLE " + sql_name(table.name) + " (";
  for (std::size_t i = 0; i < table.columns.size(); ++i)
    sql += (i == 0 ? "" : ", ") + sql_name(table.columns[i].name) + " " +
           std::string(sql_type(table.columns[i].kind)) + " NOT NULL";
  impl_->db.exec(sql + ") STRICT");
}

void RecordingEditor::append_row(const ExtraTable& table, const ExtraRow& row) {
  if (impl_->committed) common::contract_failure("RecordingEditor", "changed after commit()");
  if (row.size() != table.columns.size())
    common::contract_failure("RecordingEditor::append_row", "not one value per column");
  std::string names, values;
  for (std::size_t i = 0; i < row.size(); ++i) {
    names += (i == 0 ? "" : ", ") + sql_name(table.columns[i].name);
    values += (i == 0 ? "?" : ", ?") + std::to_string(i + 1);
  }
  Statement s(impl_->db,
              "INSERT INTO " + sql_name(table.name) + " (" + names + ") VALUES (" + values + ")");
  for (std::size_t i = 0; i < row.size(); ++i)
    std::visit([&](const auto& v) { s.bind(static_cast<int>(i + 1), v); }, row[i]);
  s.step();
}

void RecordingEditor::commit() {
  if (impl_->committed) common::contract_failure("RecordingEditor", "committed twice");
  impl_->db.exec("COMMIT");
  impl_->committed = true;
}

std::optional<std::vector<ExtraRow>> read_extra_table(const std::string& path,
                                                      const ExtraTable& table) {
  check_kinds(table);
  { const RecordingReader is_a_recording(path); }  // checked, and closed again
  const SqliteDb db(path, SqliteDb::Mode::kReadOnly);
  const std::vector<std::string> have = columns_of(db, table.name);
  if (have.empty()) return std::nullopt;
  std::string names;
  for (const Column& c : table.columns) {
    if (std::find(have.begin(), have.end(), c.name) == have.end())
      throw RecordingError(common::InputLocation{path, 0, table.name}, "no column " + c.name);
    names += (names.empty() ? "" : ", ") + sql_name(c.name);
  }
  Statement s(db, "SELECT " + names + ", rowid FROM " + sql_name(table.name) + " ORDER BY rowid");
  std::vector<ExtraRow> rows;
  const int n = static_cast<int>(table.columns.size());
  while (s.step()) {
    ExtraRow& row = rows.emplace_back();
    for (int i = 0; i < n; ++i) {
      const Column& c = table.columns[static_cast<std::size_t>(i)];
      const int want = c.kind == ColumnKind::kInteger ? SQLITE_INTEGER
                       : c.kind == ColumnKind::kReal  ? SQLITE_FLOAT
                                                      : SQLITE_TEXT;
      if (s.type(i) != want)
        throw RecordingError(
            common::InputLocation{
                path, 0, table.name + " rowid " + std::to_string(s.integer(n)) + "." + c.name},
            "is not " + std::string(sql_type(c.kind)));
      if (c.kind == ColumnKind::kInteger)
        row.emplace_back(s.integer(i));
      else if (c.kind == ColumnKind::kReal)
        row.emplace_back(s.real(i));
      else
        row.emplace_back(std::string(s.text(i)));
    }
  }
  return rows;
}

}  // namespace atc::recording
