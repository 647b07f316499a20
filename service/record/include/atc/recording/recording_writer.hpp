// Writes a new recording (docs/ICD.md "Recording"): every table, the rows appended, committed in
// batches, and the run's row.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "atc/recording/recording_schema.hpp"

namespace atc::recording {

/// What the `run` table says of the program that wrote the recording.
struct RunInfo {
  std::string program;              ///< "atc-record"
  std::string version;              ///< "0.9.0"
  std::string revision;             ///< the git revision it was built from
  std::string configuration;        ///< its options, JSON text
  std::vector<std::string> topics;  ///< the topics recorded ("atm/tracks", ...)
  std::int64_t start_ns = 0;        ///< wall clock, ns since the Unix epoch
};

/// A recording being written. Creates the file (refusing one that exists) with every table of
/// the ICD (those not recorded stay empty; run.topics says which were), in WAL mode. Rows go
/// into an open transaction and are in the file from the next commit(); after a crash the file
/// holds everything up to the last commit. Thread safe.
class RecordingWriter {
 public:
  /// Throws RecordingError when the file exists or cannot be created, std::runtime_error on any
  /// other SQLite failure.
  RecordingWriter(const std::string& path, const RunInfo& run);
  /// Commits what is pending (errors are logged, never thrown).
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Adds one sample as a row (`disposed`: the instance was disposed or unregistered; the row
  /// then holds its last sample). The first advisory or health sample that names a model sets
  /// run.model_id. Throws std::runtime_error on an SQLite failure (a full disk).
  void append(const Message& m, std::int64_t received_ns, bool disposed);
  /// Commits the rows appended so far and sets run.end_ns to `now_ns`. Throws
  /// std::runtime_error on an SQLite failure.
  void commit(std::int64_t now_ns);
  /// Rows of `table` committed so far.
  std::uint64_t rows_committed(const TableSchema& table) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::recording
