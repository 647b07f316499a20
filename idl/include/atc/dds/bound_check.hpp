// Checked assignment of strings into the generated bounded fields: over-long is an error.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace atc::dds {

/// One value that does not fit its IDL bound.
struct BoundViolation {
  std::string field;       ///< e.g. "Track.callsign" or "FlightPlan.route[3].name"
  std::size_t bound = 0;   ///< the IDL bound (characters or sequence elements)
  std::size_t length = 0;  ///< the refused value's length
  bool sequence = false;   ///< a sequence (elements), else a string (characters)
};

/// Collects bound violations while a conversion fills one sample. The generated
/// `fixed_string<N>` silently truncates, so every string goes through set(), which compares the
/// original value with the bound N taken from the generated field type itself (so the check can
/// never drift from the IDL). A Writer refuses a sample whose check is not ok().
/// Not thread safe; use one per sample (or clear() it).
class BoundCheck {
 public:
  /// Assigns `value` to `field` when it fits its bound; otherwise leaves `field` empty and
  /// records a violation named `name`. Returns whether it fitted.
  template <class FixedString>
  bool set(FixedString& field, std::string_view value, std::string_view name) {
    constexpr std::size_t bound = FixedString::max_size;
    if (value.size() > bound) {
      add(name, bound, value.size());
      field = "";
      return false;
    }
    // Not fixed_string::assign(ptr, n): Fast DDS 2.9's leaves no terminator, so a shorter value
    // over a longer one would keep the old tail ("CES56" over "CCA1234" read "CES5634").
    field = std::string(value);
    return true;
  }

  /// Records a violation when a sequence of `size` elements exceeds `bound`.
  bool check_size(std::size_t size, std::size_t bound, std::string_view name);

  /// Records a violation found elsewhere.
  void add(std::string_view name, std::size_t bound, std::size_t length, bool sequence = false);

  bool ok() const noexcept { return violations_.empty(); }
  const std::vector<BoundViolation>& violations() const noexcept { return violations_; }
  /// "Track.callsign: 9 characters, bound 8; ..." (empty when ok()).
  std::string message() const;
  void clear() noexcept { violations_.clear(); }

 private:
  std::vector<BoundViolation> violations_;
};

}  // namespace atc::dds
