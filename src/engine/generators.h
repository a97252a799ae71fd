#pragma once
// Initial particle arrangements for runs without a data file.
#include <array>
#include <cstdint>
#include <string>

#include "engine/simulation.h"

namespace sid {

struct GeneratorSpec {
  std::string pattern = "random";  // "random" (non-overlapping random placement), "cubic", "chain"
  int species = 0;
  std::int64_t count = 0;          // random/chain: number of particles; cubic: 0 = fill the region
  std::array<double, 6> region{};  // xlo xhi ylo yhi zlo zhi (m); centres lie inside
  double spacing = 0;              // cubic/chain centre distance (m); 0 = one diameter
  std::uint64_t seed = 1;
  Vec3 velocity = Vec3::Zero();
  std::int64_t first_id = 1;
};

// Adds the particles to `sim` and returns how many were placed. Random placement gives up after
// 1000 * count attempts and reports how many it could place through the return value.
std::int64_t generate_particles(Simulation& sim, const GeneratorSpec& g);

}  // namespace sid
