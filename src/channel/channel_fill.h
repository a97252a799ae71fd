#pragma once
// Start state of the fast deposition: a jittered lattice of grains falling at the insertion speed.
// Every grain reaches the growing pile at the speed the authors' stream insertion gives it (2 m/s at the base
// radius), but the whole column is in flight at once, so the fill takes ~0.1 s of simulated time instead of
// their 3.5 s. docs/preparation.md explains the method.
#include <cstdint>
#include <functional>
#include <vector>

#include "channel/prepare_spec.h"
#include "core/species.h"
#include "engine/simulation.h"

namespace sid {

struct FillLattice {
  int nx = 0, ny = 0, nz = 0;  // sites per axis
  Vec3 pitch = Vec3::Zero();   // site spacing per axis (m)
  double jitter = 0;           // half-width of the uniform displacement of every grain (m)
  double column_top = 0;       // highest site centre (m)
  std::int64_t sites() const { return static_cast<std::int64_t>(nx) * ny * nz; }
};

// Mean grain volume of the mixture (number fractions).
double mean_grain_volume(const std::vector<Species>& species, const std::vector<double>& fractions);
// Lattice with enough sites to fill the box to its height at packing fraction `phi_fill` (plus margin).
FillLattice plan_fill_lattice(const Domain& d, const std::vector<Species>& species,
                              const std::vector<double>& fractions, double pitch_diameters, double phi_fill,
                              double margin);
// Adds the grains (ids from 1 in site order) with velocity (0, 0, -speed); species drawn by number fraction.
// Every rank draws the same sequence and keeps the grains `keep` accepts. Returns the global count.
std::int64_t place_fill_lattice(Simulation& sim, const Domain& d, const FillLattice& lat,
                                const std::vector<Species>& species, const std::vector<double>& fractions,
                                double speed, std::uint64_t seed,
                                const std::function<bool(const Vec3&)>& keep);

}  // namespace sid
