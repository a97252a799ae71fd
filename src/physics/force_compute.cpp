#include "physics/force_compute.h"

#include <algorithm>

#include "neighbor/periodic_images.h"
#include "physics/contact_law.h"

namespace sid {

namespace {

// x_j placed at its periodic image relative to i (the same arithmetic for every copy of the contact).
SID_HOT_INLINE Vec3 partner_position(const ParticleStore& s, std::size_t i, std::size_t j, const Domain& d) {
  Vec3 xj = s.x[j];
  for (int a = 0; a < 3; ++a) {
    const int code = s.img[j][a] - s.img[i][a];
    if (code != 0) xj[a] += code * d.length(a);
  }
  return xj;
}

// Canonical contact of particles i (lower id) and j: j is placed at its image relative to i, so every
// copy of this contact (periodic duplicate, other rank) computes the same bits.
SID_HOT_INLINE bool canonical_contact(const ParticleStore& s, std::size_t i, std::size_t j, const Domain& d,
                                      const MaterialTable& mt, double dt, bool update, ContactHistory& h,
                                      ContactOutput& out) {
  const PairConstants& pc = mt.pair(s.species[i], s.species[j]);
  const bool torsion = mt.interaction().torsion;
  if (s.img[i] == s.img[j]) [[likely]] {
    return pair_contact_state(s.x[i], s.v[i], s.w[i], s.radius[i], s.mass[i], s.frozen(i), s.x[j], s.v[j],
                              s.w[j], s.radius[j], s.mass[j], s.frozen(j), pc, torsion, dt, h, out, update);
  }
  const Vec3 xj = partner_position(s, i, j, d);
  return pair_contact_state(s.x[i], s.v[i], s.w[i], s.radius[i], s.mass[i], s.frozen(i), xj, s.v[j], s.w[j],
                            s.radius[j], s.mass[j], s.frozen(j), pc, torsion, dt, h, out, update);
}

// x_i - x_j at the image of j relative to i (the contact's branch vector, for observers).
Vec3 branch_of(const ParticleStore& s, std::size_t i, std::size_t j, const Domain& d) {
  return s.x[i] - partner_position(s, i, j, d);
}

// Calls f(b) for every free owned grain b binned in the 27 cells around mover copy m (its partners this
// pass).
template <class F>
SID_HOT_INLINE void for_each_mover_partner(const ParticleStore& s, const NeighborList& nl, const Domain& d,
                                           std::int32_t m, F&& f) {
  const CellGrid& g = nl.grid;
  const auto c = g.coords(image_position(s, m, d));
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
        if (cx < 0 || cy < 0 || cz < 0 || cx >= g.dims[0] || cy >= g.dims[1] || cz >= g.dims[2]) continue;
        const std::int64_t lc = g.linear({cx, cy, cz});
        for (std::int32_t q = nl.cell_start[lc]; q < nl.cell_start[lc + 1]; ++q) {
          const std::int32_t b = nl.binned[q];
          if (static_cast<std::size_t>(b) >= s.n_owned() || s.frozen(b)) continue;
          f(b);
        }
      }
}

void keep_worse(const ParticleStore& s, std::size_t i, std::size_t j, const Domain& d, WorstOverlap& w) {
  if (s.id[i] > s.id[j]) std::swap(i, j);  // canonical orientation: the same bits on every rank count
  const double gap = (s.x[i] - partner_position(s, i, j, d)).norm() - s.radius[i] - s.radius[j];
  const double ratio = -gap / std::min(s.radius[i], s.radius[j]);
  if (!(ratio > w.ratio)) return;
  w.ratio = ratio;
  w.id_lo = std::min(s.id[i], s.id[j]);
  w.id_hi = std::max(s.id[i], s.id[j]);
}
}  // namespace

WorstOverlap worst_pair_overlap(const ParticleStore& s, const NeighborList& nl, const MoverContacts& movers,
                                const Domain& d) {
  WorstOverlap w;
  for (std::size_t r = 0; r + 1 < nl.row_start.size(); ++r)
    for (std::int32_t k = nl.row_start[r]; k < nl.row_start[r + 1]; ++k)
      keep_worse(s, static_cast<std::size_t>(nl.row_particle[r]),
                 static_cast<std::size_t>(nl.partner_index(k)), d, w);
  for (const std::int32_t m : movers.movers())  // mover pairs: the grains MoverContacts::compute meets
    for_each_mover_partner(s, nl, d, m, [&](std::int32_t b) { keep_worse(s, m, b, d, w); });
  return w;
}

void zero_forces(ParticleStore& s) {
  std::fill(s.f.begin(), s.f.end(), Vec3::Zero());
  std::fill(s.t.begin(), s.t.end(), Vec3::Zero());
}

