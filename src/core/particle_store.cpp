#include "core/particle_store.h"

#include <stdexcept>
#include <type_traits>

namespace sid {

namespace {
template <class F>
constexpr bool owned_only() {
  return F::extent != Extent::kAll;
}
}  // namespace

void ParticleStore::set_wall_count(int n) {
  if (n > 8) throw std::invalid_argument("at most 8 walls");
  n_walls = n;
  for_each_field(*this, [&](const auto& field, auto& v) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (owned_only<F>()) v.assign(n_owned_, field.initial());
  });
  wall_history.reset(n, n_owned_);
}

void ParticleStore::reserve(std::size_t n) {
  for_each_field(*this, [&](const auto&, auto& v) { v.reserve(n); });
  wall_history.reserve(n);
}

std::size_t ParticleStore::append(std::size_t n, bool owned) {
  if (owned && size() != n_owned_) throw std::logic_error("adding owned particles with ghosts present");
  const std::size_t first = size();
  for_each_field(*this, [&](const auto& field, auto& v) {
    using F = std::remove_cvref_t<decltype(field)>;
    if (owned || !owned_only<F>()) v.resize(v.size() + n, field.initial());
  });
  if (owned) {
    wall_history.append(n);
    n_owned_ += n;
  }
  return first;
}

std::size_t ParticleStore::add_owned(std::int64_t gid, int sp, double rad, double m, const Vec3& pos,
                                     const Vec3& vel, const Vec3& omega, std::uint8_t flag) {
  const std::size_t i = append_owned(1);
  id[i] = gid;
  species[i] = sp;
  flags[i] = flag;
  radius[i] = rad;
  mass[i] = m;
  x[i] = pos;
  v[i] = vel;
  w[i] = omega;
  x_at_build[i] = pos;  // no drift yet, also for a state captured before the first build
  return i;
}

std::size_t ParticleStore::add_ghost(std::size_t src, const ImageCode& image) {
  const std::size_t g = append_ghosts(1);
  copy_particle<kGhostBuild>(*this, src, *this, g);
  image_of[g] = static_cast<std::int32_t>(src);
  img[g] = image;
  return g;
}

void ParticleStore::clear_ghosts() {
  for_each_field(*this, [&](const auto& field, auto& v) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (!owned_only<F>()) v.resize(n_owned_);
  });
}

void ParticleStore::select_owned(const std::vector<std::size_t>& keep) {
  for_each_field(*this, [&](const auto&, auto& a) {
    using T = typename std::remove_cvref_t<decltype(a)>::value_type;
    std::vector<T> b(keep.size());
    for (std::size_t k = 0; k < keep.size(); ++k) b[k] = a[keep[k]];
    a.swap(b);
  });
  wall_history.select(keep);
  n_owned_ = keep.size();
}

void ParticleStore::permute_owned(const std::vector<std::size_t>& perm) {
  if (size() != n_owned_ || perm.size() != n_owned_) throw std::logic_error("permute_owned: bad state");
  select_owned(perm);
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
  select_owned(keep);
}

}  // namespace sid
