#include "sensors/bed_measurements.h"

#include <cmath>

#include "neighbor/periodic_images.h"
#include "physics/force_compute.h"

namespace sid {

namespace {

// f(pi, pj, force_i) for every grain-grain contact of the current state, counted once over all ranks (by the
// owner of its lower-id grain), frozen pairs left out; pi, pj are the positions the contact is seen at. The
// force is the whole contact law's (normal and tangential springs, rolling, cohesion) as the pass computes
// it: the Love-Weber stress is sigma V = sum over contacts of f (x) l, l the branch vector.
template <class F>
void for_each_counted_grain_contact(const Simulation& sim, F&& f) {
  const ParticleStore& s = sim.store();
  const Domain& d = sim.settings().domain;
  for (const ContactRecord& c : sim.contacts_now()) {
    if (c.j < 0 || s.mover(c.i) || s.mover(c.j)) continue;  // grain pairs only
    const std::size_t i = c.i, j = c.j;
    const std::size_t lo = s.id[i] < s.id[j] ? i : j;
    if (lo >= s.n_owned() || (s.frozen(i) && s.frozen(j))) continue;
    f(image_position(s, i, d), image_position(s, j, d), c.force_i);
  }
}

}  // namespace

OverlapBins pair_overlaps_by_depth(const Simulation& sim, double surface, double bin, int bins, double x_lo,
                                   double x_hi) {
  OverlapBins o;
  o.bin = bin;
  o.sum.assign(bins, 0.0);
  o.count.assign(bins, 0.0);
  o.stress_zz.assign(bins, 0.0);
  o.stress_xx.assign(bins, 0.0);
  o.stress_zz_whole.assign(bins, 0.0);
  o.x_lo = x_lo;
  o.x_hi = x_hi;
  const ParticleStore& s = sim.store();
  const NeighborList& nl = sim.neighbors();
  const Domain& d = sim.settings().domain;
  for (std::size_t r = 0; r + 1 < nl.row_start.size(); ++r) {
    const std::int32_t a = nl.row_particle[r];
    for (std::int32_t k = nl.row_start[r]; k < nl.row_start[r + 1]; ++k) {
      const std::int32_t b = nl.partner_index(k);
      const std::int32_t lo = s.id[a] < s.id[b] ? a : b;
      if (static_cast<std::size_t>(lo) >= s.n_owned()) continue;  // the lower id's owner counts it
      if (s.frozen(a) && s.frozen(b)) continue;
      const Vec3 pa = image_position(s, a, d), pb = image_position(s, b, d);
      const double delta = s.radius[a] + s.radius[b] - (pa - pb).norm();
      if (delta <= 0) continue;
      const double depth = surface - 0.5 * (pa[2] + pb[2]);
      const int kb = static_cast<int>(std::floor(depth / bin));
      if (kb < 0 || kb >= bins) continue;
      o.sum[kb] += delta;
      o.count[kb] += 1;
    }
  }
  for_each_counted_grain_contact(sim, [&](const Vec3& pi, const Vec3& pj, const Vec3& f) {
    const int kb = static_cast<int>(std::floor((surface - 0.5 * (pi[2] + pj[2])) / bin));
    if (kb < 0 || kb >= bins) return;
    o.stress_zz_whole[kb] += f[2] * (pi[2] - pj[2]);
    const double xm = 0.5 * (pi[0] + pj[0]);
    if (xm < x_lo || xm >= x_hi) return;
    o.stress_zz[kb] += f[2] * (pi[2] - pj[2]);
    o.stress_xx[kb] += f[0] * (pi[0] - pj[0]);
  });
  return o;
}

StressBands stress_bands(const Simulation& sim, double floor, double top, int n, double x_lo, double x_hi) {
  StressBands b;
  b.stress_zz.assign(n, 0.0);
  b.stress_xx.assign(n, 0.0);
  b.weight_above.assign(n, 0.0);
  const ParticleStore& s = sim.store();
  const double h = (top - floor) / n, g = sim.settings().gravity.norm();
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    for (int k = 0; k < n; ++k)
      if (s.x[i][2] > floor + (k + 0.5) * h) b.weight_above[k] += s.mass[i] * g;
  for_each_counted_grain_contact(sim, [&](const Vec3& pi, const Vec3& pj, const Vec3& f) {
    const Vec3 m = 0.5 * (pi + pj);
    const int k = static_cast<int>(std::floor((m[2] - floor) / h));
    if (k < 0 || k >= n || m[0] < x_lo || m[0] >= x_hi) return;
    b.stress_zz[k] += f[2] * (pi[2] - pj[2]);
    b.stress_xx[k] += f[0] * (pi[0] - pj[0]);
  });
  return b;
}

SettleState settle_state(const Simulation& sim) {
  SettleState st;
  const ParticleStore& s = sim.store();
  const double g = sim.settings().gravity.norm(), gamma = sim.settings().viscous;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    if (s.frozen(i)) continue;
    const double v2 = s.v[i].squaredNorm();
    st.max_speed = std::max(st.max_speed, std::sqrt(v2));
    st.kinetic_sum +=
        0.5 * s.mass[i] * v2 + 0.2 * s.mass[i] * s.radius[i] * s.radius[i] * s.w[i].squaredNorm();
    st.free_count += 1;
    st.vz_sum += s.v[i][2];
    // Static balance is of the contacts against gravity: a bed sinking through the viscous damping at its
    // terminal speed has a small net force but carries no weight (measured: a heavy fill, issue 15).
    st.net_force_sum += (s.f[i] + gamma * s.v[i]).norm();
    st.weight_sum += s.mass[i] * g;
  }
  return st;
}

std::int64_t count_faster(const Simulation& sim, double v) {
  const ParticleStore& s = sim.store();
  std::int64_t n = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (!s.frozen(i) && s.v[i].squaredNorm() > v * v) ++n;
  return n;
}

}  // namespace sid