template <class Sink>
void compute_pair_forces(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt,
                         double dt, bool update, ForcePassStats& st, Sink& sink) {
  const HistoryMode mode = mt.interaction().history;
  // Pass 1 (branch-free): compress the entries that may touch. About 2/3 of the Verlet entries are apart;
  // testing them inside the kernel loop costs a mispredicted branch each.
  const std::size_t rows = nl.row_particle.size();
  std::vector<std::uint32_t>& cand = nl.scratch_entry;
  std::vector<std::int32_t>& cand_row = nl.scratch_row;
  cand.resize(nl.pairs());
  cand_row.resize(nl.pairs());
  std::size_t nc = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::int32_t a = nl.row_particle[r];
    const Vec3 xa = s.x[a];
    const double ra = s.radius[a];
    const std::uint32_t ia = s.img[a].packed();
    for (std::int32_t k = nl.row_start[r]; k < nl.row_start[r + 1]; ++k) {
      const std::int32_t b = static_cast<std::int32_t>(nl.partner[k] & ~NeighborList::kLowerId);
      const double rs = ra + s.radius[b];
      const double dx = xa[0] - s.x[b][0], dy = xa[1] - s.x[b][1], dz = xa[2] - s.x[b][2];
      // Image pairs are decided by the exact test in the kernel.
      const bool maybe = (dx * dx + dy * dy + dz * dz < rs * rs) | (s.img[b].packed() != ia);
      cand[nc] = static_cast<std::uint32_t>(k);
      cand_row[nc] = a;
      nc += maybe;
    }
  }
  // Pass 2: the contacts, in list order, so every particle still sums its contributions in partner-key order.
  ContactOutput out;
  const std::uint32_t pass = ++nl.pass;
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t k = cand[c];
    const std::int32_t a = cand_row[c];
    const std::uint32_t e = nl.partner[k];
    const std::int32_t b = static_cast<std::int32_t>(e & ~NeighborList::kLowerId);
    const bool swap = e & NeighborList::kLowerId;
    const std::size_t i = swap ? b : a, j = swap ? a : b;
    std::uint32_t sl = nl.slot[k];
    ContactHistory fresh;
    ContactHistory* h = &fresh;
    bool stale = false;
    if (sl != NeighborList::kNoSlot) {
      h = &nl.histories[sl];
      if (nl.touched_pass[sl] + 1 != pass) {  // not touching at the previous pass
        stale = !h->empty();
        if (mode == HistoryMode::kContact) h->clear();  // the kernel reads h only if the pair touches now
      }
    }
    const bool touch = canonical_contact(s, i, j, d, mt, dt, update, *h, out);
    if (touch) {
      // Counted once over all copies of a contact: by the copy whose lower-id grain is owned here.
      const std::size_t owned_lo = i < s.n_owned();
      st.stale_springs += stale & owned_lo;
      if (sl == NeighborList::kNoSlot) nl.slot[k] = sl = nl.new_slot(fresh);
      nl.touched_pass[sl] = pass;
      s.f[i] += out.force_i;
      s.f[j] -= out.force_i;
      s.t[i] += out.torque_i;
      s.t[j] += out.torque_j;
      st.contacts += owned_lo;
      if constexpr (Sink::kRecords)
        sink.add({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), out.force_i,
                  branch_of(s, i, j, d), out.normal_force, out.overlap});
    }
  }
}
template void compute_pair_forces(ParticleStore&, NeighborList&, const Domain&, const MaterialTable&, double,
                                  bool, ForcePassStats&, NoContacts&);
template void compute_pair_forces(ParticleStore&, NeighborList&, const Domain&, const MaterialTable&, double,
                                  bool, ForcePassStats&, ContactBuffer&);

void MoverContacts::index(const ParticleStore& s) {
  movers_.clear();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.mover(i)) movers_.push_back(static_cast<std::int32_t>(i));
  std::sort(movers_.begin(), movers_.end(), [&](std::int32_t a, std::int32_t b) {
    return s.id[a] != s.id[b] ? s.id[a] < s.id[b] : s.img[a] < s.img[b];
  });
  prune_at_next_pass_ = true;
}

