// ASTERIX records written by the same edition tables that read them: fields set by what they
// mean (in their items' units), each item laid out by its length rule (fixed; extended with as
// many parts as its fields reach, FX set on all but the last; compound with the subfields set),
// the FSPEC announcing what is present; records gathered into data blocks.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "atc/surveillance/asterix_uap.hpp"

namespace atc::surveillance::asterix {

/// One record being written. Not thread-safe.
class RecordWriter {
 public:
  explicit RecordWriter(const Edition& edition) : edition_(edition) {}

  /// Sets a numeric field (kUnsigned, kSigned: in the field's unit, rounded to its LSB; kOctal:
  /// the digits' value). False (and nothing set) if the edition has no such field or the value
  /// does not fit its bits.
  bool set(Field f, double value);
  /// Sets a text field (kIcaoChars: A-Z, 0-9 and space; kAsciiChars: printable), padded with
  /// spaces. False if the edition has no such field or the text is too long or not of its set.
  bool set(Field f, std::string_view text);

  /// The record's bytes (FSPEC, then its items in FRN order).
  std::vector<std::uint8_t> bytes() const;
  /// Forgets every field set.
  void clear() { values_.clear(); }

 private:
  struct Value {
    const FieldFormat* format;
    std::uint64_t raw;
  };
  Edition edition_;
  std::vector<Value> values_;
};

/// A data block of `category` holding `records` (each a RecordWriter::bytes()); empty if it would
/// exceed a block's 65,535 bytes.
std::vector<std::uint8_t> data_block(std::uint8_t category,
                                     const std::vector<std::vector<std::uint8_t>>& records);

}  // namespace atc::surveillance::asterix
