// Edits an existing recording (docs/ICD.md "Recording"): a track's rows copied under another
// identity and shifted in time, and tables beyond the topics' (atc-shadow's `shifted`) made,
// filled and read back.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "atc/recording/recording_reader.hpp"
#include "atc/recording/recording_schema.hpp"

namespace atc::recording {

/// A table beside the topics' tables: STRICT, every column NOT NULL, without received_ns and
/// disposed (its rows are no samples received).
struct ExtraTable {
  std::string name;
  std::vector<Column> columns;  ///< kInteger, kReal or kText (no kJson)
};

/// One value of an extra table's row, of its column's kind: kInteger, kReal, kText in that order.
using ExtraValue = std::variant<std::int64_t, double, std::string>;
/// One row of an extra table: one value per column, in the table's column order.
using ExtraRow = std::vector<ExtraValue>;

/// The recorded rows of one track copied under another identity, shifted in time.
struct TrackCopy {
  std::string original_track_id;
  DataWindow original_window;  ///< the original's rows whose time_ns is in it, disposes included
  std::int64_t shift_ns = 0;   ///< added to each row's time_ns and received_ns
  std::string track_id;        ///< the copy's (within the IDL's bound)
  std::string callsign;        ///< the copy's (within the IDL's bound)
  std::uint32_t icao24 = 0;    ///< the copy's
};

/// One edit of a recording that is not being written (atc-record has finished with it): every
/// change goes into one transaction, in the file from commit(), none of it if the editor is
/// destroyed first, so that a reader never sees half an edit. Not thread safe.
class RecordingEditor {
 public:
  /// Opens `path`, checked as RecordingReader checks it, for writing. Throws RecordingError when
  /// it is not a recording or cannot be written, std::runtime_error when another connection
  /// holds its write lock.
  explicit RecordingEditor(const std::string& path);
  /// Rolls back what was not committed (errors are logged, never thrown).
  ~RecordingEditor();
  RecordingEditor(const RecordingEditor&) = delete;
  RecordingEditor& operator=(const RecordingEditor&) = delete;

  /// Appends to `tracks` a copy of each row of copy.original_track_id whose time_ns is in
  /// copy.original_window, in data time order: track_id, callsign and icao24 the copy's, time_ns
  /// and received_ns moved by copy.shift_ns, every other column as recorded. Returns the rows
  /// added. Throws std::runtime_error on an SQLite failure.
  std::uint64_t append_track_copy(const TrackCopy& copy);
  /// Makes `table`. Throws RecordingError when the recording has a table of that name already.
  void create_table(const ExtraTable& table);
  /// Appends one row to `table` (made by create_table() or already in the file). Throws
  /// std::runtime_error when a value is not of its column's type (the table is STRICT).
  void append_row(const ExtraTable& table, const ExtraRow& row);
  /// Commits the edit; the editor takes no change after it. Throws std::runtime_error.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The rows of `table` in the recording `path`, in the order appended; nullopt when the
/// recording has no table of that name. Throws RecordingError when `path` is not a recording, or
/// its table lacks one of the columns or holds a value not of its column's kind.
std::optional<std::vector<ExtraRow>> read_extra_table(const std::string& path,
                                                      const ExtraTable& table);

}  // namespace atc::recording
