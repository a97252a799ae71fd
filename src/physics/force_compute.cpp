#include "physics/force_compute.h"

#include <algorithm>

#include "neighbor/periodic_images.h"
#include "physics/contact_batch.h"
#include "physics/contact_law.h"
#include "physics/lane_rows.h"

namespace sid {

namespace {

// The batched pair law pays where the compiler vectorises it: with AVX (blends, or AVX-512 masks).
#if defined(__AVX__)
constexpr bool kBatchedPairs = true;
#else
constexpr bool kBatchedPairs = false;
#endif

// x_j placed at its periodic image relative to i (the same arithmetic for every copy of the contact).
SID_HOT_INLINE Vec3 partner_position(const ParticleStore& s, std::size_t i, std::size_t j, const Domain& d) {
  Vec3 xj = s.x[j];
  for (int a = 0; a < 3; ++a) {
    const int code = s.img[j][a] - s.img[i][a];
    if (code != 0) xj[a] += code * d.length(a);
  }
  return xj;
}

// The candidate scan keeps pairs up to this factor above the touching distance squared. It places an
// image partner in the row grain's frame, the kernel in the lower-id grain's: the two differ by a few ulps
// of the periodic coordinates, at most 8e-16 (|x| + L) / (R_i + R_j) relative, which this covers while that
// ratio is below kScanRange (image_scan_is_exact).
constexpr double kScanMargin = 1.0 + 1e-9;
constexpr double kScanRange = 1e6;

// Whether the scan's test of image pairs keeps every pair the kernel may count: the periodic coordinates
// (positions drift a skin out of the box between builds) are small enough against the grains.
bool image_scan_is_exact(const Domain& d, double skin, double min_radius) {
  for (int a = 0; a < 3; ++a) {
    const double extent = std::max(std::abs(d.lo[a]), std::abs(d.hi[a])) + d.length(a) + skin;
    if (d.periodic[a] && !(extent < kScanRange * 2.0 * min_radius)) return false;
  }
  return true;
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

// The Verlet entry e (its partner field) of row particle a as a contact: (i, j) with i the lower global id.
SID_HOT_INLINE std::pair<std::size_t, std::size_t> oriented_pair(std::uint32_t e, std::int32_t a) {
  const std::size_t b = e & NeighborList::kIndexMask;
  return (e & NeighborList::kLowerId) ? std::pair<std::size_t, std::size_t>{b, a}
                                      : std::pair<std::size_t, std::size_t>{a, b};
}

// The history in slot sl for this pass. One not touching at the previous pass is `stale` when it still holds
// springs; HistoryMode::kContact clears it (the kernel reads it only if the pair touches now).
SID_HOT_INLINE ContactHistory& current_history(NeighborList& nl, std::uint32_t sl, std::uint32_t pass,
                                               HistoryMode mode, bool& stale) {
  ContactHistory& h = nl.histories[sl];
  if (nl.touched_pass[sl] + 1 != pass) {
    stale = !h.empty();
    if (mode == HistoryMode::kContact) h.clear();
  }
  return h;
}

SID_HOT_INLINE ContactHistory lane_history(const PairBatch& b, int l) {
  ContactHistory h;
  h.xi = Vec3(b.xi0[l], b.xi1[l], b.xi2[l]);
  h.Mh = Vec3(b.mh0[l], b.mh1[l], b.mh2[l]);
  return h;
}

// The constants every pair shares when the table has one value (one species, or species alike), else null.
const PairConstants* uniform_constants(const MaterialTable& mt) {
  const PairConstants& p = mt.pair(0, 0);
  for (int a = 0; a < mt.species_count(); ++a)
    for (int b = 0; b < mt.species_count(); ++b) {
      const PairConstants& q = mt.pair(a, b);
      if (q.E_eff != p.E_eff || q.G_eff != p.G_eff || q.damping_factor != p.damping_factor ||
          q.shear_damping_ratio != p.shear_damping_ratio || q.friction != p.friction ||
          q.rolling_friction != p.rolling_friction || q.rolling_damping != p.rolling_damping ||
          q.cohesion != p.cohesion)
        return nullptr;
    }
  return &p;
}

template <bool kUniform, bool kUpdate>
void evaluate_batch(PairBatch& b, const PairConstants& pc, bool torsion, double dt) {
  if (torsion)
    pair_contacts<kUniform, kUpdate, true>(b, pc, dt);
  else
    pair_contacts<kUniform, kUpdate, false>(b, pc, dt);
}
void evaluate_batch(PairBatch& b, const PairConstants* uniform, bool torsion, bool update, double dt) {
  static const PairConstants kPerLane{};  // unused by the mixed-species kernel
  if (uniform) {
    if (update)
      evaluate_batch<true, true>(b, *uniform, torsion, dt);
    else
      evaluate_batch<true, false>(b, *uniform, torsion, dt);
  } else if (update) {
    evaluate_batch<false, true>(b, kPerLane, torsion, dt);
  } else {
    evaluate_batch<false, false>(b, kPerLane, torsion, dt);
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

namespace {
// One force pass over the Verlet list, in phases: the scan keeps the entries that may touch, batches of
// kPairBatch candidates are filled into lanes, evaluated on all lanes at once (SIMD) and added back in list
// order, so every particle still sums its contributions in partner-key order.
template <class Sink>
class PairPass {
 public:
  PairPass(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt, double dt,
           bool update, Sink& sink)
      : s_(s),
        nl_(nl),
        d_(d),
        mt_(mt),
        sink_(sink),
        dt_(dt),
        update_(update),
        mode_(mt.interaction().history),
        torsion_(mt.interaction().torsion),
        pass_(++nl.pass),
        uniform_(uniform_constants(mt)),
        same_grains_(nl.same_grains),
        shifts_(d),
        keep_images_(!image_scan_is_exact(d, nl.skin, nl.min_radius)),
        cand_(nl.scratch_candidates) {
    cand_.resize(nl.longest_row + kPendingCandidates);
    if (same_grains_) batch_.set_grains(nl.grain_radius, nl.grain_mass);
  }

  // Scans every row, running batches as they fill, then the rest; adds the counts to st.
  void run(ForcePassStats& st) {
    if (same_grains_)
      scan_rows<true>();
    else
      scan_rows<false>();
    drain(true);
    st.stale_springs += stale_springs_;
    st.contacts += contacts_;
  }

 private:
  // Candidates waiting for their batches: the scan runs ahead by about kPendingCandidates (tight loops,
  // and the partners just scanned still in L2), plus one row.
  static constexpr std::size_t kPendingCandidates = 2048;

  // The scan (branch-free but for the rare image pairs) keeps the entries that may touch: about 2/3 of the
  // Verlet entries are apart, and testing them inside the kernel would cost a mispredicted branch each.
  // Batches run as soon as they fill, while the partners just scanned are still in cache. A monodisperse bed
  // has one touching distance: no radius to load per entry.
  template <bool kSameGrains>
  void scan_rows() {
    const double* const X = s_.x.data()->data();
    const double* const Rad = s_.radius.data();
    const NeighborList::Entry* const E = nl_.entries.data();
    const double same_cut2 = 4.0 * nl_.grain_radius * nl_.grain_radius * kScanMargin;
    const std::size_t rows = nl_.row_particle.size();
    for (std::size_t r = 0; r < rows; ++r) {
      const std::int32_t a = nl_.row_particle[r];
      const double xa0 = X[3 * a], xa1 = X[3 * a + 1], xa2 = X[3 * a + 2];
      const double ra = Rad[a];
      for (std::int32_t k = nl_.row_start[r]; k < nl_.row_start[r + 1]; ++k) {
        const std::uint32_t e = E[k].partner;
        const std::size_t b = e & NeighborList::kIndexMask;
        const double* const sh = shifts_.offset[(e & NeighborList::kShiftMask) >> NeighborList::kShiftShift];
        const double dx = xa0 - (X[3 * b] + sh[0]), dy = xa1 - (X[3 * b + 1] + sh[1]),
                     dz = xa2 - (X[3 * b + 2] + sh[2]);
        // The kernel's touch test decides; the margin keeps every pair it could count despite rounding.
        double cut2 = same_cut2;
        if constexpr (!kSameGrains) {
          const double rs = ra + Rad[b];
          cut2 = rs * rs * kScanMargin;
        }
        const bool image = (e & NeighborList::kShiftMask) != 0;
        const bool maybe = (dx * dx + dy * dy + dz * dz < cut2) | (image & keep_images_);
        cand_[nc_] = {static_cast<std::uint32_t>(k), a, E[k]};
        nc_ += maybe;
      }
      if (nc_ >= kPendingCandidates) drain(false);
    }
  }

  // Runs the full batches of the pending candidates (all of them with `last`) and keeps the rest in front.
  void drain(bool last) {
    std::size_t c0 = 0;
    for (; c0 + kPairBatch <= nc_; c0 += kPairBatch) run_lanes(c0, kPairBatch);
    if (last && c0 < nc_) {
      run_lanes(c0, static_cast<int>(nc_ - c0));
      c0 = nc_;
    }
    for (std::size_t q = c0; q < nc_; ++q) {
      cand_[q - c0] = cand_[q];
    }
    nc_ -= c0;
  }

  // Without AVX the batch loop cannot be vectorised and its selects (both arms on every lane) make it slower
  // than the scalar law: such builds (the portable preset) evaluate the candidates one by one, in the same
  // order.
  void run_lanes(std::size_t c0, int lanes) {
    if constexpr (kBatchedPairs) {
      prefetch_lanes(c0 + kPairBatch, c0 + 2 * kPairBatch);
      fill_lanes(c0, lanes);
      if (lanes < kPairBatch) batch_.pad(lanes, same_grains_);
      evaluate_batch(batch_, uniform_, torsion_, update_, dt_);
      add_lanes(lanes);
    } else {
      run_scalar(c0, lanes);
    }
  }

  // The state of the candidates [q0, q1) (those pending) towards the cache, the next batch's: the partners'
  // v, w, f and t (the partner is the leading edge of the list: on a bed larger than the cache, the first
  // touch of a grain in the pass) and the histories.
  SID_HOT_INLINE void prefetch_lanes(std::size_t q0, std::size_t q1) {
    q1 = std::min(q1, nc_);
    const ContactHistory* const H = nl_.histories.data();
    const std::uint32_t* const P = nl_.touched_pass.data();
    const Vec3 *const V = s_.v.data(), *const W = s_.w.data();
    const Vec3 *const F = s_.f.data(), *const T = s_.t.data();
    for (std::size_t q = q0; q < q1; ++q) {
      const std::size_t b = cand_[q].pair.partner & NeighborList::kIndexMask;
      __builtin_prefetch(V + b);
      __builtin_prefetch(W + b);
      __builtin_prefetch(F + b, 1);
      __builtin_prefetch(T + b, 1);
      const std::uint32_t sl = cand_[q].pair.slot;
      if (sl == NeighborList::kNoSlot) continue;
      __builtin_prefetch(H + sl);
      __builtin_prefetch(P + sl);
    }
  }

  // The state of the contacts cand[c0, c0 + lanes) into the lanes: i the lower id, j at its image
  // relative to i (the same arithmetic for every copy of the contact, so every rank computes the same bits).
  SID_HOT_INLINE void fill_lanes(std::size_t c0, int lanes) {
    const double* __restrict const X = s_.x.data()->data();
    const double* __restrict const V = s_.v.data()->data();
    const double* __restrict const W = s_.w.data()->data();
    const double* __restrict const Rad = s_.radius.data();
    const double* __restrict const Mass = s_.mass.data();
    const std::uint8_t* __restrict const Flags = s_.flags.data();
    const std::size_t n = s_.size();
    PairBatch& batch = batch_;
    int image_lanes[kPairBatch], n_image = 0;
    // Per lane: the pair, its history, flags and constants.
    for (int l = 0; l < lanes; ++l) {
      const NeighborList::Candidate& cd = cand_[c0 + l];
      const std::uint32_t k = cd.entry;
      const auto [i, j] = oriented_pair(cd.pair.partner, cd.row);
      const std::uint32_t sl = cd.pair.slot;
      bool stale = false;
      lane_history_[l] =
          sl != NeighborList::kNoSlot ? current_history(nl_, sl, pass_, mode_, stale).xi.data() : kNoHistory;
      if (!same_grains_) {
        batch.Ri[l] = Rad[i], batch.Rj[l] = Rad[j];
        batch.mi[l] = Mass[i], batch.mj[l] = Mass[j];
      }
      batch.frozen_i[l] = static_cast<double>(Flags[i] & kFrozen);
      batch.frozen_j[l] = static_cast<double>(Flags[j] & kFrozen);
      if (!uniform_) batch.set_constants(l, mt_.pair(s_.species[i], s_.species[j]));
      image_lanes[n_image] = l;
      n_image += (cd.pair.partner & NeighborList::kShiftMask) != 0;
      lane_i_[l] = static_cast<std::int32_t>(i);
      lane_j_[l] = static_cast<std::int32_t>(j);
      lane_k_[l] = k;
      lane_slot_[l] = sl;
      lane_stale_[l] = stale;
    }
    // The lanes past the last of a partial group copy lane 0 (pad() then overwrites them).
    const int filled = (lanes + 3) & ~3;
    for (int l = lanes; l < filled; ++l) {
      lane_i_[l] = lane_i_[0];
      lane_j_[l] = lane_j_[0];
      lane_history_[l] = kNoHistory;
    }
    // Kinematics and histories four lanes at a time: rows of the store transposed into the lanes.
    for (int l = 0; l < filled; l += 4) {
      const std::size_t i0 = lane_i_[l], i1 = lane_i_[l + 1], i2 = lane_i_[l + 2], i3 = lane_i_[l + 3];
      const std::size_t j0 = lane_j_[l], j1 = lane_j_[l + 1], j2 = lane_j_[l + 2], j3 = lane_j_[l + 3];
      rows_to_columns3<0>(vec3_row(X, i0, n) - vec3_row(X, j0, n), vec3_row(X, i1, n) - vec3_row(X, j1, n),
                          vec3_row(X, i2, n) - vec3_row(X, j2, n), vec3_row(X, i3, n) - vec3_row(X, j3, n),
                          batch.dx + l, batch.dy + l, batch.dz + l);
      rows_to_columns3<0>(vec3_row(V, i0, n) - vec3_row(V, j0, n), vec3_row(V, i1, n) - vec3_row(V, j1, n),
                          vec3_row(V, i2, n) - vec3_row(V, j2, n), vec3_row(V, i3, n) - vec3_row(V, j3, n),
                          batch.vx + l, batch.vy + l, batch.vz + l);
      rows_to_columns3<0>(vec3_row(W, i0, n), vec3_row(W, i1, n), vec3_row(W, i2, n), vec3_row(W, i3, n),
                          batch.wix + l, batch.wiy + l, batch.wiz + l);
      rows_to_columns3<0>(vec3_row(W, j0, n), vec3_row(W, j1, n), vec3_row(W, j2, n), vec3_row(W, j3, n),
                          batch.wjx + l, batch.wjy + l, batch.wjz + l);
      // A history is six doubles (xi, Mh): rows (xi, Mh0) and (xi2, Mh), both inside it.
      const double *h0 = lane_history_[l], *h1 = lane_history_[l + 1], *h2 = lane_history_[l + 2],
                   *h3 = lane_history_[l + 3];
      rows_to_columns3<0>(load_quad(h0), load_quad(h1), load_quad(h2), load_quad(h3), batch.xi0 + l,
                          batch.xi1 + l, batch.xi2 + l);
      rows_to_columns3<1>(load_quad(h0 + 2), load_quad(h1 + 2), load_quad(h2 + 2), load_quad(h3 + 2),
                          batch.mh0 + l, batch.mh1 + l, batch.mh2 + l);
    }
    // Pairs through a periodic image: j at its image relative to i.
    for (int q = 0; q < n_image; ++q) {
      const int l = image_lanes[q];
      const Vec3 xj = partner_position(s_, lane_i_[l], lane_j_[l], d_);
      const Vec3& xi = s_.x[lane_i_[l]];
      batch.dx[l] = xi[0] - xj[0], batch.dy[l] = xi[1] - xj[1], batch.dz[l] = xi[2] - xj[2];
    }
  }

  // The evaluated lanes back, in list order: histories, forces and torques of the touching ones.
  SID_HOT_INLINE void add_lanes(int lanes) {
    double* __restrict const F = s_.f.data()->data();
    double* __restrict const T = s_.t.data()->data();
    const std::size_t n_owned = s_.n_owned();
    const PairBatch& batch = batch_;
    for (int l = 0; l < lanes; ++l) {
      if (!batch.touch[l]) continue;
      const std::size_t i = lane_i_[l], j = lane_j_[l];
      // Counted once over all copies of a contact: by the copy whose lower-id grain is owned here.
      const std::size_t owned_lo = i < n_owned;
      stale_springs_ += lane_stale_[l] & owned_lo;
      contacts_ += owned_lo;
      std::uint32_t sl = lane_slot_[l];
      if (sl == NeighborList::kNoSlot) {
        nl_.entries[lane_k_[l]].slot = sl = nl_.new_slot(lane_history(batch, l));
      } else if (update_) {
        nl_.histories[sl] = lane_history(batch, l);
      }
      nl_.touched_pass[sl] = pass_;
      const Vec3 f(batch.fx[l], batch.fy[l], batch.fz[l]);
      Eigen::Map<Vec3>(F + 3 * i) += f;
      Eigen::Map<Vec3>(F + 3 * j) -= f;
      Eigen::Map<Vec3>(T + 3 * i) += Vec3(batch.tix[l], batch.tiy[l], batch.tiz[l]);
      Eigen::Map<Vec3>(T + 3 * j) += Vec3(batch.tjx[l], batch.tjy[l], batch.tjz[l]);
      if constexpr (Sink::kRecords)
        sink_.add({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), f,
                   Vec3(batch.dx[l], batch.dy[l], batch.dz[l]), batch.normal_force[l], batch.overlap[l]});
    }
  }

  void run_scalar(std::size_t c0, int lanes) {
    ContactOutput out;
    for (int l = 0; l < lanes; ++l) {
      const NeighborList::Candidate& cd = cand_[c0 + l];
      const std::uint32_t k = cd.entry;
      const auto [i, j] = oriented_pair(cd.pair.partner, cd.row);
      std::uint32_t sl = nl_.entries[k].slot;
      ContactHistory fresh;
      bool stale = false;
      ContactHistory* h =
          sl != NeighborList::kNoSlot ? &current_history(nl_, sl, pass_, mode_, stale) : &fresh;
      if (!canonical_contact(s_, i, j, d_, mt_, dt_, update_, *h, out)) continue;
      const std::size_t owned_lo = i < s_.n_owned();
      stale_springs_ += stale & owned_lo;
      if (sl == NeighborList::kNoSlot) nl_.entries[k].slot = sl = nl_.new_slot(fresh);
      nl_.touched_pass[sl] = pass_;
      s_.f[i] += out.force_i;
      s_.f[j] -= out.force_i;
      s_.t[i] += out.torque_i;
      s_.t[j] += out.torque_j;
      contacts_ += owned_lo;
      if constexpr (Sink::kRecords)
        sink_.add({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), out.force_i,
                   branch_of(s_, i, j, d_), out.normal_force, out.overlap});
    }
  }

  ParticleStore& s_;
  NeighborList& nl_;
  const Domain& d_;
  const MaterialTable& mt_;
  Sink& sink_;
  const double dt_;
  const bool update_;
  const HistoryMode mode_;
  const bool torsion_;
  const std::uint32_t pass_;
  const PairConstants* const uniform_;
  const bool same_grains_;
  const ImageShifts shifts_;
  const bool keep_images_;  // keep every image pair as a candidate (the scan's test is not exact enough)
  std::vector<NeighborList::Candidate>& cand_;
  std::size_t nc_ = 0;  // pending candidates in cand_
  PairBatch batch_;
  // A zero history for the lanes without a slot (six doubles, as ContactHistory: the fill reads one as such).
  static_assert(sizeof(ContactHistory) == 6 * sizeof(double));
  static constexpr double kNoHistory[6] = {0, 0, 0, 0, 0, 0};
  std::int32_t lane_i_[kPairBatch], lane_j_[kPairBatch];
  const double* lane_history_[kPairBatch];
  std::uint32_t lane_k_[kPairBatch], lane_slot_[kPairBatch];
  bool lane_stale_[kPairBatch];
  std::size_t stale_springs_ = 0, contacts_ = 0;
};

}  // namespace

template <class Sink>
void compute_pair_forces(ParticleStore& s, NeighborList& nl, const Domain& d, const MaterialTable& mt,
                         double dt, bool update, ForcePassStats& st, Sink& sink) {
  PairPass<Sink>(s, nl, d, mt, dt, update, sink).run(st);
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
