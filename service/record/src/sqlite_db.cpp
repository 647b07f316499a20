// SQLite connections and statements with errors that name the file.
#include "sqlite_db.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "atc/recording/recording_error.hpp"

namespace atc::recording {

SqliteDb::SqliteDb(const std::string& path, Mode mode) : path_(path) {
  if (mode == Mode::kCreate) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      throw RecordingError(common::InputLocation{path, 0, ""},
                           "exists: a recording is written to a new file");
    }
  } else if (!std::filesystem::is_regular_file(path)) {
    throw RecordingError(common::InputLocation{path, 0, ""}, "no such file");
  }
  // A reader opens for writing where it may, so that SQLite can recover the write-ahead log of
  // a recorder that was killed; it writes nothing itself.
  const int first =
      mode == Mode::kCreate ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE : SQLITE_OPEN_READWRITE;
  std::string why;
  for (const int flags : {first, SQLITE_OPEN_READONLY}) {
    if (sqlite3_open_v2(path.c_str(), &db_, flags | SQLITE_OPEN_NOMUTEX, nullptr) == SQLITE_OK) {
      sqlite3_extended_result_codes(db_, 1);
      return;
    }
    why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    if (mode == Mode::kCreate) break;
  }
  throw RecordingError(common::InputLocation{path, 0, ""}, "cannot open: " + why);
}

SqliteDb::~SqliteDb() { sqlite3_close_v2(db_); }

void SqliteDb::exec(const std::string& sql) {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) fail(sql);
}

void SqliteDb::fail(std::string_view what) const {
  throw std::runtime_error(path_ + ": " + std::string(what) + ": " + sqlite3_errmsg(db_));
}

Statement::Statement(const SqliteDb& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v3(db.handle(), sql.c_str(), static_cast<int>(sql.size()),
                         SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr) != SQLITE_OK) {
    db.fail(sql);
  }
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) db_.fail("bind");
}

void Statement::bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) db_.fail("bind");
}

void Statement::bind(int i, std::string_view v) {
  // An empty view may have no data: bind an empty text, never NULL.
  const char* data = v.data() == nullptr ? "" : v.data();
  if (sqlite3_bind_text64(stmt_, i, data, v.size(), SQLITE_TRANSIENT, SQLITE_UTF8) != SQLITE_OK) {
    db_.fail("bind");
  }
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.fail(sqlite3_sql(stmt_));
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::string_view Statement::text(int i) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
  return p == nullptr
             ? std::string_view()
             : std::string_view(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)));
}

}  // namespace atc::recording
