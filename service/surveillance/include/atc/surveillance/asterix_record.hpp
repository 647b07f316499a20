// ASTERIX data blocks and records, read by an edition's UAP: a datagram holds data blocks (CAT,
// a two-byte LEN, records), a block holds records (an FSPEC, then the items it announces, each
// delimited by its length rule). A record's fields are read from its items by the edition's
// field table. Nothing here allocates per record; nothing throws.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "atc/surveillance/asterix_uap.hpp"

namespace atc::surveillance::asterix {

/// What was wrong with a block or a record.
enum class Malformed : std::uint8_t {
  kNone,
  kShortBlock,    ///< fewer than 3 bytes left for a block header, or a LEN below 3
  kBlockPastEnd,  ///< a LEN pointing past the end of the datagram
  kFspecRunsOn,   ///< an FSPEC whose FX bits run past the UAP or the block
  kSpareItem,     ///< an FSPEC bit set for a spare FRN (or a spare subfield of a compound item)
  kItemPastEnd,   ///< an item (or its repetition count, length or subfields) past the block
  kExplicitZero,  ///< an explicit-length item whose length byte is 0
};

/// The name of what was wrong, for logs.
const char* malformed_name(Malformed m);

/// One data block: its category and its records' bytes.
struct Block {
  std::uint8_t category = 0;
  std::span<const std::uint8_t> records;
};

/// Reads a datagram's data blocks one by one.
class BlockReader {
 public:
  explicit BlockReader(std::span<const std::uint8_t> datagram) : bytes_(datagram) {}
  /// The next block, or nullopt at the end (then error() says whether the end was clean: a block
  /// whose header or length is wrong ends the datagram, since nothing after it can be delimited).
  std::optional<Block> next() noexcept;
  Malformed error() const { return error_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  Malformed error_ = Malformed::kNone;
};

/// The largest FSPEC read: 8 bytes, 56 FRNs (every UAP here has fewer).
inline constexpr std::size_t kMaxFrns = 56;

/// One record: where each announced item lies. Valid while the block's bytes are.
class Record {
 public:
  const Edition& edition() const { return edition_; }
  /// The record's bytes, FSPEC included (redundant feeds compare them).
  std::span<const std::uint8_t> bytes() const { return bytes_; }
  /// The bytes of item `item` (the whole item, compound primary subfield included), if present.
  std::optional<std::span<const std::uint8_t>> item(std::uint16_t item) const;
  /// A numeric field (coding kUnsigned, kSigned or kOctal) times its scale, if present.
  std::optional<double> number(Field f) const;
  /// A text field (kIcaoChars or kAsciiChars), trailing spaces trimmed, if present.
  std::optional<std::string> text(Field f) const;

 private:
  friend Malformed read_record(const Edition&, std::span<const std::uint8_t>, std::size_t&,
                               Record&) noexcept;
  struct Span {
    std::uint16_t offset = 0, length = 0;  ///< within bytes_; length 0: absent
  };
  /// The bits of field `f` as read from its item (or subfield), if present.
  std::optional<std::span<const std::uint8_t>> field_bytes(const FieldFormat& f) const;

  Edition edition_;  ///< a copy: its tables are static
  std::span<const std::uint8_t> bytes_;
  std::array<Span, kMaxFrns> items_{};
};

/// Reads the record that starts at `at` in a block's records with `edition`'s UAP into `out`,
/// and moves `at` past it. On an error, `at` is left where it was: the rest of the block cannot
/// be delimited.
Malformed read_record(const Edition& edition, std::span<const std::uint8_t> records,
                      std::size_t& at, Record& out) noexcept;

/// The length of an item of format `format` starting at `at` in `bytes`, or an error.
Malformed item_length(const ItemFormat& format, std::span<const std::uint8_t> bytes, std::size_t at,
                      std::size_t& length) noexcept;

}  // namespace atc::surveillance::asterix
