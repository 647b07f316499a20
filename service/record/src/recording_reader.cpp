// A recording read back: checked against this build's tables when opened, its rows merged across
// tables in data time order.
#include "atc/recording/recording_reader.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "atc/icd/json.hpp"
#include "atc/recording/recording_error.hpp"
#include "sqlite_db.hpp"

namespace atc::recording {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& where,
                         const std::string& problem) {
  throw RecordingError(common::InputLocation{path, 0, where}, problem);
}

// Every column the table must have, with its type.
void check_table(const SqliteDb& db, const TableSchema& t) {
  Statement info(db, "SELECT name, type FROM pragma_table_info('" + std::string(t.table) + "')");
  std::vector<std::pair<std::string, std::string>> have;
  while (info.step()) have.emplace_back(info.text(0), info.text(1));
  if (have.empty()) refuse(db.path(), "", "no table " + std::string(t.table));
  std::vector<Column> need = t.fields;
  need.push_back({"received_ns", ColumnKind::kInteger});
  need.push_back({"disposed", ColumnKind::kInteger});
  for (const Column& c : need) {
    bool found = false;
    for (const auto& [name, type] : have) {
      if (name != c.name) continue;
      found = true;
      if (type != sql_type(c.kind)) {
        refuse(db.path(), std::string(t.table) + "." + c.name,
               "is " + type + ", not " + std::string(sql_type(c.kind)));
      }
    }
    if (!found) refuse(db.path(), std::string(t.table), "no column " + c.name);
  }
}

RunRecord read_run(const SqliteDb& db) {
  Statement s(db,
              "SELECT program, version, revision, configuration, topics, model_id, start_ns, "
              "end_ns FROM run");
  if (!s.step()) refuse(db.path(), "run", "has no row");
  RunRecord r{std::string(s.text(0)),
              std::string(s.text(1)),
              std::string(s.text(2)),
              std::string(s.text(3)),
              {},
              std::string(s.text(5)),
              s.integer(6),
              s.integer(7)};
  try {
    r.topics = nlohmann::json::parse(s.text(4)).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    refuse(db.path(), "run.topics", std::string("is not a JSON array of names: ") + e.what());
  }
  if (s.step()) refuse(db.path(), "run", "has more than one row");
  return r;
}

}  // namespace

struct RecordingReader::Impl {
  explicit Impl(const std::string& path) : db(path, SqliteDb::Mode::kReadOnly) {}
  SqliteDb db;
  RunRecord run;
};

// One table's rows in data time order, one row ahead.
struct TableRows {
  const TableSchema* table = nullptr;
  std::unique_ptr<Statement> select;
  std::optional<RecordedSample> head;
  std::int64_t head_rowid = 0;
};

struct RecordingCursor::Impl {
  const SqliteDb* db = nullptr;
  std::vector<TableRows> tables;

  // Reads the next row of `t` into its head.
  void advance(TableRows& t) const {
    t.head.reset();
    Statement& s = *t.select;
    if (!s.step()) return;
    const TableSchema& schema = *t.table;
    const int n = static_cast<int>(schema.fields.size());
    t.head_rowid = s.integer(n + 2);
    const std::string where = std::string(schema.table) + " rowid " + std::to_string(t.head_rowid);
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (int i = 0; i < n; ++i) {
      const Column& c = schema.fields[static_cast<std::size_t>(i)];
      const int type = s.type(i);
      const auto wrong = [&](std::string_view what) {
        refuse(db->path(), where, c.name + ": " + std::string(what));
      };
      switch (c.kind) {
        case ColumnKind::kInteger:
          if (type != SQLITE_INTEGER) wrong("is not an integer");
          row[c.name] = s.integer(i);
          break;
        case ColumnKind::kReal:
          if (type != SQLITE_FLOAT && type != SQLITE_INTEGER) wrong("is not a number");
          row[c.name] = s.real(i);
          break;
        case ColumnKind::kText:
          if (type != SQLITE_TEXT) wrong("is not a text");
          row[c.name] = std::string(s.text(i));
          break;
        case ColumnKind::kJson:
          if (type != SQLITE_TEXT) wrong("is not a text");
          try {
            row[c.name] = nlohmann::ordered_json::parse(s.text(i));
          } catch (const nlohmann::json::exception& e) {
            wrong(std::string("is not JSON: ") + e.what());
          }
          break;
      }
    }
    try {
      t.head = RecordedSample{message_of(schema, row),
                              row[std::string(schema.data_time)].get<std::int64_t>(), s.integer(n),
                              s.integer(n + 1) != 0};
    } catch (const icd::JsonFormError& e) {
      refuse(db->path(), where, e.what());
    }
  }
};

