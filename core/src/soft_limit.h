#pragma once
// The one curve the limiters bend a motion with: the value itself up to a knee, then a
// smooth (C1: slope 1 at the knee) exponential approach to a bound it never reaches.
// The jaw limiter bends a drop that grows towards the largest opening (bound above the
// knee); the brow floor a clearance that shrinks towards the floor (bound below it).
#include <cmath>

namespace mien::detail {

/// x until it passes `knee` towards `bound`; beyond, knee + (bound - knee) (1 - e^(-(x - knee) / (bound - knee))).
inline double soft_limit(double x, double knee, double bound) {
  const double room = bound - knee;
  if (room == 0 || (x - knee) * room <= 0) return x;  // not past the knee
  return knee + room * -std::expm1(-(x - knee) / room);
}

}  // namespace mien::detail
