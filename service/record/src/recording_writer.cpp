// A recording written row by row inside a transaction that commit() closes and reopens.
#include "atc/recording/recording_writer.hpp"

#include <algorithm>
#include <mutex>
#include <nlohmann/json.hpp>

#include "atc/common/contract.hpp"
#include "atc/common/log.hpp"
#include "sqlite_db.hpp"

namespace atc::recording {
namespace {

std::string create_sql(const TableSchema& t) {
  std::string sql = "CREATE TABLE " + std::string(t.table) + " (";
  for (const Column& c : t.fields)
    sql += "\"" + c.name + "\" " + std::string(sql_type(c.kind)) + " NOT NULL, ";
  sql += "received_ns INTEGER NOT NULL, disposed INTEGER NOT NULL) STRICT;\n";
  for (const std::string_view column : {std::string_view("received_ns"), t.data_time}) {
    sql += "CREATE INDEX " + std::string(t.table) + "_" + std::string(column) + " ON " +
           std::string(t.table) + " (\"" + std::string(column) + "\");\n";
  }
  return sql;
}

std::string insert_sql(const TableSchema& t) {
  std::string names;
  std::string values;
  for (std::size_t i = 0; i < t.fields.size() + 2; ++i) {
    names += i < t.fields.size() ? "\"" + t.fields[i].name + "\", " : "";
    values += (i == 0 ? "?" : ", ?") + std::to_string(i + 1);
  }
  return "INSERT INTO " + std::string(t.table) + " (" + names + "received_ns, disposed) VALUES (" +
         values + ")";
}

void bind_field(Statement& s, int i, ColumnKind kind, const nlohmann::ordered_json& v) {
  switch (kind) {
    case ColumnKind::kInteger:
      s.bind(i, v.is_boolean() ? std::int64_t{v.get<bool>() ? 1 : 0} : v.get<std::int64_t>());
      return;
    case ColumnKind::kReal:
      s.bind(i, v.get<double>());
      return;
    case ColumnKind::kText:
      s.bind(i, std::string_view(v.get_ref<const std::string&>()));
      return;
    case ColumnKind::kJson:
      s.bind(i, std::string_view(v.dump()));
      return;
  }
}

// The model a sample names, if it is one that says which model the service runs.
std::string_view model_named_by(const Message& m) {
  if (const auto* a = std::get_if<icd::Advisory>(&m)) return a->model_id;
  if (const auto* h = std::get_if<icd::ServiceHealth>(&m)) return h->model_id;
  return {};
}

}  // namespace

struct RecordingWriter::Impl {
  Impl(const std::string& path) : db(path, SqliteDb::Mode::kCreate) {}

  SqliteDb db;
  std::vector<std::unique_ptr<Statement>> inserts;  ///< per table, all_tables() order
  std::unique_ptr<Statement> update_run;
  mutable std::mutex mutex;
  std::vector<std::uint64_t> pending;
  std::vector<std::uint64_t> committed;
  std::string model_id;
};

RecordingWriter::RecordingWriter(const std::string& path, const RunInfo& run)
    : impl_(std::make_unique<Impl>(path)) {
  Impl& w = *impl_;
  std::string sql = "PRAGMA journal_mode=WAL;\nPRAGMA synchronous=NORMAL;\nPRAGMA user_version=" +
                    std::to_string(kRecordingFormat) +
                    ";\nCREATE TABLE run (program TEXT NOT NULL, version TEXT NOT NULL, revision "
                    "TEXT NOT NULL, configuration TEXT NOT NULL, topics TEXT NOT NULL, model_id "
                    "TEXT NOT NULL, start_ns INTEGER NOT NULL, end_ns INTEGER NOT NULL) STRICT;\n";
  for (const TableSchema* t : all_tables()) sql += create_sql(*t);
  w.db.exec(sql);
  {
    Statement insert_run(w.db,
                         "INSERT INTO run (program, version, revision, configuration, topics, "
                         "model_id, start_ns, end_ns) VALUES (?1, ?2, ?3, ?4, ?5, '', ?6, ?6)");
    insert_run.bind(1, std::string_view(run.program));
    insert_run.bind(2, std::string_view(run.version));
    insert_run.bind(3, std::string_view(run.revision));
    insert_run.bind(4, std::string_view(run.configuration));
    insert_run.bind(5, std::string_view(nlohmann::json(run.topics).dump()));
    insert_run.bind(6, run.start_ns);
    insert_run.step();
  }
  for (const TableSchema* t : all_tables())
    w.inserts.push_back(std::make_unique<Statement>(w.db, insert_sql(*t)));
  w.update_run = std::make_unique<Statement>(w.db, "UPDATE run SET end_ns = ?1, model_id = ?2");
  w.pending.assign(w.inserts.size(), 0);
  w.committed.assign(w.inserts.size(), 0);
  w.db.exec("BEGIN");
}

RecordingWriter::~RecordingWriter() {
  try {
    const std::lock_guard lock(impl_->mutex);
    impl_->db.exec("COMMIT");
  } catch (const std::exception& e) {
    common::log_error("{}", e.what());
  }
}

void RecordingWriter::append(const Message& m, std::int64_t received_ns, bool disposed) {
  const std::size_t table = m.index();
  const TableSchema& t = *all_tables()[table];
  const nlohmann::ordered_json row = row_of(m);
  const std::lock_guard lock(impl_->mutex);
  Impl& w = *impl_;
  if (w.model_id.empty()) w.model_id = model_named_by(m);
  Statement& s = *w.inserts[table];
  int i = 1;
  for (const Column& c : t.fields) bind_field(s, i++, c.kind, row[c.name]);
  s.bind(i++, received_ns);
  s.bind(i, std::int64_t{disposed ? 1 : 0});
  s.step();
  s.reset();
  ++w.pending[table];
}

void RecordingWriter::commit(std::int64_t now_ns) {
  const std::lock_guard lock(impl_->mutex);
  Impl& w = *impl_;
  w.update_run->bind(1, now_ns);
  w.update_run->bind(2, std::string_view(w.model_id));
  w.update_run->step();
  w.update_run->reset();
  w.db.exec("COMMIT");
  w.db.exec("BEGIN");
  for (std::size_t i = 0; i < w.pending.size(); ++i) {
    w.committed[i] += w.pending[i];
    w.pending[i] = 0;
  }
}

std::uint64_t RecordingWriter::rows_committed(const TableSchema& table) const {
  const std::vector<const TableSchema*> tables = all_tables();
  const auto at = std::find(tables.begin(), tables.end(), &table);
  if (at == tables.end()) common::contract_failure("rows_committed", "not one of all_tables()");
  const std::lock_guard lock(impl_->mutex);
  return impl_->committed[static_cast<std::size_t>(at - tables.begin())];
}

}  // namespace atc::recording
