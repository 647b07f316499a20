// Reads a recording (docs/ICD.md "Recording"): its run, and the rows of chosen tables in a
// window of data time, merged in data time order.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "atc/recording/recording_schema.hpp"

namespace atc::recording {

/// The `run` table's row.
struct RunRecord {
  std::string program;
  std::string version;
  std::string revision;
  std::string configuration;        ///< JSON text
  std::vector<std::string> topics;  ///< the topics that were recorded
  std::string model_id;             ///< "" if no advisory or health sample named one
  std::int64_t start_ns = 0;        ///< wall clock
  std::int64_t end_ns = 0;          ///< wall clock of the last commit
};

/// One row: the sample, its data time, when the recorder received it, and whether it was a
/// dispose (or unregister) of the instance whose last sample it holds.
struct RecordedSample {
  Message message;
  std::int64_t data_time_ns = 0;
  std::int64_t received_ns = 0;
  bool disposed = false;
};

/// A window of data time; either end open.
struct DataWindow {
  std::optional<std::int64_t> from_ns;  ///< inclusive
  std::optional<std::int64_t> to_ns;    ///< inclusive
};

/// Rows of some tables in data time order (ties: the order they were recorded in), read as they
/// are needed. Not thread safe.
class RecordingCursor {
 public:
  ~RecordingCursor();
  RecordingCursor(RecordingCursor&&) noexcept;
  RecordingCursor& operator=(RecordingCursor&&) noexcept;

  /// The next row, or nullopt after the last. Throws RecordingError naming the table, the row
  /// and the field whose value does not fit (a NULL, a text where a number belongs, bad JSON).
  std::optional<RecordedSample> next();

 private:
  friend class RecordingReader;
  struct Impl;
  explicit RecordingCursor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// An open recording. The file may be being written (WAL): what is committed is read.
class RecordingReader {
 public:
  /// Opens `path` and checks that it is a recording this build reads: its format version, its
  /// run row, every table with every column. Throws RecordingError naming what is wrong.
  explicit RecordingReader(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  const RunRecord& run() const noexcept;
  /// Rows of `table` in the window.
  std::uint64_t count(const TableSchema& table, const DataWindow& window) const;
  /// The rows of `tables` in the window. The cursor must not outlive the reader.
  RecordingCursor read(std::span<const TableSchema* const> tables, const DataWindow& window) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace atc::recording
