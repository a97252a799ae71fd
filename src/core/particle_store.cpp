#include "core/particle_store.h"

#include <stdexcept>

namespace sid {

void ParticleStore::set_wall_count(int n) {
  n_walls = n;
  wall_history.assign(n_owned_ * n, ContactHistory{});
  wall_touch.assign(n_owned_, 0);
  if (n > 8) throw std::invalid_argument("at most 8 walls");
}

void ParticleStore::reserve(std::size_t n) {
  id.reserve(n);
  species.reserve(n);
  flags.reserve(n);
  radius.reserve(n);
  mass.reserve(n);
  x.reserve(n);
  v.reserve(n);
  w.reserve(n);
  f.reserve(n);
  t.reserve(n);
  x_at_build.reserve(n);
  image_of.reserve(n);
  img.reserve(n);
}

void ParticleStore::append(std::int64_t gid, int sp, std::uint8_t flag, double rad, double m, const Vec3& pos,
                           const Vec3& vel, const Vec3& omega, std::int32_t source, const ImageCode& image) {
  id.push_back(gid);
  species.push_back(sp);
  flags.push_back(flag);
  radius.push_back(rad);
  mass.push_back(m);
  x.push_back(pos);
  v.push_back(vel);
  w.push_back(omega);
  f.push_back(Vec3::Zero());
  t.push_back(Vec3::Zero());
  x_at_build.push_back(pos);
  image_of.push_back(source);
  img.push_back(image);
}

std::size_t ParticleStore::add_owned(std::int64_t gid, int sp, double rad, double m, const Vec3& pos,
                                     const Vec3& vel, const Vec3& omega, std::uint8_t flag) {
  if (size() != n_owned_) throw std::logic_error("add_owned with ghosts present");
  append(gid, sp, flag, rad, m, pos, vel, omega, -1, ImageCode{});
  wall_history.resize(wall_history.size() + n_walls);
  wall_touch.push_back(0);
  return n_owned_++;
}

std::size_t ParticleStore::add_ghost(std::size_t src, const ImageCode& image) {
  // Copies first: append() may reallocate the vectors that src's values live in.
  const std::int64_t gid = id[src];
  const int sp = species[src];
  const std::uint8_t fl = flags[src];
  const double rad = radius[src], m = mass[src];
  const Vec3 pos = x[src], vel = v[src], omega = w[src];
  append(gid, sp, fl, rad, m, pos, vel, omega, static_cast<std::int32_t>(src), image);
  return size() - 1;
}

std::size_t ParticleStore::add_remote_ghost(std::int64_t gid, int sp, std::uint8_t flag, double rad, double m,
                                            const Vec3& pos, const Vec3& vel, const Vec3& omega) {
  append(gid, sp, flag, rad, m, pos, vel, omega, -1, ImageCode{});
  return size() - 1;
}

void ParticleStore::clear_ghosts() {
  const std::size_t n = n_owned_;
  id.resize(n);
  species.resize(n);
  flags.resize(n);
  radius.resize(n);
  mass.resize(n);
  x.resize(n);
  v.resize(n);
  w.resize(n);
  f.resize(n);
  t.resize(n);
  x_at_build.resize(n);
  image_of.resize(n);
  img.resize(n);
}

template <class T>
static void apply_perm(std::vector<T>& a, const std::vector<std::size_t>& perm) {
  std::vector<T> b(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) b[k] = a[perm[k]];
  a.swap(b);
}

void ParticleStore::permute_owned(const std::vector<std::size_t>& perm) {
  if (size() != n_owned_ || perm.size() != n_owned_) throw std::logic_error("permute_owned: bad state");
  apply_perm(id, perm);
  apply_perm(species, perm);
  apply_perm(flags, perm);
  apply_perm(radius, perm);
  apply_perm(mass, perm);
  apply_perm(x, perm);
  apply_perm(v, perm);
  apply_perm(w, perm);
  apply_perm(f, perm);
  apply_perm(t, perm);
  apply_perm(x_at_build, perm);
  apply_perm(wall_touch, perm);
  if (n_walls > 0) {
    std::vector<ContactHistory> wh(wall_history.size());
    for (std::size_t k = 0; k < perm.size(); ++k)
      for (int q = 0; q < n_walls; ++q) wh[k * n_walls + q] = wall_history[perm[k] * n_walls + q];
    wall_history.swap(wh);
  }
}

void ParticleStore::remove_owned(const std::vector<std::size_t>& sorted_indices) {
  if (sorted_indices.empty()) return;
  if (size() != n_owned_) throw std::logic_error("remove_owned with ghosts present");
  std::vector<std::size_t> keep;
  keep.reserve(n_owned_);
  std::size_t r = 0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    if (r < sorted_indices.size() && sorted_indices[r] == i) {
      ++r;
      continue;
    }
    keep.push_back(i);
  }
  const std::size_t n_old = n_owned_;
  // Build the shortened arrays by a permutation onto the kept subset.
  auto shrink = [&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    std::vector<T> b(keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) b[k] = a[keep[k]];
    a.swap(b);
  };
  shrink(id);
  shrink(species);
  shrink(flags);
  shrink(radius);
  shrink(mass);
  shrink(x);
  shrink(v);
  shrink(w);
  shrink(f);
  shrink(t);
  shrink(x_at_build);
  shrink(image_of);
  shrink(img);
  shrink(wall_touch);
  if (n_walls > 0) {
    std::vector<ContactHistory> wh(keep.size() * n_walls);
    for (std::size_t k = 0; k < keep.size(); ++k)
      for (int q = 0; q < n_walls; ++q) wh[k * n_walls + q] = wall_history[keep[k] * n_walls + q];
    wall_history.swap(wh);
  }
  (void)n_old;
  n_owned_ = keep.size();
}

}  // namespace sid
