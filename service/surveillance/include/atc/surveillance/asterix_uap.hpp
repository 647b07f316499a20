// An ASTERIX category edition held as data: its User Application Profile (which item each
// FSPEC bit announces, and each item's length rule), and where the fields we use lie in their
// items, with their codings and scales. Unknown or unused items are skipped by their length
// rules; a new edition is a table change (asterix_editions.cpp).
//
// Items are numbered as the specifications write them ("I062/105" is item 105); the Reserved
// Expansion and Special Purpose fields are kReservedExpansion and kSpecialPurpose.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace atc::surveillance::asterix {

/// How an item's (or a compound item's subfield's) length is known from its bytes.
enum class LengthRule : std::uint8_t {
  kAbsent,      ///< a spare FRN or subfield: its presence bit must be clear
  kFixed,       ///< `bytes` bytes
  kExtended,    ///< parts of `bytes` bytes, each ending in an FX bit (1: another part follows)
  kRepetitive,  ///< a one-byte repetition count, then that many elements of `bytes` bytes
  kExplicit,    ///< a one-byte length (itself included), then the rest
  kCompound,    ///< a primary subfield (presence bits, FX-extended), then the subfields present
};

struct ItemFormat {
  LengthRule rule = LengthRule::kAbsent;
  std::uint8_t bytes = 0;
  /// kCompound: the subfields in the order of their presence bits (FX bits not counted).
  std::span<const ItemFormat> subfields;
};

inline constexpr std::uint16_t kReservedExpansion = 1000;
inline constexpr std::uint16_t kSpecialPurpose = 1001;

/// One FSPEC bit of a UAP: the item it announces (0 for a spare FRN).
struct UapEntry {
  std::uint16_t item = 0;
  ItemFormat format;
};

/// What a field means, whatever the category (the items that carry it are in each edition's
/// field table).
enum class Field : std::uint8_t {
  kSac,
  kSic,
  kTrackNumber,
  kTimeOfDayS,        ///< I048/140 (time of the plot), I062/070 (time of track information)
  kTimeOfPositionS,   ///< I021/071 time of applicability for position
  kTimeOfReceptionS,  ///< I021/073 time of message reception for position
  kLatDeg,            ///< WGS-84
  kLonDeg,
  kLatHighResDeg,  ///< I021/131
  kLonHighResDeg,
  kXM,  ///< I062/100: Cartesian, from the system's reference point
  kYM,
  kRhoNm,                  ///< I048/040: slant range from the radar
  kThetaDeg,               ///< I048/040: azimuth from north, clockwise
  kFlightLevel,            ///< barometric, FL (hundreds of feet): I021/145, I048/090, I062/136
  kFlightLevelQnh,         ///< I062/135 QNH bit: 1 when the calculated level is QNH-corrected
  kCalculatedFlightLevel,  ///< I062/135 calculated track barometric altitude
  kGeometricHeightFt,      ///< I021/140, I062/130: not barometric, never an altitude for us
  kBaroRateFpm,            ///< I021/155, I062/220
  kGeoRateFpm,             ///< I021/157
  kGroundSpeedNmps,        ///< I021/160, I048/200 (NM/s)
  kTrackAngleDeg,          ///< I021/160 track angle, I048/200 heading of the track
  kVxMps,                  ///< I062/185: east
  kVyMps,                  ///< I062/185: north
  kAddress,                ///< the 24-bit Mode S address: I021/080, I048/220, I062/380 ADR
  kTargetId,               ///< the aircraft's identification: I021/170, I048/240, I062/380 ID
  kCallsign,               ///< the flight plan's call sign: I062/390 CSN
  kMode3A,                 ///< the squawk, as its octal digits' value
  kAddressType,            ///< I021/040 ATP: 0 a 24-bit ICAO address
  kAltitudeCapability,     ///< I021/040 ARC: 0 25 ft, 1 100 ft, 2 unknown
  kGround,                 ///< I021/040 GBS: 1 on the ground
  kSimulated,              ///< I021/040, I048/020, I062/080 SIM
  kTest,                   ///< I021/040, I048/020 TST
  kFlightLevelValid,       ///< I048/090 V: 0 the code is validated
  kFlightLevelGarbled,     ///< I048/090 G: 1 garbled
  kAltitudeResolution,     ///< I048/230 ARC: 1 the altitude is reported in 25 ft, 0 in 100 ft
  kTrackEnd,               ///< I062/080 TSE: 1 the track's last message
  kCoasting,               ///< I062/080 CST: 1 coasted (no fresh measurement)
};
inline constexpr std::size_t kFieldKinds = static_cast<std::size_t>(Field::kCoasting) + 1;

/// How a field's bits are read.
enum class Coding : std::uint8_t {
  kUnsigned,    ///< an unsigned integer times `lsb`
  kSigned,      ///< a two's complement integer times `lsb`
  kIcaoChars,   ///< 6-bit ICAO characters (Annex 10), trailing spaces trimmed
  kAsciiChars,  ///< 8-bit ASCII characters, trailing spaces trimmed
  kOctal,       ///< 3-bit octal digits, read as their value (a squawk 7700 is 0x0FC0)
};

/// Where a field lies: in item `item` (or its subfield `subfield`, 1-based, for a compound
/// item), `bits` bits from bit `bit` (0 = the most significant bit of the first byte, FX bits
/// counted). A field whose bits lie past a shorter extended item's end is absent.
struct FieldFormat {
  Field field;
  std::uint16_t item;
  std::uint8_t subfield;
  std::uint16_t bit;
  std::uint8_t bits;
  Coding coding;
  double lsb;
};

/// An edition's lookups, made once: the FRN of each item and the format of each field.
struct EditionIndex {
  static constexpr std::uint8_t kNotInUap = 0xFF;
  std::array<std::uint8_t, kSpecialPurpose + 1> frn_of_item{};  ///< kNotInUap: not in the UAP
  std::array<const FieldFormat*, kFieldKinds> field{};          ///< nullptr: not carried
};

/// A category edition: its UAP (FRN 1 first) and its fields.
struct Edition {
  std::uint8_t category = 0;
  std::string_view name;  ///< "2.1"
  std::span<const UapEntry> uap;
  std::span<const FieldFormat> fields;
  const EditionIndex* index = nullptr;

  /// The field's format, or nullptr if this edition does not carry it.
  const FieldFormat* find(Field f) const {
    return index == nullptr ? nullptr : index->field[static_cast<std::size_t>(f)];
  }
  /// The item's format, or nullptr if it is not in the UAP; `frn` (0-based) where it is.
  const ItemFormat* item(std::uint16_t id, std::size_t* frn = nullptr) const {
    if (index == nullptr || id == 0 || id >= index->frn_of_item.size()) return nullptr;
    const std::uint8_t at = index->frn_of_item[id];
    if (at == EditionIndex::kNotInUap) return nullptr;
    if (frn != nullptr) *frn = at;
    return &uap[at].format;
  }
};

/// The edition `name` of `category` ("2.1"; the ones docs/ICD.md lists), or nullopt.
std::optional<Edition> find_edition(std::uint8_t category, std::string_view name);

/// The editions this build knows of a category, oldest first ("1.27", ...); empty if none.
std::vector<std::string> known_editions(std::uint8_t category);

/// The edition used when a source's configuration names none (the newest known).
std::string_view default_edition(std::uint8_t category);

/// Categories recognised and skipped as a whole (CAT034 radar service messages, CAT065 SDPS
/// service status): they carry no target reports.
bool is_service_category(std::uint8_t category);

}  // namespace atc::surveillance::asterix
