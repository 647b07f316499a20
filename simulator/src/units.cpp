// Angle wrapping helpers declared in units.hpp.
#include "atc/simulator/units.hpp"

#include <cmath>

namespace atc::simulator {

double wrap_360(double deg) {
  double r = std::fmod(deg, 360.0);
  if (r < 0.0) r += 360.0;
  return r >= 360.0 ? 0.0 : r;
}

double wrap_180(double deg) {
  double r = wrap_360(deg);
  return r > 180.0 ? r - 360.0 : r;
}

double wrap_pi(double rad) {
  double r = std::remainder(rad, 2.0 * std::numbers::pi);
  return r <= -std::numbers::pi ? r + 2.0 * std::numbers::pi : r;
}

}  // namespace atc::simulator
