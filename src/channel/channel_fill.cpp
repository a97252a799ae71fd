#include "channel/channel_fill.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace sid {

double mean_grain_volume(const std::vector<Species>& species, const std::vector<double>& fractions) {
  double v = 0;
  for (std::size_t k = 0; k < species.size(); ++k) {
    const double f = fractions.empty() ? (k == 0 ? 1.0 : 0.0) : fractions[k];
    const double r = species[k].radius;
    v += f * 4.0 / 3.0 * M_PI * r * r * r;
  }
  return v;
}

FillLattice plan_fill_lattice(const Domain& d, const std::vector<Species>& species,
                              const std::vector<double>& fractions, double pitch_diameters, double phi_fill,
                              double margin) {
  double r_max = 0;
  for (std::size_t k = 0; k < species.size(); ++k)
    if (fractions.empty() ? k == 0 : fractions[k] > 0) r_max = std::max(r_max, species[k].radius);
  const double p = pitch_diameters * 2.0 * r_max;
  FillLattice lat;
  // Periodic axes take an integer number of sites; walled axes keep a half pitch clear of each wall.
  for (int a = 0; a < 2; ++a) {
    const double L = d.length(a);
    const int n = static_cast<int>(std::floor(L / p));
    if (n < 1) throw std::invalid_argument("the channel is narrower than one lattice pitch");
    (a == 0 ? lat.nx : lat.ny) = n;
    lat.pitch[a] = L / n;
  }
  lat.pitch[2] = p;
  const double grains =
      margin * phi_fill * d.length(0) * d.length(1) * d.length(2) / mean_grain_volume(species, fractions);
  lat.nz = static_cast<int>(std::ceil(grains / (static_cast<double>(lat.nx) * lat.ny)));
  lat.jitter = 0.5 * (std::min({lat.pitch[0], lat.pitch[1], lat.pitch[2]}) - 2.0 * r_max);
  lat.column_top = d.lo[2] + (lat.nz - 0.5) * p;
  return lat;
}

std::int64_t place_fill_lattice(Simulation& sim, const Domain& d, const FillLattice& lat,
                                const std::vector<Species>& species, const std::vector<double>& fractions,
                                double speed, std::uint64_t seed,
                                const std::function<bool(const Vec3&)>& keep) {
  std::vector<double> w = fractions;
  if (w.empty()) w.assign(species.size(), 0.0), w[0] = 1.0;
  std::mt19937_64 rng(seed);
  std::discrete_distribution<int> pick(w.begin(), w.end());
  std::uniform_real_distribution<double> jit(-lat.jitter, lat.jitter);
  std::int64_t id = 1;
  for (int k = 0; k < lat.nz; ++k)
    for (int j = 0; j < lat.ny; ++j)
      for (int i = 0; i < lat.nx; ++i, ++id) {
        const int sp = pick(rng);
        // Draw all three offsets before the keep test so every rank consumes the same sequence.
        const double ox = jit(rng), oy = jit(rng), oz = jit(rng);
        const Vec3 x(d.lo[0] + (i + 0.5) * lat.pitch[0] + ox, d.lo[1] + (j + 0.5) * lat.pitch[1] + oy,
                     d.lo[2] + (k + 0.5) * lat.pitch[2] + oz);
        if (keep && !keep(x)) continue;
        sim.add_particle(id, sp, species[sp].radius, species[sp].density, x, Vec3(0, 0, -speed));
      }
  return id - 1;
}

}  // namespace sid