RecordingCursor::RecordingCursor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RecordingCursor::~RecordingCursor() = default;
RecordingCursor::RecordingCursor(RecordingCursor&&) noexcept = default;
RecordingCursor& RecordingCursor::operator=(RecordingCursor&&) noexcept = default;

std::optional<RecordedSample> RecordingCursor::next() {
  TableRows* first = nullptr;
  for (TableRows& t : impl_->tables) {
    if (!t.head) continue;
    if (first == nullptr || t.head->data_time_ns < first->head->data_time_ns ||
        (t.head->data_time_ns == first->head->data_time_ns &&
         t.head->received_ns < first->head->received_ns)) {
      first = &t;
    }
  }
  if (first == nullptr) return std::nullopt;
  std::optional<RecordedSample> out = std::move(first->head);
  impl_->advance(*first);
  return out;
}

RecordingReader::RecordingReader(const std::string& path) : impl_(std::make_unique<Impl>(path)) {
  Impl& r = *impl_;
  int format = 0;
  try {
    Statement version(r.db, "PRAGMA user_version");
    version.step();
    format = static_cast<int>(version.integer(0));
  } catch (const std::runtime_error& e) {
    refuse(path, "", std::string("is not an SQLite database: ") + e.what());
  }
  if (format != kRecordingFormat) {
    refuse(path, "",
           "is not a recording of format " + std::to_string(kRecordingFormat) +
               " (its user_version is " + std::to_string(format) + ")");
  }
  for (const TableSchema* t : all_tables()) check_table(r.db, *t);
  r.run = read_run(r.db);
}

RecordingReader::~RecordingReader() = default;

const RunRecord& RecordingReader::run() const noexcept { return impl_->run; }

namespace {

std::string window_clause(const TableSchema& t) {
  return " WHERE \"" + std::string(t.data_time) + "\" BETWEEN ?1 AND ?2";
}

void bind_window(Statement& s, const DataWindow& w) {
  s.bind(1, w.from_ns.value_or(std::numeric_limits<std::int64_t>::min()));
  s.bind(2, w.to_ns.value_or(std::numeric_limits<std::int64_t>::max()));
}

}  // namespace

std::uint64_t RecordingReader::count(const TableSchema& table, const DataWindow& window) const {
  Statement s(impl_->db, "SELECT count(*) FROM " + std::string(table.table) + window_clause(table));
  bind_window(s, window);
  s.step();
  return static_cast<std::uint64_t>(s.integer(0));
}

RecordingCursor RecordingReader::read(std::span<const TableSchema* const> tables,
                                      const DataWindow& window) const {
  auto cursor = std::make_unique<RecordingCursor::Impl>();
  cursor->db = &impl_->db;
  for (const TableSchema* t : tables) {
    std::string columns;
    for (const Column& c : t->fields) columns += "\"" + c.name + "\", ";
    TableRows rows;
    rows.table = t;
    rows.select = std::make_unique<Statement>(
        impl_->db, "SELECT " + columns + "received_ns, disposed, rowid FROM " +
                       std::string(t->table) + window_clause(*t) + " ORDER BY \"" +
                       std::string(t->data_time) + "\", rowid");
    bind_window(*rows.select, window);
    cursor->tables.push_back(std::move(rows));
  }
  for (TableRows& t : cursor->tables) cursor->advance(t);
  return RecordingCursor(std::move(cursor));
}

}  // namespace atc::recording
