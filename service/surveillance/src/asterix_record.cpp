// ASTERIX data blocks and records delimited by their UAP's length rules, and fields read from
// their items.
#include "atc/surveillance/asterix_record.hpp"

#include <algorithm>

namespace atc::surveillance::asterix {
namespace {

// The primary subfield of a compound item at `at`: its length, and the presence bits (bit i set:
// subfield i + 1 present).
Malformed primary_subfield(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t& length,
                           std::uint64_t& present) noexcept {
  length = 0;
  present = 0;
  std::size_t index = 0;
  while (true) {
    if (at + length >= bytes.size()) return Malformed::kItemPastEnd;
    if (index + 7 > 63) return Malformed::kFspecRunsOn;
    const std::uint8_t octet = bytes[at + length];
    ++length;
    for (int b = 7; b >= 1; --b, ++index)
      if ((octet >> b) & 1U) present |= std::uint64_t{1} << index;
    if ((octet & 1U) == 0) return Malformed::kNone;
  }
}

// The bits [bit, bit + bits) of `bytes`, most significant first (bits <= 64, within bytes): the
// bytes they touch, a word at a time when they fit in one.
[[gnu::always_inline]] inline std::uint64_t read_bits(std::span<const std::uint8_t> bytes,
                                                      std::size_t bit, std::size_t bits) {
  if (bits == 0) return 0;
  const std::size_t first = bit / 8;
  const std::size_t last = (bit + bits - 1) / 8;
  if (last - first < 8) {
    std::uint64_t word = 0;
    for (std::size_t i = first; i <= last; ++i) word = (word << 8) | bytes[i];
    const std::size_t right = (last + 1) * 8 - (bit + bits);  // bits after the field
    word >>= right;
    return bits == 64 ? word : word & ((std::uint64_t{1} << bits) - 1);
  }
  std::uint64_t v = 0;
  for (std::size_t i = bit; i < bit + bits; ++i)
    v = (v << 1) | ((bytes[i / 8] >> (7 - i % 8)) & 1U);
  return v;
}

char icao_char(std::uint64_t c) {
  if (c >= 1 && c <= 26) return static_cast<char>('A' + c - 1);
  if (c == 32) return ' ';
  if (c >= 48 && c <= 57) return static_cast<char>('0' + c - 48);
  return '\0';  // not a character of the set
}

}  // namespace

const char* malformed_name(Malformed m) {
  switch (m) {
    case Malformed::kNone:
      return "none";
    case Malformed::kShortBlock:
      return "a block shorter than its header";
    case Malformed::kBlockPastEnd:
      return "a block length past the datagram's end";
    case Malformed::kFspecRunsOn:
      return "an FSPEC that runs on";
    case Malformed::kSpareItem:
      return "a spare FRN or subfield announced";
    case Malformed::kItemPastEnd:
      return "an item past the block's end";
    case Malformed::kExplicitZero:
      return "an explicit length of 0";
  }
  return "?";
}

std::optional<Block> BlockReader::next() noexcept {
  if (error_ != Malformed::kNone || at_ == bytes_.size()) return std::nullopt;
  if (bytes_.size() - at_ < 3) {
    error_ = Malformed::kShortBlock;
    return std::nullopt;
  }
  const std::size_t length = (std::size_t{bytes_[at_ + 1]} << 8) | bytes_[at_ + 2];
  if (length < 3) {
    error_ = Malformed::kShortBlock;
    return std::nullopt;
  }
  if (length > bytes_.size() - at_) {
    error_ = Malformed::kBlockPastEnd;
    return std::nullopt;
  }
  Block b{bytes_[at_], bytes_.subspan(at_ + 3, length - 3)};
  at_ += length;
  return b;
}

Malformed item_length(const ItemFormat& format, std::span<const std::uint8_t> bytes, std::size_t at,
                      std::size_t& length) noexcept {
  const std::size_t left = at <= bytes.size() ? bytes.size() - at : 0;
  switch (format.rule) {
    case LengthRule::kAbsent:
      return Malformed::kSpareItem;
    case LengthRule::kFixed:
      length = format.bytes;
      return length <= left ? Malformed::kNone : Malformed::kItemPastEnd;
    case LengthRule::kExtended:
      length = 0;
      while (true) {
        length += format.bytes;
        if (length > left) return Malformed::kItemPastEnd;
        if ((bytes[at + length - 1] & 1U) == 0) return Malformed::kNone;
      }
    case LengthRule::kRepetitive:
      if (left < 1) return Malformed::kItemPastEnd;
      length = 1 + std::size_t{bytes[at]} * format.bytes;
      return length <= left ? Malformed::kNone : Malformed::kItemPastEnd;
    case LengthRule::kExplicit:
      if (left < 1) return Malformed::kItemPastEnd;
      length = bytes[at];
      if (length == 0) return Malformed::kExplicitZero;
      return length <= left ? Malformed::kNone : Malformed::kItemPastEnd;
    case LengthRule::kCompound: {
      std::uint64_t present = 0;
      if (const Malformed m = primary_subfield(bytes, at, length, present); m != Malformed::kNone)
        return m;
      for (std::size_t i = 0; i < 64 && (present >> i) != 0; ++i) {
        if (((present >> i) & 1U) == 0) continue;
        if (i >= format.subfields.size()) return Malformed::kSpareItem;
        std::size_t sub = 0;
        if (const Malformed m = item_length(format.subfields[i], bytes, at + length, sub);
            m != Malformed::kNone)
          return m;
        length += sub;
      }
      return Malformed::kNone;
    }
  }
  return Malformed::kItemPastEnd;
}

Malformed read_record(const Edition& edition, std::span<const std::uint8_t> records,
                      std::size_t& at, Record& out) noexcept {
  out.edition_ = edition;
  out.items_.fill({});
  // The FSPEC: 7 FRNs a byte, FX last.
  std::size_t fspec = 0;
  std::array<std::size_t, kMaxFrns> announced{};
  std::size_t count = 0;
  while (true) {
    if (at + fspec >= records.size() || fspec >= (edition.uap.size() + 6) / 7 ||
        fspec * 7 >= kMaxFrns)
      return Malformed::kFspecRunsOn;
    const std::uint8_t octet = records[at + fspec];
    for (int b = 7; b >= 1; --b) {
      const std::size_t frn = fspec * 7 + static_cast<std::size_t>(7 - b);
      if (((octet >> b) & 1U) == 0) continue;
      if (frn >= edition.uap.size() || edition.uap[frn].item == 0) return Malformed::kSpareItem;
      announced[count++] = frn;
    }
    ++fspec;
    if ((octet & 1U) == 0) break;
  }
  std::size_t p = at + fspec;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t frn = announced[k];
    std::size_t length = 0;
    if (const Malformed m = item_length(edition.uap[frn].format, records, p, length);
        m != Malformed::kNone)
      return m;
    out.items_[frn] = {static_cast<std::uint16_t>(p - at), static_cast<std::uint16_t>(length)};
    p += length;
  }
  out.bytes_ = records.subspan(at, p - at);
  at = p;
  return Malformed::kNone;
}

