#pragma once
// The simulation box: [lo, hi] per axis, each axis periodic or bounded. x is the channel length, y the
// (periodic) width, z up. A bounded axis may be closed by walls (physics/walls.h); the box itself exerts no
// force.
#include <array>

#include "core/vec3.h"

namespace sid {

struct Domain {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  std::array<bool, 3> periodic = {false, true, false};
  double length(int axis) const { return hi[axis] - lo[axis]; }
};

}  // namespace sid
