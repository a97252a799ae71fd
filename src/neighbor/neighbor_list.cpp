#include "neighbor/neighbor_list.h"

#include <algorithm>
#include <stdexcept>

#include "neighbor/periodic_images.h"

namespace sid {

static PairKey key_of(const ParticleStore& s, std::int32_t a, std::int32_t b) {
  return s.id[a] < s.id[b] ? PairKey{s.id[a], s.id[b]} : PairKey{s.id[b], s.id[a]};
}

PairKey NeighborList::key(const ParticleStore& s, std::size_t r, std::size_t k) const {
  return key_of(s, row_particle[r], partner_index(k));
}

void NeighborList::save_histories(const ParticleStore& s, HistoryMode mode) {
  saved_.clear();
  const bool any_slot = mode == HistoryMode::kLiggghts;
  for (std::size_t r = 0; r + 1 < row_start.size(); ++r) {
    const std::int32_t a = row_particle[r];
    for (std::int32_t k = row_start[r]; k < row_start[r + 1]; ++k) {
      const std::uint32_t sl = entries[k].slot;
      if (sl != kNoSlot && (any_slot || touched_pass[sl] == pass) && !histories[sl].empty())
        saved_.emplace_back(key_of(s, a, partner_index(k)), histories[sl]);
    }
  }
  // A pair seen through a periodic image is listed twice (once per owned side): keep one copy.
  std::sort(saved_.begin(), saved_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  saved_.erase(std::unique(saved_.begin(), saved_.end(),
                           [](const auto& x, const auto& y) { return x.first == y.first; }),
               saved_.end());
}

void NeighborList::build(const ParticleStore& s, const Domain& d, const CellGrid& g, double skin,
                         HistoryMode mode) {
  grid = g;
  this->skin = skin;
  const std::size_t n = s.size();
  if (n > kIndexMask) throw std::length_error("neighbor list: more than 2^26 particles on one rank");
  const std::int64_t nc = g.count();
  // Bin every non-mover particle at its image position: counting sort by cell, then by id inside a cell.
  std::vector<std::int64_t> cell(n, -1);
  std::vector<Vec3> pos(n);
  cell_start.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (s.mover(i)) continue;
    pos[i] = image_position(s, i, d);
    cell[i] = g.linear(g.coords(pos[i]));
    ++cell_start[cell[i] + 1];
  }
  for (std::int64_t c = 0; c < nc; ++c) cell_start[c + 1] += cell_start[c];
  binned.assign(cell_start[nc], 0);
  {
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      if (cell[i] >= 0) binned[fill[cell[i]]++] = static_cast<std::int32_t>(i);
  }
  for (std::int64_t c = 0; c < nc; ++c)  // cells hold a few particles: insertion sort by id
    for (std::int32_t q = cell_start[c] + 1; q < cell_start[c + 1]; ++q)
      for (std::int32_t p = q; p > cell_start[c] && s.id[binned[p]] < s.id[binned[p - 1]]; --p)
        std::swap(binned[p], binned[p - 1]);

  same_grains = !binned.empty();
  min_radius = 0;
  if (same_grains) {
    grain_radius = min_radius = s.radius[binned[0]];
    grain_mass = s.mass[binned[0]];
    for (const std::int32_t i : binned) {
      same_grains &= s.radius[i] == grain_radius && s.mass[i] == grain_mass;
      min_radius = std::min(min_radius, s.radius[i]);
    }
  }
  // Contiguous copies in binned order for the stencil scan.
  const std::size_t nb = binned.size();
  struct Binned {
    Vec3 x;
    double r;
    std::int64_t id;
    ImageCode img;
    bool owned, frozen;
  };
  std::vector<Binned> bp(nb);
  const std::size_t n_owned = s.n_owned();
  for (std::size_t q = 0; q < nb; ++q) {
    const std::int32_t i = binned[q];
    bp[q] = {pos[i], s.radius[i], s.id[i], s.img[i], static_cast<std::size_t>(i) < n_owned, s.frozen(i)};
  }
  // Half stencil in ascending linear index: own cell (later entries only), then 13 cells after it.
  row_particle.assign(binned.begin(), binned.end());
  row_start.assign(nb + 1, 0);
  entries.clear();
  entries.reserve(nb * 7);  // pages are touched only as rows fill them (memory per grain)
  std::size_t np = 0;
  longest_row = 0;
  const int D1 = g.dims[1], D2 = g.dims[2];
  for (int cx = 0; cx < g.dims[0]; ++cx)
    for (int cy = 0; cy < D1; ++cy)
      for (int cz = 0; cz < D2; ++cz) {
        const std::int64_t c0 = g.linear({cx, cy, cz});
        std::int64_t ncell[14];
        int m = 0;
        for (int dz = 1; dz <= 1; ++dz)
          if (cz + dz < D2) ncell[m++] = c0 + dz;
        for (int dy = 1; dy <= 1; ++dy)
          if (cy + dy < D1)
            for (int dz = -1; dz <= 1; ++dz)
              if (cz + dz >= 0 && cz + dz < D2) ncell[m++] = c0 + static_cast<std::int64_t>(dy) * D2 + dz;
        if (cx + 1 < g.dims[0])
          for (int dy = -1; dy <= 1; ++dy)
            if (cy + dy >= 0 && cy + dy < D1)
              for (int dz = -1; dz <= 1; ++dz)
                if (cz + dz >= 0 && cz + dz < D2)
                  ncell[m++] =
                      c0 + static_cast<std::int64_t>(D1) * D2 + static_cast<std::int64_t>(dy) * D2 + dz;
        for (int p = 1; p < m; ++p)  // ascending key order of the partners (insertion sort: m <= 13)
          for (int q = p; q > 0 && ncell[q] < ncell[q - 1]; --q) std::swap(ncell[q], ncell[q - 1]);
        for (std::int32_t r = cell_start[c0]; r < cell_start[c0 + 1]; ++r) {
          const Binned& A = bp[r];
          // Branch-free: every candidate is written, and the end advances only for a kept one (about half
          // the candidates are out of range, and a branch on it mispredicts).
          std::size_t candidates = cell_start[c0 + 1] - (r + 1);
          for (int k = 0; k < m; ++k) candidates += cell_start[ncell[k] + 1] - cell_start[ncell[k]];
          if (np + candidates > entries.size()) {
            // Row offsets are int32.
            if (np + candidates > 0x7fffffffu)
              throw std::length_error("neighbor list: more than 2^31 pairs on one rank");
            entries.resize(np + candidates);
          }
          Entry* const out = entries.data();
          auto scan = [&](std::int32_t q0, std::int32_t q1) {
            for (std::int32_t q = q0; q < q1; ++q) {
              const Binned& B = bp[q];
              const double cut = A.r + B.r + skin;
              const bool keep =
                  (A.owned | B.owned) & !(A.frozen & B.frozen) & ((A.x - B.x).squaredNorm() < cut * cut);
              out[np] = {static_cast<std::uint32_t>(binned[q]) | (B.id < A.id ? kLowerId : 0u) |
                             image_shift_code(A.img, B.img) << kShiftShift,
                         kNoSlot};
              np += keep;
            }
          };
          scan(r + 1, cell_start[c0 + 1]);
          for (int k = 0; k < m; ++k) scan(cell_start[ncell[k]], cell_start[ncell[k] + 1]);
          row_start[r + 1] = static_cast<std::int32_t>(np);
          longest_row = std::max<std::size_t>(longest_row, np - row_start[r]);
        }
      }
  entries.resize(np);
  carry_histories(s, pos, mode);
}

// Gives the saved histories to the new entries. The saved pairs of a particle with the lower id are one
// contiguous range of `saved_` (sorted by key), so each entry needs a short scan instead of a search.
void NeighborList::carry_histories(const ParticleStore& s, const std::vector<Vec3>& pos, HistoryMode mode) {
  const std::size_t n = s.size();
  histories.clear();
  touched_pass.clear();
  reserve_slots();
  if (!saved_.empty()) {
    std::vector<std::uint32_t> first(n), count(n, 0);
    const std::int64_t id_min = saved_.front().first.lo, id_max = saved_.back().first.lo;
    if (static_cast<std::uint64_t>(id_max - id_min) <= 8 * static_cast<std::uint64_t>(n) + 1024) {
      // Ids dense enough for a table: one pass over `saved_` instead of a binary search per particle.
      std::vector<std::uint32_t> at(static_cast<std::size_t>(id_max - id_min) + 2, 0);
      for (const auto& e : saved_) ++at[static_cast<std::size_t>(e.first.lo - id_min) + 1];
      for (std::size_t q = 1; q < at.size(); ++q) at[q] += at[q - 1];
      for (std::size_t i = 0; i < n; ++i) {
        if (s.id[i] < id_min || s.id[i] > id_max) continue;
        const std::size_t q = static_cast<std::size_t>(s.id[i] - id_min);
        first[i] = at[q];
        count[i] = at[q + 1] - at[q];
      }
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        const auto it = std::lower_bound(saved_.begin(), saved_.end(), s.id[i],
                                         [](const auto& e, std::int64_t id) { return e.first.lo < id; });
        first[i] = static_cast<std::uint32_t>(it - saved_.begin());
        for (auto e = it; e != saved_.end() && e->first.lo == s.id[i]; ++e) ++count[i];
      }
    }
    const bool at_build = mode == HistoryMode::kLiggghts;
    for (std::size_t r = 0; r < row_particle.size(); ++r) {
      const std::int32_t a = row_particle[r];
      for (std::int32_t k = row_start[r]; k < row_start[r + 1]; ++k) {
        const std::int32_t b = partner_index(k);
        const bool a_lo = s.id[a] < s.id[b];
        const std::int32_t lo = a_lo ? a : b;
        if (count[lo] == 0) continue;
        if (at_build) {  // LIGGGHTS' neighbor build: history only for pairs touching now
          const double rs = s.radius[a] + s.radius[b];
          if ((pos[a] - pos[b]).squaredNorm() >= rs * rs) continue;
        }
        const std::int64_t hi_id = s.id[a_lo ? b : a];
        for (std::uint32_t e = first[lo]; e < first[lo] + count[lo]; ++e)
          if (saved_[e].first.hi == hi_id) {
            entries[k].slot = new_slot(saved_[e].second);
            touched_pass[entries[k].slot] = pass;
            break;
          }
      }
    }
    saved_.clear();
  }
}

}  // namespace sid
