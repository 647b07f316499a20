// The category editions atc-gateway knows, as data: each UAP (FRN 1 first, spare FRNs kept so
// that their FSPEC bits are checked) and each field's place and scale. Transcribed from the
// EUROCONTROL specifications: CAT021 2.1 to 2.6 (one UAP, and the same fields, throughout),
// CAT062 1.12 (I062/380's MET subfield compound) and 1.17 to 1.19 (MET eight fixed bytes),
// CAT048 1.27 to 1.31.
#include <array>

#include "atc/surveillance/asterix_uap.hpp"

namespace atc::surveillance::asterix {
namespace {

constexpr ItemFormat fixed(std::uint8_t bytes) { return {LengthRule::kFixed, bytes, {}}; }
constexpr ItemFormat extended(std::uint8_t part_bytes = 1) {
  return {LengthRule::kExtended, part_bytes, {}};
}
constexpr ItemFormat repetitive(std::uint8_t element_bytes) {
  return {LengthRule::kRepetitive, element_bytes, {}};
}
constexpr ItemFormat explicit_length() { return {LengthRule::kExplicit, 0, {}}; }
constexpr ItemFormat compound(std::span<const ItemFormat> subfields) {
  return {LengthRule::kCompound, 0, subfields};
}
constexpr ItemFormat kSpare{};

constexpr double kTimeLsb = 1.0 / 128.0;       // s
constexpr double kFlLsb = 0.25;                // FL
constexpr double kFeetLsb = 6.25;              // ft, ft/min
constexpr double kAngleLsb = 360.0 / 65536.0;  // degrees
constexpr double kSpeedLsb = 1.0 / 16384.0;    // NM/s

// ---- CAT021, editions 2.1 to 2.6 ----------------------------------------------------------

constexpr std::array kCat021Met{fixed(2), fixed(2), fixed(2), fixed(1)};
constexpr std::array kCat021Intent{extended(), repetitive(15)};
constexpr std::array<ItemFormat, 23> kCat021DataAges = [] {
  std::array<ItemFormat, 23> ages{};
  for (ItemFormat& a : ages) a = fixed(1);
  return ages;
}();

// One FRN a line, FRN 1 first.
constexpr std::array kCat021Uap{UapEntry{10, fixed(2)},
                                UapEntry{40, extended()},
                                UapEntry{161, fixed(2)},
                                UapEntry{15, fixed(1)},
                                UapEntry{71, fixed(3)},
                                UapEntry{130, fixed(6)},
                                UapEntry{131, fixed(8)},
                                UapEntry{72, fixed(3)},
                                UapEntry{150, fixed(2)},
                                UapEntry{151, fixed(2)},
                                UapEntry{80, fixed(3)},
                                UapEntry{73, fixed(3)},
                                UapEntry{74, fixed(4)},
                                UapEntry{75, fixed(3)},
                                UapEntry{76, fixed(4)},
                                UapEntry{140, fixed(2)},
                                UapEntry{90, extended()},
                                UapEntry{210, fixed(1)},
                                UapEntry{70, fixed(2)},
                                UapEntry{230, fixed(2)},
                                UapEntry{145, fixed(2)},
                                UapEntry{152, fixed(2)},
                                UapEntry{200, fixed(1)},
                                UapEntry{155, fixed(2)},
                                UapEntry{157, fixed(2)},
                                UapEntry{160, fixed(4)},
                                UapEntry{165, fixed(2)},
                                UapEntry{77, fixed(3)},
                                UapEntry{170, fixed(6)},
                                UapEntry{20, fixed(1)},
                                UapEntry{220, compound(kCat021Met)},
                                UapEntry{146, fixed(2)},
                                UapEntry{148, fixed(2)},
                                UapEntry{110, compound(kCat021Intent)},
                                UapEntry{16, fixed(1)},
                                UapEntry{8, fixed(1)},
                                UapEntry{271, extended()},
                                UapEntry{132, fixed(1)},
                                UapEntry{250, repetitive(8)},
                                UapEntry{260, fixed(7)},
                                UapEntry{400, fixed(1)},
                                UapEntry{295, compound(kCat021DataAges)},
                                UapEntry{0, kSpare},
                                UapEntry{0, kSpare},
                                UapEntry{0, kSpare},
                                UapEntry{0, kSpare},
                                UapEntry{0, kSpare},
                                UapEntry{kReservedExpansion, explicit_length()},
                                UapEntry{kSpecialPurpose, explicit_length()}};

constexpr std::array kCat021Fields{
    FieldFormat{Field::kSac, 10, 0, 0, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kSic, 10, 0, 8, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kAddressType, 40, 0, 0, 3, Coding::kUnsigned, 1},
    FieldFormat{Field::kAltitudeCapability, 40, 0, 3, 2, Coding::kUnsigned, 1},
    FieldFormat{Field::kGround, 40, 0, 9, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kSimulated, 40, 0, 10, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kTest, 40, 0, 11, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kTrackNumber, 161, 0, 4, 12, Coding::kUnsigned, 1},
    FieldFormat{Field::kTimeOfPositionS, 71, 0, 0, 24, Coding::kUnsigned, kTimeLsb},
    FieldFormat{Field::kTimeOfReceptionS, 73, 0, 0, 24, Coding::kUnsigned, kTimeLsb},
    FieldFormat{Field::kLatDeg, 130, 0, 0, 24, Coding::kSigned, 180.0 / 8388608.0},
    FieldFormat{Field::kLonDeg, 130, 0, 24, 24, Coding::kSigned, 180.0 / 8388608.0},
    FieldFormat{Field::kLatHighResDeg, 131, 0, 0, 32, Coding::kSigned, 180.0 / 1073741824.0},
    FieldFormat{Field::kLonHighResDeg, 131, 0, 32, 32, Coding::kSigned, 180.0 / 1073741824.0},
    FieldFormat{Field::kAddress, 80, 0, 0, 24, Coding::kUnsigned, 1},
    FieldFormat{Field::kGeometricHeightFt, 140, 0, 0, 16, Coding::kSigned, kFeetLsb},
    FieldFormat{Field::kMode3A, 70, 0, 4, 12, Coding::kOctal, 1},
    FieldFormat{Field::kFlightLevel, 145, 0, 0, 16, Coding::kSigned, kFlLsb},
    FieldFormat{Field::kBaroRateFpm, 155, 0, 1, 15, Coding::kSigned, kFeetLsb},
    FieldFormat{Field::kGeoRateFpm, 157, 0, 1, 15, Coding::kSigned, kFeetLsb},
    FieldFormat{Field::kGroundSpeedNmps, 160, 0, 1, 15, Coding::kUnsigned, kSpeedLsb},
    FieldFormat{Field::kTrackAngleDeg, 160, 0, 16, 16, Coding::kUnsigned, kAngleLsb},
    FieldFormat{Field::kTargetId, 170, 0, 0, 48, Coding::kIcaoChars, 1}};

// ---- CAT062, editions 1.12 and 1.17 to 1.19 -----------------------------------------------

constexpr std::array kCat062Mode5{fixed(1), fixed(4), fixed(6), fixed(2),
                                  fixed(2), fixed(1), fixed(1)};
constexpr std::array kCat062Ages{fixed(1), fixed(1), fixed(1), fixed(1), fixed(2),
                                 fixed(1), fixed(1), fixed(1), fixed(1), fixed(1)};
constexpr std::array<ItemFormat, 31> kCat062DataAges = [] {
  std::array<ItemFormat, 31> ages{};
  for (ItemFormat& a : ages) a = fixed(1);
  return ages;
}();
constexpr std::array kCat062Measured{fixed(2), fixed(4), fixed(2), fixed(2), fixed(2), fixed(1)};
constexpr std::array kCat062Met112{fixed(2), fixed(2), fixed(2), fixed(1)};
// I062/380 Aircraft Derived Data: 28 subfields; the 20th (MET) is the only one editions differ in.
constexpr std::array<ItemFormat, 28> derived_data(ItemFormat met) {
  return {fixed(3),   fixed(6),       fixed(2), fixed(2),      fixed(2), fixed(2), fixed(2),
          extended(), repetitive(15), fixed(2), fixed(2),      fixed(7), fixed(2), fixed(2),
          fixed(2),   fixed(2),       fixed(2), fixed(2),      fixed(1), met,      fixed(1),
          fixed(6),   fixed(2),       fixed(1), repetitive(8), fixed(2), fixed(2), fixed(2)};
}
constexpr std::array kCat062Derived112 = derived_data(compound(kCat062Met112));
constexpr std::array kCat062Derived117 = derived_data(fixed(8));
constexpr std::array kCat062FlightPlan{
    fixed(2), fixed(7), fixed(4),      fixed(1), fixed(4), fixed(1), fixed(4), fixed(4), fixed(3),
    fixed(2), fixed(2), repetitive(4), fixed(6), fixed(1), fixed(7), fixed(7), fixed(2), fixed(7)};
constexpr std::array kCat062Accuracy{fixed(4), fixed(2), fixed(4), fixed(1),
                                     fixed(1), fixed(2), fixed(2), fixed(1)};

// One FRN a line, FRN 1 first.
constexpr std::array<UapEntry, 35> cat062_uap(std::span<const ItemFormat> derived) {
  return {UapEntry{10, fixed(2)},
          UapEntry{0, kSpare},
          UapEntry{15, fixed(1)},
          UapEntry{70, fixed(3)},
          UapEntry{105, fixed(8)},
          UapEntry{100, fixed(6)},
          UapEntry{185, fixed(4)},
          UapEntry{210, fixed(2)},
          UapEntry{60, fixed(2)},
          UapEntry{245, fixed(7)},
          UapEntry{380, compound(derived)},
          UapEntry{40, fixed(2)},
          UapEntry{80, extended()},
          UapEntry{290, compound(kCat062Ages)},
          UapEntry{200, fixed(1)},
          UapEntry{295, compound(kCat062DataAges)},
          UapEntry{136, fixed(2)},
          UapEntry{130, fixed(2)},
          UapEntry{135, fixed(2)},
          UapEntry{220, fixed(2)},
          UapEntry{390, compound(kCat062FlightPlan)},
          UapEntry{270, extended()},
          UapEntry{300, fixed(1)},
          UapEntry{110, compound(kCat062Mode5)},
          UapEntry{120, fixed(2)},
          UapEntry{510, extended(3)},
          UapEntry{500, compound(kCat062Accuracy)},
          UapEntry{340, compound(kCat062Measured)},
          UapEntry{0, kSpare},
          UapEntry{0, kSpare},
          UapEntry{0, kSpare},
          UapEntry{0, kSpare},
          UapEntry{0, kSpare},
          UapEntry{kReservedExpansion, explicit_length()},
          UapEntry{kSpecialPurpose, explicit_length()}};
}
constexpr std::array kCat062Uap112 = cat062_uap(kCat062Derived112);
constexpr std::array kCat062Uap117 = cat062_uap(kCat062Derived117);

constexpr std::array kCat062Fields{
    FieldFormat{Field::kSac, 10, 0, 0, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kSic, 10, 0, 8, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kTimeOfDayS, 70, 0, 0, 24, Coding::kUnsigned, kTimeLsb},
    FieldFormat{Field::kLatDeg, 105, 0, 0, 32, Coding::kSigned, 180.0 / 33554432.0},
    FieldFormat{Field::kLonDeg, 105, 0, 32, 32, Coding::kSigned, 180.0 / 33554432.0},
    FieldFormat{Field::kXM, 100, 0, 0, 24, Coding::kSigned, 0.5},
    FieldFormat{Field::kYM, 100, 0, 24, 24, Coding::kSigned, 0.5},
    FieldFormat{Field::kVxMps, 185, 0, 0, 16, Coding::kSigned, 0.25},
    FieldFormat{Field::kVyMps, 185, 0, 16, 16, Coding::kSigned, 0.25},
    FieldFormat{Field::kMode3A, 60, 0, 4, 12, Coding::kOctal, 1},
    FieldFormat{Field::kAddress, 380, 1, 0, 24, Coding::kUnsigned, 1},
    FieldFormat{Field::kTargetId, 380, 2, 0, 48, Coding::kIcaoChars, 1},
    FieldFormat{Field::kTrackNumber, 40, 0, 0, 16, Coding::kUnsigned, 1},
    FieldFormat{Field::kSimulated, 80, 0, 8, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kTrackEnd, 80, 0, 9, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kCoasting, 80, 0, 24, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kFlightLevel, 136, 0, 0, 16, Coding::kSigned, kFlLsb},
    FieldFormat{Field::kGeometricHeightFt, 130, 0, 0, 16, Coding::kSigned, kFeetLsb},
    FieldFormat{Field::kFlightLevelQnh, 135, 0, 0, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kCalculatedFlightLevel, 135, 0, 1, 15, Coding::kSigned, kFlLsb},
    FieldFormat{Field::kBaroRateFpm, 220, 0, 0, 16, Coding::kSigned, kFeetLsb},
    FieldFormat{Field::kCallsign, 390, 2, 0, 56, Coding::kAsciiChars, 1}};

// ---- CAT048, editions 1.27 to 1.31 --------------------------------------------------------

constexpr std::array kCat048RadarPlot{fixed(1), fixed(1), fixed(1), fixed(1),
                                      fixed(1), fixed(1), fixed(1)};
constexpr std::array kCat048Height{fixed(2), repetitive(6)};

// One FRN a line, FRN 1 first.
constexpr std::array kCat048Uap{UapEntry{10, fixed(2)},
                                UapEntry{140, fixed(3)},
                                UapEntry{20, extended()},
                                UapEntry{40, fixed(4)},
                                UapEntry{70, fixed(2)},
                                UapEntry{90, fixed(2)},
                                UapEntry{130, compound(kCat048RadarPlot)},
                                UapEntry{220, fixed(3)},
                                UapEntry{240, fixed(6)},
                                UapEntry{250, repetitive(8)},
                                UapEntry{161, fixed(2)},
                                UapEntry{42, fixed(4)},
                                UapEntry{200, fixed(4)},
                                UapEntry{170, extended()},
                                UapEntry{210, fixed(4)},
                                UapEntry{30, extended()},
                                UapEntry{80, fixed(2)},
                                UapEntry{100, fixed(4)},
                                UapEntry{110, fixed(2)},
                                UapEntry{120, compound(kCat048Height)},
                                UapEntry{230, fixed(2)},
                                UapEntry{260, fixed(7)},
                                UapEntry{55, fixed(1)},
                                UapEntry{50, fixed(2)},
                                UapEntry{65, fixed(1)},
                                UapEntry{60, fixed(2)},
                                UapEntry{kSpecialPurpose, explicit_length()},
                                UapEntry{kReservedExpansion, explicit_length()}};

// I048/090's flight level is read as two's complement, as the specification's earlier editions
// say and as a low level below a low QNH needs.
constexpr std::array kCat048Fields{
    FieldFormat{Field::kSac, 10, 0, 0, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kSic, 10, 0, 8, 8, Coding::kUnsigned, 1},
    FieldFormat{Field::kTimeOfDayS, 140, 0, 0, 24, Coding::kUnsigned, kTimeLsb},
    FieldFormat{Field::kSimulated, 20, 0, 3, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kTest, 20, 0, 8, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kRhoNm, 40, 0, 0, 16, Coding::kUnsigned, 1.0 / 256.0},
    FieldFormat{Field::kThetaDeg, 40, 0, 16, 16, Coding::kUnsigned, kAngleLsb},
    FieldFormat{Field::kMode3A, 70, 0, 4, 12, Coding::kOctal, 1},
    FieldFormat{Field::kFlightLevelValid, 90, 0, 0, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kFlightLevelGarbled, 90, 0, 1, 1, Coding::kUnsigned, 1},
    FieldFormat{Field::kFlightLevel, 90, 0, 2, 14, Coding::kSigned, kFlLsb},
    FieldFormat{Field::kAddress, 220, 0, 0, 24, Coding::kUnsigned, 1},
    FieldFormat{Field::kTargetId, 240, 0, 0, 48, Coding::kIcaoChars, 1},
    FieldFormat{Field::kTrackNumber, 161, 0, 4, 12, Coding::kUnsigned, 1},
    FieldFormat{Field::kGroundSpeedNmps, 200, 0, 0, 16, Coding::kUnsigned, kSpeedLsb},
    FieldFormat{Field::kTrackAngleDeg, 200, 0, 16, 16, Coding::kUnsigned, kAngleLsb},
    FieldFormat{Field::kAltitudeResolution, 230, 0, 9, 1, Coding::kUnsigned, 1}};

struct Known {
  std::uint8_t category;
  std::string_view name;
  std::span<const UapEntry> uap;
  std::span<const FieldFormat> fields;
};
constexpr std::array kKnown{Known{21, "2.1", kCat021Uap, kCat021Fields},
                            Known{21, "2.2", kCat021Uap, kCat021Fields},
                            Known{21, "2.3", kCat021Uap, kCat021Fields},
                            Known{21, "2.4", kCat021Uap, kCat021Fields},
                            Known{21, "2.5", kCat021Uap, kCat021Fields},
                            Known{21, "2.6", kCat021Uap, kCat021Fields},
                            Known{48, "1.27", kCat048Uap, kCat048Fields},
                            Known{48, "1.28", kCat048Uap, kCat048Fields},
                            Known{48, "1.29", kCat048Uap, kCat048Fields},
                            Known{48, "1.30", kCat048Uap, kCat048Fields},
                            Known{48, "1.31", kCat048Uap, kCat048Fields},
                            Known{62, "1.12", kCat062Uap112, kCat062Fields},
                            Known{62, "1.17", kCat062Uap117, kCat062Fields},
                            Known{62, "1.18", kCat062Uap117, kCat062Fields},
                            Known{62, "1.19", kCat062Uap117, kCat062Fields}};

// Each known edition's lookups, made on first use.
const std::array<EditionIndex, kKnown.size()>& indexes() {
  static const std::array<EditionIndex, kKnown.size()> all = [] {
    std::array<EditionIndex, kKnown.size()> out{};
    for (std::size_t k = 0; k < kKnown.size(); ++k) {
      out[k].frn_of_item.fill(EditionIndex::kNotInUap);
      for (std::size_t frn = 0; frn < kKnown[k].uap.size(); ++frn)
        if (kKnown[k].uap[frn].item != 0)
          out[k].frn_of_item[kKnown[k].uap[frn].item] = static_cast<std::uint8_t>(frn);
      for (const FieldFormat& f : kKnown[k].fields)
        out[k].field[static_cast<std::size_t>(f.field)] = &f;
    }
    return out;
  }();
  return all;
}

}  // namespace

std::optional<Edition> find_edition(std::uint8_t category, std::string_view name) {
  for (std::size_t k = 0; k < kKnown.size(); ++k)
    if (kKnown[k].category == category && kKnown[k].name == name)
      return Edition{kKnown[k].category, kKnown[k].name, kKnown[k].uap, kKnown[k].fields,
                     &indexes()[k]};
  return std::nullopt;
}

std::vector<std::string> known_editions(std::uint8_t category) {
  std::vector<std::string> out;
  for (const Known& k : kKnown)
    if (k.category == category) out.emplace_back(k.name);
  return out;
}

std::string_view default_edition(std::uint8_t category) {
  std::string_view newest;
  for (const Known& k : kKnown)
    if (k.category == category) newest = k.name;
  return newest;
}

bool is_service_category(std::uint8_t category) { return category == 34 || category == 65; }

}  // namespace atc::surveillance::asterix
