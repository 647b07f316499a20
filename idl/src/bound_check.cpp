// Bound violations: recording and reporting.
#include "atc/dds/bound_check.hpp"

namespace atc::dds {

bool BoundCheck::check_size(std::size_t size, std::size_t bound, std::string_view name) {
  if (size > bound) {
    add(name, bound, size, true);
    return false;
  }
  return true;
}

void BoundCheck::add(std::string_view name, std::size_t bound, std::size_t length, bool sequence) {
  violations_.push_back(BoundViolation{
      .field = std::string(name), .bound = bound, .length = length, .sequence = sequence});
}

std::string BoundCheck::message() const {
  std::string out;
  for (const BoundViolation& v : violations_) {
    if (!out.empty()) {
      out += "; ";
    }
    out += v.field + ": " + std::to_string(v.length) + (v.sequence ? " elements" : " characters") +
           ", bound " + std::to_string(v.bound);
  }
  return out;
}

}  // namespace atc::dds
