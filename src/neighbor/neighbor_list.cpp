#include "neighbor/neighbor_list.h"

#include <algorithm>

#include "decomposition/periodic_images.h"

namespace sid {

std::int32_t pack_image_code(const ImageCode& a, const ImageCode& b) {
  std::int32_t c = 0;
  for (int k = 0; k < 3; ++k) c = c * 8 + (b[k] - a[k] + 4);
  return c;
}

static PairKey key_of(const ParticleStore& s, std::int32_t a, std::int32_t b) {
  if (s.id[a] < s.id[b]) return {s.id[a], s.id[b], pack_image_code(s.img[a], s.img[b])};
  return {s.id[b], s.id[a], pack_image_code(s.img[b], s.img[a])};
}

void NeighborList::save_histories(const ParticleStore& s) {
  saved_.clear();
  for (std::size_t r = 0; r + 1 < row_start.size(); ++r) {
    const std::int32_t a = row_particle[r];
    for (std::int32_t k = row_start[r]; k < row_start[r + 1]; ++k)
      if (slot[k] != kNoSlot && touched_pass[slot[k]] == pass && !histories[slot[k]].empty())
        saved_.emplace_back(key_of(s, a, partner_index(k)), histories[slot[k]]);
  }
  std::sort(saved_.begin(), saved_.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
}

void NeighborList::build(const ParticleStore& s, const Domain& d, const CellGrid& g, double skin) {
  grid = g;
  this->skin = skin;
  const std::size_t n = s.size();
  // Bin every non-mover particle at its image position.
  std::vector<Vec3> pos(n);
  std::vector<std::int64_t> cell(n, -1);
  binned.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (s.mover(i)) continue;
    pos[i] = image_position(s, i, d);
    cell[i] = g.linear(g.coords(pos[i]));
    binned.push_back(static_cast<std::int32_t>(i));
  }
  std::sort(binned.begin(), binned.end(), [&](std::int32_t a, std::int32_t b) {
    return cell[a] != cell[b] ? cell[a] < cell[b] : (s.id[a] != s.id[b] ? s.id[a] < s.id[b] : a < b);
  });
  const std::int64_t nc = g.count();
  cell_start.assign(nc + 1, 0);
  for (std::int32_t i : binned) ++cell_start[cell[i] + 1];
  for (std::int64_t c = 0; c < nc; ++c) cell_start[c + 1] += cell_start[c];

  row_particle.assign(binned.begin(), binned.end());
  row_start.assign(binned.size() + 1, 0);
  partner.clear();
  const std::size_t n_owned = s.n_owned();
  for (std::size_t r = 0; r < binned.size(); ++r) {
    const std::int32_t a = binned[r];
    const auto c = g.coords(pos[a]);
    const bool a_owned = static_cast<std::size_t>(a) < n_owned;
    const bool a_frozen = s.frozen(a);
    // Stencil cells in ascending linear index; only partners ranked after a.
    for (int dx = -1; dx <= 1; ++dx) {
      const int cx = c[0] + dx;
      if (cx < 0 || cx >= g.dims[0]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int cy = c[1] + dy;
        if (cy < 0 || cy >= g.dims[1]) continue;
        for (int dz = -1; dz <= 1; ++dz) {
          const int cz = c[2] + dz;
          if (cz < 0 || cz >= g.dims[2]) continue;
          const std::int64_t lc = g.linear({cx, cy, cz});
          if (lc < cell[a]) continue;
          for (std::int32_t q = cell_start[lc]; q < cell_start[lc + 1]; ++q) {
            if (q <= static_cast<std::int32_t>(r)) continue;
            const std::int32_t b = binned[q];
            if (!a_owned && static_cast<std::size_t>(b) >= n_owned) continue;
            if (a_frozen && s.frozen(b)) continue;
            const double cut = s.radius[a] + s.radius[b] + skin;
            if ((pos[a] - pos[b]).squaredNorm() >= cut * cut) continue;
            partner.push_back(static_cast<std::uint32_t>(b) | (s.id[b] < s.id[a] ? kLowerId : 0u));
          }
        }
      }
    }
    row_start[r + 1] = static_cast<std::int32_t>(partner.size());
  }
  // Carry histories over.
  slot.assign(partner.size(), kNoSlot);
  histories.clear();
  touched_pass.clear();
  if (!saved_.empty()) {
    for (std::size_t r = 0; r < binned.size(); ++r) {
      const std::int32_t a = row_particle[r];
      for (std::int32_t k = row_start[r]; k < row_start[r + 1]; ++k) {
        const PairKey key = key_of(s, a, partner_index(k));
        auto it = std::lower_bound(saved_.begin(), saved_.end(), key,
                                   [](const auto& e, const PairKey& x) { return e.first < x; });
        if (it != saved_.end() && it->first == key) {
          slot[k] = new_slot(it->second);
          touched_pass[slot[k]] = pass;
        }
      }
    }
    saved_.clear();
  }
}

}  // namespace sid
