// A thin owner of one SQLite connection and its prepared statements; every error names the file.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace atc::recording {

/// One connection. Not thread safe: its owner serialises the calls.
class SqliteDb {
 public:
  enum class Mode { kCreate, kReadOnly };
  /// Opens `path`: kCreate makes a new file (throws RecordingError if it exists or cannot be
  /// made), kReadOnly opens an existing one (RecordingError if it cannot).
  SqliteDb(const std::string& path, Mode mode);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  /// Runs SQL statements that return no rows. Throws std::runtime_error naming the file.
  void exec(const std::string& sql);
  /// Throws std::runtime_error "FILE: WHAT: SQLite's message" for the last failed call.
  [[noreturn]] void fail(std::string_view what) const;

  sqlite3* handle() const noexcept { return db_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

/// One prepared statement of a connection. Not thread safe.
class Statement {
 public:
  Statement(const SqliteDb& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// Binds parameter `i` (1-based).
  void bind(int i, std::int64_t v);
  void bind(int i, double v);
  void bind(int i, std::string_view v);
  /// Steps once: true while a row is ready, false when done. Throws std::runtime_error.
  bool step();
  /// Ready for the next binding and step.
  void reset();

  /// Column `i` (0-based) of the current row.
  int type(int i) const { return sqlite3_column_type(stmt_, i); }
  std::int64_t integer(int i) const { return sqlite3_column_int64(stmt_, i); }
  double real(int i) const { return sqlite3_column_double(stmt_, i); }
  std::string_view text(int i) const;

 private:
  const SqliteDb& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace atc::recording
