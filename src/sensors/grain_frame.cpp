#include "sensors/grain_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "engine/simulation.h"

namespace sid {

GrainFrame swap_xy(GrainFrame f) {
  auto swap = [](Vec3& a) { std::swap(a[0], a[1]); };
  swap(f.lo), swap(f.hi);
  std::swap(f.bounds[0], f.bounds[1]);
  for (GrainState& g : f.grains) {
    swap(g.x), swap(g.v), swap(g.f);
    std::swap(g.stress[0], g.stress[1]);  // xx <-> yy
    std::swap(g.stress[4], g.stress[5]);  // xz <-> yz (xy stays)
  }
  return f;
}

std::vector<GrainContact> contacts_from_positions(const GrainFrame& f) {
  const auto& g = f.grains;
  double r_max = 0;
  for (const GrainState& a : g) r_max = std::max(r_max, a.radius);
  const double cell = std::max(2.0 * r_max, 1e-12);
  bool periodic[3];
  int n[3];
  for (int a = 0; a < 3; ++a) {
    periodic[a] = f.bounds[a] == "pp";
    n[a] = std::max(1, static_cast<int>(std::floor((f.hi[a] - f.lo[a]) / cell)));
  }
  // Cells of at least one diameter: a contact lies in the same or a neighbouring cell.
  auto coord = [&](const Vec3& x, int a) {
    const double u = (x[a] - f.lo[a]) / (f.hi[a] - f.lo[a]) * n[a];
    return std::clamp(static_cast<int>(std::floor(u)), 0, n[a] - 1);
  };
  auto key = [&](int cx, int cy, int cz) { return (static_cast<std::int64_t>(cx) * n[1] + cy) * n[2] + cz; };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < g.size(); ++i)
    cells[key(coord(g[i].x, 0), coord(g[i].x, 1), coord(g[i].x, 2))].push_back(i);
  std::vector<GrainContact> out;
  for (std::size_t i = 0; i < g.size(); ++i) {
    const int c[3] = {coord(g[i].x, 0), coord(g[i].x, 1), coord(g[i].x, 2)};
    std::vector<std::int64_t> seen;  // a narrow periodic axis maps two offsets onto one cell
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          int q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          bool skip = false;
          for (int a = 0; a < 3; ++a) {
            if (q[a] >= 0 && q[a] < n[a]) continue;
            if (periodic[a])
              q[a] = (q[a] + n[a]) % n[a];
            else
              skip = true;
          }
          if (skip) continue;
          const std::int64_t k = key(q[0], q[1], q[2]);
          if (std::find(seen.begin(), seen.end(), k) != seen.end()) continue;
          seen.push_back(k);
          const auto it = cells.find(k);
          if (it == cells.end()) continue;
          for (const std::size_t j : it->second) {
            if (g[j].id <= g[i].id) continue;
            Vec3 d = g[i].x - g[j].x;
            for (int a = 0; a < 3; ++a)
              if (periodic[a]) {
                const double L = f.hi[a] - f.lo[a];
                d[a] -= L * std::round(d[a] / L);
              }
            const double gap = g[i].radius + g[j].radius - d.norm();
            if (gap > 0) out.push_back({g[i].id, g[j].id, gap});
          }
        }
  }
  std::sort(out.begin(), out.end(), [](const GrainContact& a, const GrainContact& b) {
    return a.id1 != b.id1 ? a.id1 < b.id1 : a.id2 < b.id2;
  });
  return out;
}

StepContacts step_contacts(const Simulation& sim, const std::vector<ContactRecord>& records) {
  const ParticleStore& s = sim.store();
  const std::size_t n = s.n_owned();
  StepContacts out;
  out.ids.assign(s.id.begin(), s.id.begin() + static_cast<std::ptrdiff_t>(n));
  out.virial.assign(n, std::array<double, 6>{});
  for (const ContactRecord& c : records) {
    if (c.j < 0) continue;  // a wall
    const bool own_i = static_cast<std::size_t>(c.i) < n, own_j = static_cast<std::size_t>(c.j) < n;
    if (!own_i && !own_j) continue;
    const Vec3& b = c.branch;
    const Vec3& fi = c.force_i;
    const double w[6] = {b[0] * fi[0], b[1] * fi[1], b[2] * fi[2], b[0] * fi[1], b[0] * fi[2], b[1] * fi[2]};
    const std::int64_t id_i = s.id[c.i], id_j = s.id[c.j];
    for (const std::int32_t k : {c.i, c.j}) {
      if (s.mover(k)) {
        MoverVirial m{s.id[k], k == c.i ? id_j : id_i, {}};
        for (int a = 0; a < 6; ++a) m.w[a] = 0.5 * w[a];
        out.movers.push_back(m);
      } else if (static_cast<std::size_t>(k) < n) {
        for (int a = 0; a < 6; ++a) out.virial[k][a] += 0.5 * w[a];
      }
    }
    out.contacts.push_back({std::min(id_i, id_j), std::max(id_i, id_j), c.overlap});
  }
  return out;
}

