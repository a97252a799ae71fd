#pragma once
// Structure-of-arrays particle storage: [0, n_owned) owned, [n_owned, size()) ghosts. The fields and when
// each travels are declared once in core/particle_fields.h; global ids are stable and travel with particles.
#include <cstdint>
#include <vector>

#include "core/image_code.h"
#include "core/particle_fields.h"
#include "core/vec3.h"

namespace sid {

enum ParticleFlag : std::uint8_t {
  kFrozen = 1,  // LIGGGHTS fix freeze: force and torque zeroed, still integrated
  kMover = 2,   // frozen with a non-zero velocity: a kinematic impactor kept out of the Verlet list
};

class ParticleStore : public ParticleFields {
 public:
  std::size_t n_owned() const { return n_owned_; }
  std::size_t n_ghost() const { return size() - n_owned_; }
  bool frozen(std::size_t i) const { return flags[i] & kFrozen; }
  bool mover(std::size_t i) const { return flags[i] & kMover; }

  void set_wall_count(int n);
  // Adds an owned particle (must be called before any ghost exists).
  std::size_t add_owned(std::int64_t gid, int sp, double rad, double m, const Vec3& pos, const Vec3& vel,
                        const Vec3& omega, std::uint8_t flag = 0);
  // Ghosts copy the kGhostBuild fields of their source; forces on them are never used.
  std::size_t add_ghost(std::size_t src, const ImageCode& image);
  // Appends n particles with every field at its declared initial value and returns the first index:
  // owned ones (before any ghost exists) or ghosts. The caller fills them, e.g. from a message.
  std::size_t append_owned(std::size_t n) { return append(n, true); }
  std::size_t append_ghosts(std::size_t n) { return append(n, false); }
  void clear_ghosts();
  // Reorders owned particles by `perm` (new position k holds old perm[k]); ghosts must be cleared first.
  void permute_owned(const std::vector<std::size_t>& perm);
  // Removes owned particle i (ghosts must be cleared first); order of the rest is preserved.
  void remove_owned(const std::vector<std::size_t>& sorted_indices);
  void reserve(std::size_t n);

 private:
  std::size_t append(std::size_t n, bool owned);
  // Keeps owned particles keep[0..) in that order, drops the rest (and any ghost).
  void select_owned(const std::vector<std::size_t>& keep);
  std::size_t n_owned_ = 0;
};

}  // namespace sid
