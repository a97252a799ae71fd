#include "engine/generators.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace sid {

std::int64_t generate_particles(Simulation& sim, const GeneratorSpec& g) {
  const Species& sp = sim.materials().species(g.species);
  const double R = sp.radius;
  const auto& b = g.region;
  std::int64_t id = g.first_id, placed = 0;
  auto add = [&](const Vec3& x) {
    sim.add_particle(id++, g.species, R, sp.density, x, g.velocity);
    ++placed;
  };
  if (g.pattern == "chain") {
    const double s = g.spacing > 0 ? g.spacing : 2 * R;
    for (std::int64_t k = 0; k < g.count; ++k)
      add(Vec3(b[0] + R + k * s, 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])));
    return placed;
  }
  if (g.pattern == "cubic") {
    const double s = g.spacing > 0 ? g.spacing : 2 * R;
    for (double z = b[4] + R; z <= b[5] - R + 1e-12; z += s)
      for (double y = b[2] + R; y <= b[3] - R + 1e-12; y += s)
        for (double x = b[0] + R; x <= b[1] - R + 1e-12; x += s) {
          if (g.count > 0 && placed >= g.count) return placed;
          add(Vec3(x, y, z));
        }
    return placed;
  }
  if (g.pattern != "random") throw std::invalid_argument("unknown generator pattern '" + g.pattern + "'");
  // Random sequential addition with a hash grid for overlap tests.
  std::mt19937_64 rng(g.seed);
  std::uniform_real_distribution<double> ux(b[0] + R, b[1] - R), uy(b[2] + R, b[3] - R),
      uz(b[4] + R, b[5] - R);
  const double cell = 2 * R;
  auto key = [&](const Vec3& p, int dx, int dy, int dz) {
    const std::int64_t i = static_cast<std::int64_t>(std::floor((p[0] - b[0]) / cell)) + dx;
    const std::int64_t j = static_cast<std::int64_t>(std::floor((p[1] - b[2]) / cell)) + dy;
    const std::int64_t k = static_cast<std::int64_t>(std::floor((p[2] - b[4]) / cell)) + dz;
    return (i * 1000003 + j) * 1000033 + k;
  };
  std::unordered_multimap<std::int64_t, Vec3> grid;
  const std::int64_t max_tries = 1000 * std::max<std::int64_t>(g.count, 1);
  for (std::int64_t t = 0; t < max_tries && placed < g.count; ++t) {
    const Vec3 p(ux(rng), uy(rng), uz(rng));
    bool ok = true;
    for (int dx = -1; dx <= 1 && ok; ++dx)
      for (int dy = -1; dy <= 1 && ok; ++dy)
        for (int dz = -1; dz <= 1 && ok; ++dz) {
          auto range = grid.equal_range(key(p, dx, dy, dz));
          for (auto it = range.first; it != range.second; ++it)
            if ((it->second - p).squaredNorm() < 4 * R * R) {
              ok = false;
              break;
            }
        }
    if (!ok) continue;
    grid.emplace(key(p, 0, 0, 0), p);
    add(p);
  }
  return placed;
}

}  // namespace sid