std::optional<std::span<const std::uint8_t>> Record::item(std::uint16_t id) const {
  std::size_t frn = 0;
  if (edition_.item(id, &frn) == nullptr || items_[frn].length == 0) return std::nullopt;
  return bytes_.subspan(items_[frn].offset, items_[frn].length);
}

std::optional<std::span<const std::uint8_t>> Record::field_bytes(const FieldFormat& f) const {
  std::size_t frn = 0;
  const ItemFormat* format = edition_.item(f.item, &frn);
  if (format == nullptr || items_[frn].length == 0) return std::nullopt;
  const auto whole = bytes_.subspan(items_[frn].offset, items_[frn].length);
  if (f.subfield == 0) return whole;
  // A compound item's subfield: past the primary subfield and the subfields present before it.
  std::size_t at = 0;
  std::uint64_t present = 0;
  if (primary_subfield(whole, 0, at, present) != Malformed::kNone) return std::nullopt;
  const std::size_t wanted = f.subfield - 1U;
  if (((present >> wanted) & 1U) == 0) return std::nullopt;
  for (std::size_t i = 0; i < wanted; ++i) {
    if (((present >> i) & 1U) == 0) continue;
    std::size_t length = 0;
    if (item_length(format->subfields[i], whole, at, length) != Malformed::kNone)
      return std::nullopt;
    at += length;
  }
  std::size_t length = 0;
  if (item_length(format->subfields[wanted], whole, at, length) != Malformed::kNone)
    return std::nullopt;
  return whole.subspan(at, length);
}

std::optional<double> Record::number(Field f) const {
  const FieldFormat* format = edition_.find(f);
  if (format == nullptr) return std::nullopt;
  const auto bytes = field_bytes(*format);
  if (!bytes || format->bit + format->bits > bytes->size() * 8) return std::nullopt;
  const std::uint64_t raw = read_bits(*bytes, format->bit, format->bits);
  switch (format->coding) {
    case Coding::kUnsigned:
      return static_cast<double>(raw) * format->lsb;
    case Coding::kSigned: {
      const std::uint64_t sign = std::uint64_t{1} << (format->bits - 1);
      const auto value = static_cast<std::int64_t>(raw ^ sign) - static_cast<std::int64_t>(sign);
      return static_cast<double>(value) * format->lsb;
    }
    case Coding::kOctal: {
      std::uint64_t value = 0;
      for (int digit = (format->bits / 3) - 1; digit >= 0; --digit)
        value = value * 8 + ((raw >> (3 * digit)) & 7U);
      return static_cast<double>(value);
    }
    case Coding::kIcaoChars:
    case Coding::kAsciiChars:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::string> Record::text(Field f) const {
  const FieldFormat* format = edition_.find(f);
  if (format == nullptr) return std::nullopt;
  const auto bytes = field_bytes(*format);
  if (!bytes || format->bit + format->bits > bytes->size() * 8) return std::nullopt;
  std::string out;
  const std::size_t width = format->coding == Coding::kIcaoChars ? 6 : 8;
  if (format->coding != Coding::kIcaoChars && format->coding != Coding::kAsciiChars)
    return std::nullopt;
  for (std::size_t bit = format->bit; bit + width <= format->bit + format->bits; bit += width) {
    const std::uint64_t c = read_bits(*bytes, bit, width);
    const char ch = width == 6 ? icao_char(c) : static_cast<char>(c);
    if (ch == '\0' && width == 8) break;  // an ASCII field padded with NULs
    if (ch == '\0' || (width == 8 && (c < 0x20 || c > 0x7E))) return std::nullopt;
    out.push_back(ch);
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

}  // namespace atc::surveillance::asterix