GrainFrame local_grain_frame(const Simulation& sim, const StepContacts& c) {
  const ParticleStore& s = sim.store();
  const Domain& d = sim.settings().domain;
  GrainFrame f;
  f.timestep = sim.counters().step;
  f.lo = d.lo, f.hi = d.hi;
  for (int a = 0; a < 3; ++a)  // a free top is the decks' shrink-wrapped "fm"
    f.bounds[a] = d.periodic[a] ? "pp" : (a == 2 && sim.settings().open_top ? "fm" : "ff");
  const std::size_t n = s.n_owned();
  // The step's virial per grain by id: the store may have been reordered since (a setup pass rebuilds).
  std::vector<std::size_t> from(n);
  const bool same_order = c.ids.size() == n && std::equal(c.ids.begin(), c.ids.end(), s.id.begin());
  if (!same_order) {
    std::vector<std::size_t> by_id(c.ids.size());
    for (std::size_t k = 0; k < by_id.size(); ++k) by_id[k] = k;
    std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return c.ids[a] < c.ids[b]; });
    for (std::size_t i = 0; i < n; ++i) {
      const auto it = std::lower_bound(by_id.begin(), by_id.end(), s.id[i],
                                       [&](std::size_t k, std::int64_t id) { return c.ids[k] < id; });
      if (it == by_id.end() || c.ids[*it] != s.id[i])
        throw std::logic_error("post dump: grain " + std::to_string(s.id[i]) + " not in the step's contacts");
      from[i] = *it;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) from[i] = i;
  }
  f.grains.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    GrainState g;
    g.id = s.id[i];
    g.type = s.species[i] + 1;
    g.x = s.x[i], g.v = s.v[i], g.f = s.f[i];
    g.radius = s.radius[i];
    g.mass = s.mass[i];
    const Vec3& v = g.v;
    const double m = g.mass;  // m v v in sample_sensors' order of operations
    const double kin[6] = {m * v[0] * v[0], m * v[1] * v[1], m * v[2] * v[2],
                           m * v[0] * v[1], m * v[0] * v[2], m * v[1] * v[2]};
    for (int a = 0; a < 6; ++a) g.stress[a] = -(kin[a] + c.virial[from[i]][a]);
    f.grains.push_back(g);
  }
  f.contacts = c.contacts;
  f.has_contacts = true;
  return f;
}

void merge_frame(GrainFrame& f, std::vector<MoverVirial> movers) {
  std::sort(f.grains.begin(), f.grains.end(),
            [](const GrainState& a, const GrainState& b) { return a.id < b.id; });
  auto less = [](const GrainContact& a, const GrainContact& b) {
    if (a.id1 != b.id1) return a.id1 < b.id1;
    if (a.id2 != b.id2) return a.id2 < b.id2;
    return a.delta < b.delta;
  };
  std::sort(f.contacts.begin(), f.contacts.end(), less);
  f.contacts.erase(std::unique(f.contacts.begin(), f.contacts.end(),
                               [](const GrainContact& a, const GrainContact& b) {
                                 return a.id1 == b.id1 && a.id2 == b.id2;
                               }),
                   f.contacts.end());
  std::sort(movers.begin(), movers.end(), [](const MoverVirial& a, const MoverVirial& b) {
    return a.id != b.id ? a.id < b.id : a.partner < b.partner;
  });
  for (const MoverVirial& m : movers) {
    const auto it = std::lower_bound(f.grains.begin(), f.grains.end(), m.id,
                                     [](const GrainState& g, std::int64_t id) { return g.id < id; });
    if (it == f.grains.end() || it->id != m.id) continue;  // a mover already removed
    for (int a = 0; a < 6; ++a) it->stress[a] -= m.w[a];
  }
}

}  // namespace sid
