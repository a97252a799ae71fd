#pragma once
// The one declaration of the per-particle fields and of when each travels. ParticleStore's bookkeeping,
// the exchange's messages (core/field_packing.h), capture / restore and the checkpoint's datasets all walk
// kParticleFields, so a new per-particle field is a member of ParticleFields plus one line in that list.
// One exception: the wall-contact histories are sparse (core/wall_history_table.h), held beside the list;
// they travel with kMigrate (pack_fields sends n_walls entries per migrant) and checkpoints store them as
// rows.
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/contact_history.h"
#include "core/image_code.h"
#include "core/vec3.h"
#include "core/wall_history_table.h"

namespace sid {

// When a field travels: a bit set.
enum Travel : unsigned {
  kStaysHere = 0,
  kGhostBuild = 1,    // copied into a ghost when it is made (what a copy needs to take part in contacts)
  kGhostForward = 2,  // refreshed on every ghost every step between builds (a subset of kGhostBuild)
  kMigrate = 4,       // travels with an owned particle to its new rank
  kCheckpoint = 8,    // written to and read from checkpoints, dataset particles/<name>
};

// Which particles hold a field (one entry each).
enum class Extent {
  kAll,    // owned particles and ghosts
  kOwned,  // owned particles only (a ghost's would never be read)
};

// The per-particle vectors. ParticleStore adds the owned / ghost split; RestartState the contacts and
// counters (it leaves the fields that never leave a rank empty).
struct ParticleFields {
  std::vector<std::int64_t> id;  // global, stable
  std::vector<std::int32_t> species;
  std::vector<std::uint8_t> flags;  // ParticleFlag bits
  std::vector<double> radius, mass;
  std::vector<Vec3> x, v, w, f, t;
  // Position at the last neighbor build (skin criterion); every build sets it for every particle.
  std::vector<Vec3> x_at_build;
  WallHistoryTable wall_history;         // owned particles only, held for those touching a wall
  std::vector<std::uint8_t> wall_touch;  // bit k set while touching wall k (its history may be non-zero)
  // For a ghost: index of the particle it copies (serial periodic images), else -1.
  std::vector<std::int32_t> image_of;
  // Periodic image code per axis (-1, 0, +1): the particle sits at x + img * L. x itself is always the
  // owner's unshifted position, so a contact seen through an image is computed bit for bit like the original.
  std::vector<ImageCode> img;

  int n_walls = 0;

  std::size_t size() const { return id.size(); }
};

// The scalars an entry is made of (checkpoint datasets store entries as rows of them).
template <class T>
struct EntryScalars {
  static_assert(std::is_arithmetic_v<T>, "declare the scalars of a new entry type here");
  using type = T;
  static constexpr int count = 1;
};
template <>
struct EntryScalars<Vec3> {
  using type = double;
  static constexpr int count = 3;
};
template <>
struct EntryScalars<ContactHistory> {
  using type = double;
  static constexpr int count = 6;  // xi, then Mh
};
template <>
struct EntryScalars<ImageCode> {
  using type = std::int8_t;
  static constexpr int count = 4;
};

// One field: its vector, when it travels, who holds it, and the value a new particle starts with.
template <auto Member, unsigned TravelBits, Extent Holders = Extent::kAll, int Initial = 0>
struct Field {
  using vector_type = std::remove_cvref_t<decltype(std::declval<ParticleFields&>().*Member)>;
  using value_type = typename vector_type::value_type;
  using scalar_type = typename EntryScalars<value_type>::type;
  static constexpr unsigned travel = TravelBits;
  static constexpr Extent extent = Holders;
  static constexpr int scalars = EntryScalars<value_type>::count;

  // Messages and checkpoints copy entries as bytes: an entry is exactly its scalars.
  static_assert(sizeof(value_type) == scalars * sizeof(scalar_type), "entry with padding or hidden state");
  static_assert(!(travel & (kGhostBuild | kGhostForward)) || extent == Extent::kAll,
                "ghosts lack this field");
  static_assert(!(travel & kGhostForward) || (travel & kGhostBuild),
                "forwarded to a ghost that never got it");

  const char* name;  // the checkpoint dataset

  static constexpr bool travels(unsigned bit) { return (travel & bit) != 0; }
  // A ghost gets it once and is never refreshed: it cannot change between neighbor builds.
  static constexpr bool fixed_between_builds = travels(kGhostBuild) && !travels(kGhostForward);
  static value_type initial() {
    if constexpr (std::is_arithmetic_v<value_type>)
      return static_cast<value_type>(Initial);
    else if constexpr (std::is_same_v<value_type, Vec3>)
      return Vec3::Constant(Initial);
    else
      return value_type{};
  }
  template <class Fields>
  static auto& of(Fields& s) {
    return s.*Member;
  }
};

// Identity and material: set once, copied into ghosts, never refreshed.
inline constexpr unsigned kIdentity = kGhostBuild | kMigrate | kCheckpoint;
// Motion: also refreshed on ghosts every step.
inline constexpr unsigned kMotion = kIdentity | kGhostForward;

// The list, in checkpoint dataset order. Forces and torques never travel: the first force pass on the new
// rank recomputes them; a checkpoint keeps them because restore runs no force pass.
inline constexpr std::tuple kParticleFields{
    Field<&ParticleFields::id, kIdentity>{"id"},
    Field<&ParticleFields::species, kIdentity>{"species"},
    Field<&ParticleFields::flags, kIdentity>{"flags"},
    Field<&ParticleFields::radius, kIdentity>{"radius"},
    Field<&ParticleFields::mass, kIdentity>{"mass"},
    Field<&ParticleFields::x, kMotion>{"position"},
    Field<&ParticleFields::v, kMotion>{"velocity"},
    Field<&ParticleFields::w, kMotion>{"omega"},
    Field<&ParticleFields::f, kCheckpoint>{"force"},
    Field<&ParticleFields::t, kCheckpoint>{"torque"},
    Field<&ParticleFields::x_at_build, kCheckpoint>{"position_at_build"},
    Field<&ParticleFields::wall_touch, kMigrate | kCheckpoint, Extent::kOwned>{"wall_touch"},
    Field<&ParticleFields::image_of, kStaysHere, Extent::kAll, -1>{"image_of"},
    Field<&ParticleFields::img, kStaysHere>{"img"},
};

// f(field) for every declared field, in declaration order.
template <class F>
constexpr void for_each_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, kParticleFields);
}
// f(field, vector) for every field of s (a ParticleFields or a type built on it, const or not).
template <class Fields, class F>
void for_each_field(Fields& s, F&& f) {
  for_each_field([&](const auto& field) { f(field, field.of(s)); });
}
// The same for the fields with travel bit Bit only, chosen at compile time.
template <unsigned Bit, class Fields, class F>
void for_each_field_with(Fields& s, F&& f) {
  for_each_field([&](const auto& field) {
    if constexpr (std::remove_cvref_t<decltype(field)>::travels(Bit)) f(field, field.of(s));
  });
}

// Copies the fields with bit Bit of particle `from_i` of `from` onto particle `to_i` of `to`.
template <unsigned Bit, class From, class To>
void copy_particle(const From& from, std::size_t from_i, To& to, std::size_t to_i) {
  for_each_field_with<Bit>(to, [&](const auto& field, auto& dst) { dst[to_i] = field.of(from)[from_i]; });
}

}  // namespace sid
