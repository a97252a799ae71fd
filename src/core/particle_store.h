#pragma once
// Structure-of-arrays particle storage: [0, n_owned) owned, [n_owned, size()) ghosts.
// Global ids are stable and travel with particles; everything per-particle lives here.
#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/contact_history.h"
#include "core/vec3.h"

namespace sid {

// Periodic image code per axis (-1, 0, +1), padded to 4 bytes so equality is one integer compare.
struct ImageCode {
  std::array<std::int8_t, 4> c{0, 0, 0, 0};
  std::int8_t operator[](int a) const { return c[a]; }
  std::int8_t& operator[](int a) { return c[a]; }
  std::uint32_t packed() const {
    std::uint32_t v;
    std::memcpy(&v, c.data(), 4);
    return v;
  }
  friend bool operator==(const ImageCode& a, const ImageCode& b) { return a.packed() == b.packed(); }
  friend bool operator<(const ImageCode& a, const ImageCode& b) { return a.c < b.c; }
};

enum ParticleFlag : std::uint8_t {
  kFrozen = 1,  // LIGGGHTS fix freeze: force and torque zeroed, still integrated
  kMover = 2,   // frozen with a non-zero velocity: a kinematic impactor kept out of the Verlet list
};

class ParticleStore {
 public:
  // Per-particle data.
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> species;
  std::vector<std::uint8_t> flags;
  std::vector<double> radius, mass;
  std::vector<Vec3> x, v, w, f, t;
  std::vector<Vec3> x_at_build;  // position at the last neighbor build (skin criterion)
  // One history slot per particle per wall, row-major [i * n_walls + k]. Owned particles only.
  std::vector<ContactHistory> wall_history;
  std::vector<std::uint8_t> wall_touch;  // bit k set while touching wall k (its history may be non-zero)
  // For a ghost: index of the particle it copies (serial periodic images), else -1.
  std::vector<std::int32_t> image_of;
  // Periodic image code per axis (-1, 0, +1): the particle sits at x + img * L. x itself is always the
  // owner's unshifted position, so a contact seen through an image is computed bit for bit like the original.
  std::vector<ImageCode> img;

  int n_walls = 0;

  std::size_t size() const { return id.size(); }
  std::size_t n_owned() const { return n_owned_; }
  std::size_t n_ghost() const { return size() - n_owned_; }
  bool frozen(std::size_t i) const { return flags[i] & kFrozen; }
  bool mover(std::size_t i) const { return flags[i] & kMover; }

  void set_wall_count(int n);
  // Adds an owned particle (must be called before any ghost exists).
  std::size_t add_owned(std::int64_t gid, int sp, double rad, double m, const Vec3& pos, const Vec3& vel,
                        const Vec3& omega, std::uint8_t flag = 0);
  // Ghosts copy the kinematic state of their source; forces on them are never used.
  std::size_t add_ghost(std::size_t src, const ImageCode& image);
  // A ghost received from another rank (no local source; img 0).
  std::size_t add_remote_ghost(std::int64_t gid, int sp, std::uint8_t flag, double rad, double m,
                               const Vec3& pos, const Vec3& vel, const Vec3& omega);
  void clear_ghosts();
  // Reorders owned particles by `perm` (new position k holds old perm[k]); ghosts must be cleared first.
  void permute_owned(const std::vector<std::size_t>& perm);
  // Removes owned particle i (ghosts must be cleared first); order of the rest is preserved.
  void remove_owned(const std::vector<std::size_t>& sorted_indices);
  void reserve(std::size_t n);

 private:
  void append(std::int64_t gid, int sp, std::uint8_t flag, double rad, double m, const Vec3& pos,
              const Vec3& vel, const Vec3& omega, std::int32_t source, const ImageCode& image);
  std::size_t n_owned_ = 0;
};

}  // namespace sid