template <class Sink>
void MoverContacts::compute(ParticleStore& s, const NeighborList& nl, const Domain& d,
                            const MaterialTable& mt, double dt, bool update, ForcePassStats& st, Sink& sink) {
  const HistoryMode mode = mt.interaction().history;
  const std::uint32_t pass = nl.pass;  // the pair pass of this force pass numbers it
  ContactOutput out;
  for (std::size_t u = 0; u < movers_.size(); ++u) {
    const std::int32_t m = movers_[u];
    if (u == 0 || s.id[movers_[u - 1]] != s.id[m]) history_.open_group();  // keys of another mover from here
    for_each_mover_partner(s, nl, d, m, [&](std::int32_t b) {
      const bool mb = s.id[m] < s.id[b];
      const std::size_t i = mb ? m : b, j = mb ? b : m;
      // Keyed by ids alone: at most one image of the mover can touch the grain.
      const PairKey key{s.id[i], s.id[j]};
      TrackedHistory* const held = history_.find(key);  // also a write of this pass by another image
      ContactHistory h;
      bool stale = false;
      if (held) {
        stale = held->last_pass + 1 != pass && !held->h.empty();
        // kContact: a contact not touching at the previous pass starts afresh
        if (mode == HistoryMode::kLiggghts || held->last_pass + 1 == pass) h = held->h;
      }
      if (canonical_contact(s, i, j, d, mt, dt, update, h, out)) {
        st.stale_springs += stale;
        // Only the free particle's side counts: the mover is frozen (its force is discarded).
        if (mb) {
          s.f[b] -= out.force_i;
          s.t[b] += out.torque_j;
        } else {
          s.f[b] += out.force_i;
          s.t[b] += out.torque_i;
        }
        ++st.contacts;
        if (held)
          *held = TrackedHistory{h, pass};
        else
          history_.add(key, TrackedHistory{h, pass});
        if constexpr (Sink::kRecords)
          sink.add({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), out.force_i,
                    branch_of(s, i, j, d), out.normal_force, out.overlap});
      }
    });
  }
  history_.merge_pending();
  // Movers are not in the Verlet list, so the list's lifetime rule is applied here: at the first pass after
  // a build (whose positions are the build's) only contacts touching now keep their springs.
  if (prune_at_next_pass_) {
    history_.erase_if([&](const MoverHistoryTable::Entry& e) { return e.second.last_pass != pass; });
    prune_at_next_pass_ = false;
  }
}

template void MoverContacts::compute(ParticleStore&, const NeighborList&, const Domain&, const MaterialTable&,
                                     double, bool, ForcePassStats&, NoContacts&);
template void MoverContacts::compute(ParticleStore&, const NeighborList&, const Domain&, const MaterialTable&,
                                     double, bool, ForcePassStats&, ContactBuffer&);

WallCandidates wall_candidates(const ParticleStore& s, const std::vector<PlaneWall>& walls, double skin) {
  WallCandidates c(walls.size());
  for (std::size_t q = 0; q < walls.size(); ++q)
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      if (s.frozen(i)) continue;  // wall forces on frozen particles are discarded
      if ((s.x[i] - walls[q].point).dot(walls[q].normal) < s.radius[i] + skin)
        c[q].push_back(static_cast<std::int32_t>(i));
    }
  return c;
}

template <class Sink>
void compute_wall_forces(ParticleStore& s, const std::vector<PlaneWall>& walls, const WallCandidates& cand,
                         const MaterialTable& mt, double dt, bool update, ForcePassStats& st, Sink& sink) {
  const int nw = static_cast<int>(walls.size());
  ContactOutput out;
  for (int q = 0; q < nw; ++q) {
    const PlaneWall& wall = walls[q];
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << q);
    for (const std::int32_t i : cand[q]) {
      const double dist = (s.x[i] - wall.point).dot(wall.normal);
      if (dist >= s.radius[i]) {
        if (s.wall_touch[i] & bit) {  // LIGGGHTS' wall model forgets the contact once it separates
          s.wall_history.clear(i, q);
          s.wall_touch[i] &= static_cast<std::uint8_t>(~bit);
        }
        continue;
      }
      s.wall_touch[i] |= bit;
      if (wall_contact_state(s.x[i], s.v[i], s.w[i], s.radius[i], s.mass[i], wall.point, wall.normal,
                             Vec3::Zero(), mt.wall(s.species[i], wall.species), dt, s.wall_history.at(i, q),
                             out, update)) {
        s.f[i] += out.force_i;
        s.t[i] += out.torque_i;
        ++st.contacts;
        if constexpr (Sink::kRecords)
          sink.add({i, -1 - q, out.force_i, dist * wall.normal, out.normal_force, out.overlap});
      }
    }
  }
}
template void compute_wall_forces(ParticleStore&, const std::vector<PlaneWall>&, const WallCandidates&,
                                  const MaterialTable&, double, bool, ForcePassStats&, NoContacts&);
template void compute_wall_forces(ParticleStore&, const std::vector<PlaneWall>&, const WallCandidates&,
                                  const MaterialTable&, double, bool, ForcePassStats&, ContactBuffer&);

void add_gravity(ParticleStore& s, const Vec3& g) {
  for (std::size_t i = 0; i < s.n_owned(); ++i) s.f[i] += s.mass[i] * g;
}

void add_viscous(ParticleStore& s, double gamma) {
  for (std::size_t i = 0; i < s.n_owned(); ++i) s.f[i] -= gamma * s.v[i];
}

void apply_freeze(ParticleStore& s) {
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (s.frozen(i)) {
      s.f[i].setZero();
      s.t[i].setZero();
    }
}

}  // namespace sid
