#include "sensors/diagnostics.h"

#include <algorithm>
#include <cmath>

#include "neighbor/periodic_images.h"

namespace sid {

EnergyReport energy_report(const Simulation& sim) {
  const ParticleStore& s = sim.store();
  const MaterialTable& mt = sim.materials();
  const Domain& d = sim.settings().domain;
  EnergyReport e;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.frozen(i)) continue;
    e.kinetic_translational += 0.5 * s.mass[i] * s.v[i].squaredNorm();
    e.kinetic_rotational += 0.5 * 0.4 * s.mass[i] * s.radius[i] * s.radius[i] * s.w[i].squaredNorm();
    e.gravitational -= s.mass[i] * sim.settings().gravity.dot(s.x[i]);
    e.momentum += s.mass[i] * s.v[i];
  }
  // Pair elastic energy: each owned-owned pair once; owned-ghost pairs count half (the image duplicate
  // supplies the other half).
  const NeighborList& nl = sim.neighbors();
  for (std::size_t r = 0; r + 1 < nl.row_start.size(); ++r) {
    const std::int32_t a = nl.row_particle[r];
    for (std::int32_t k = nl.row_start[r]; k < nl.row_start[r + 1]; ++k) {
      const std::int32_t b = nl.partner_index(k);
      const Vec3 pa = image_position(s, a, d), pb = image_position(s, b, d);
      const double rs = s.radius[a] + s.radius[b];
      const double dist = (pa - pb).norm();
      if (dist >= rs) continue;
      const double delta = rs - dist;
      e.max_overlap_ratio = std::max(e.max_overlap_ratio, delta / std::min(s.radius[a], s.radius[b]));
      const double R_eff = s.radius[a] * s.radius[b] / rs;
      const double k_h = hertz_stiffness(mt.pair(s.species[a], s.species[b]).E_eff, R_eff);
      const double both =
          (static_cast<std::size_t>(a) < s.n_owned()) + (static_cast<std::size_t>(b) < s.n_owned());
      e.elastic += 0.5 * both * 0.4 * k_h * delta * delta * std::sqrt(delta);
    }
  }
  for (std::size_t q = 0; q < sim.walls().size(); ++q) {
    const PlaneWall& w = sim.walls()[q];
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      const double delta = s.radius[i] - (s.x[i] - w.point).dot(w.normal);
      if (delta <= 0 || s.frozen(i)) continue;
      e.max_overlap_ratio = std::max(e.max_overlap_ratio, delta / s.radius[i]);
      const double k_h = hertz_stiffness(mt.pair(s.species[i], w.species).E_eff, s.radius[i]);
      e.elastic += 0.4 * k_h * delta * delta * std::sqrt(delta);
    }
  }
  return e;
}

double max_speed(const ParticleStore& s) {
  double v2 = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) v2 = std::max(v2, s.v[i].squaredNorm());
  return std::sqrt(v2);
}

}  // namespace sid
