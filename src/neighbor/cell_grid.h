#pragma once
// Uniform binning grid. The linear cell index (x-major) is also the primary ordering key of particles:
// pair contributions are summed in (cell, global id) order of the partner, which does not depend on
// how the channel is split across ranks.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/vec3.h"

namespace sid {

struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0;
  std::array<int, 3> dims = {1, 1, 1};

  // Grid covering [lo, hi] with cells no smaller than min_cell.
  static CellGrid covering(const Vec3& lo, const Vec3& hi, double min_cell) {
    CellGrid g;
    g.origin = lo;
    g.cell = min_cell;
    for (int a = 0; a < 3; ++a)
      g.dims[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / min_cell)));
    return g;
  }
  std::array<int, 3> coords(const Vec3& p) const {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) {
      const double q = std::floor((p[a] - origin[a]) / cell);
      c[a] = static_cast<int>(std::clamp(q, 0.0, static_cast<double>(dims[a] - 1)));
    }
    return c;
  }
  std::int64_t linear(const std::array<int, 3>& c) const {
    return (static_cast<std::int64_t>(c[0]) * dims[1] + c[1]) * dims[2] + c[2];
  }
  std::int64_t count() const { return static_cast<std::int64_t>(dims[0]) * dims[1] * dims[2]; }
};

}  // namespace sid
