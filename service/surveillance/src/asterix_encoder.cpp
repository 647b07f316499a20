// ASTERIX records and blocks written by the edition tables.
#include "atc/surveillance/asterix_encoder.hpp"

#include <algorithm>
#include <cmath>

namespace atc::surveillance::asterix {
namespace {

void write_bits(std::vector<std::uint8_t>& buf, std::size_t bit, std::size_t bits,
                std::uint64_t raw) {
  for (std::size_t i = 0; i < bits; ++i) {
    const std::size_t at = bit + i;
    if (((raw >> (bits - 1 - i)) & 1U) != 0)
      buf[at / 8] = static_cast<std::uint8_t>(buf[at / 8] | (0x80U >> (at % 8)));
  }
}

std::optional<std::uint64_t> icao_code(char c) {
  if (c >= 'A' && c <= 'Z') return static_cast<std::uint64_t>(c - 'A' + 1);
  if (c == ' ') return 32;
  if (c >= '0' && c <= '9') return static_cast<std::uint64_t>(c - '0' + 48);
  return std::nullopt;
}

// The bytes of one item (or compound subfield) of fixed or extended format holding `fields`.
std::vector<std::uint8_t> simple_item(
    const ItemFormat& format,
    const std::vector<std::pair<const FieldFormat*, std::uint64_t>>& fields) {
  std::size_t end_bit = 0;
  for (const auto& [f, raw] : fields) end_bit = std::max<std::size_t>(end_bit, f->bit + f->bits);
  std::size_t bytes = format.bytes;
  if (format.rule == LengthRule::kExtended) {
    const std::size_t part_bits = std::size_t{format.bytes} * 8;
    bytes = std::max<std::size_t>(1, (end_bit + part_bits - 1) / part_bits) * format.bytes;
  }
  std::vector<std::uint8_t> buf(bytes, 0);
  for (const auto& [f, raw] : fields) write_bits(buf, f->bit, f->bits, raw);
  if (format.rule == LengthRule::kExtended)
    for (std::size_t end = format.bytes; end < bytes; end += format.bytes)
      buf[end - 1] = static_cast<std::uint8_t>(buf[end - 1] | 1U);
  return buf;
}

}  // namespace

bool RecordWriter::set(Field f, double value) {
  const FieldFormat* format = edition_.find(f);
  if (format == nullptr || !std::isfinite(value)) return false;
  std::uint64_t raw = 0;
  const double limit = std::ldexp(1.0, format->bits);
  switch (format->coding) {
    case Coding::kUnsigned:
    case Coding::kOctal: {
      const double q = std::round(format->coding == Coding::kOctal ? value : value / format->lsb);
      if (q < 0.0 || q >= limit) return false;
      raw = static_cast<std::uint64_t>(q);
      break;
    }
    case Coding::kSigned: {
      const double q = std::round(value / format->lsb);
      if (q < -limit / 2 || q >= limit / 2) return false;
      raw = static_cast<std::uint64_t>(static_cast<std::int64_t>(q)) &
            (format->bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << format->bits) - 1);
      break;
    }
    case Coding::kIcaoChars:
    case Coding::kAsciiChars:
      return false;
  }
  std::erase_if(values_, [format](const Value& v) { return v.format == format; });
  values_.push_back({format, raw});
  return true;
}

bool RecordWriter::set(Field f, std::string_view text) {
  const FieldFormat* format = edition_.find(f);
  if (format == nullptr) return false;
  const bool icao = format->coding == Coding::kIcaoChars;
  if (!icao && format->coding != Coding::kAsciiChars) return false;
  const std::size_t width = icao ? 6 : 8;
  const std::size_t chars = format->bits / width;
  if (text.size() > chars) return false;
  std::uint64_t raw = 0;
  for (std::size_t i = 0; i < chars; ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    std::uint64_t code = 0;
    if (icao) {
      const auto known = icao_code(c);
      if (!known) return false;
      code = *known;
    } else {
      if (c < 0x20 || c > 0x7E) return false;
      code = static_cast<unsigned char>(c);
    }
    raw = (raw << width) | code;
  }
  std::erase_if(values_, [format](const Value& v) { return v.format == format; });
  values_.push_back({format, raw});
  return true;
}

std::vector<std::uint8_t> RecordWriter::bytes() const {
  using Fields = std::vector<std::pair<const FieldFormat*, std::uint64_t>>;
  std::vector<std::uint8_t> items;
  std::vector<std::size_t> present;  // FRNs, 0-based
  for (std::size_t frn = 0; frn < edition_.uap.size(); ++frn) {
    const UapEntry& entry = edition_.uap[frn];
    if (entry.item == 0) continue;
    Fields fields;
    for (const Value& v : values_)
      if (v.format->item == entry.item) fields.emplace_back(v.format, v.raw);
    if (fields.empty()) continue;
    present.push_back(frn);
    if (entry.format.rule != LengthRule::kCompound) {
      const std::vector<std::uint8_t> item = simple_item(entry.format, fields);
      items.insert(items.end(), item.begin(), item.end());
      continue;
    }
    // Compound: the primary subfield's presence bits, then each subfield set, in order.
    std::size_t last = 0;
    for (const auto& [f, raw] : fields) last = std::max<std::size_t>(last, f->subfield);
    std::vector<std::uint8_t> primary((last + 6) / 7, 0);
    std::vector<std::uint8_t> body;
    for (std::size_t sub = 1; sub <= last; ++sub) {
      Fields in_sub;
      for (const auto& field : fields)
        if (field.first->subfield == sub) in_sub.push_back(field);
      if (in_sub.empty()) continue;
      const std::size_t index = sub - 1;
      primary[index / 7] = static_cast<std::uint8_t>(primary[index / 7] | (0x80U >> (index % 7)));
      const std::vector<std::uint8_t> part = simple_item(entry.format.subfields[index], in_sub);
      body.insert(body.end(), part.begin(), part.end());
    }
    for (std::size_t i = 0; i + 1 < primary.size(); ++i)
      primary[i] = static_cast<std::uint8_t>(primary[i] | 1U);
    items.insert(items.end(), primary.begin(), primary.end());
    items.insert(items.end(), body.begin(), body.end());
  }
  const std::size_t fspec_bytes = present.empty() ? 1 : present.back() / 7 + 1;
  std::vector<std::uint8_t> out(fspec_bytes, 0);
  for (const std::size_t frn : present)
    out[frn / 7] = static_cast<std::uint8_t>(out[frn / 7] | (0x80U >> (frn % 7)));
  for (std::size_t i = 0; i + 1 < fspec_bytes; ++i) out[i] = static_cast<std::uint8_t>(out[i] | 1U);
  out.insert(out.end(), items.begin(), items.end());
  return out;
}

std::vector<std::uint8_t> data_block(std::uint8_t category,
                                     const std::vector<std::vector<std::uint8_t>>& records) {
  std::size_t length = 3;
  for (const auto& r : records) length += r.size();
  if (length > 65535) return {};
  std::vector<std::uint8_t> out{category, static_cast<std::uint8_t>(length >> 8),
                                static_cast<std::uint8_t>(length & 0xFFU)};
  out.reserve(length);
  for (const auto& r : records) out.insert(out.end(), r.begin(), r.end());
  return out;
}

}  // namespace atc::surveillance::asterix
