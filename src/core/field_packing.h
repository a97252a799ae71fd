#pragma once
// Byte messages of particle fields (core/particle_fields.h): the fields with one travel bit, field after
// field in declaration order, each field's entries of all particles in a row. Fields are chosen at compile
// time and each is copied in one tight loop, so packing the per-step halo costs no more than copying it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/particle_fields.h"

namespace sid {

// Bytes one particle occupies in a message of the fields with travel bit Bit (a migrant also carries its
// n_walls wall histories, zeros where it holds none).
template <unsigned Bit>
constexpr std::size_t packed_bytes_per_particle(int n_walls = 0) {
  std::size_t bytes = 0;
  for_each_field([&](const auto& field) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (F::travels(Bit)) bytes += sizeof(typename F::value_type);
  });
  if constexpr (Bit == kMigrate) bytes += sizeof(ContactHistory) * static_cast<std::size_t>(n_walls);
  return bytes;
}

// What one ghost receives every step between builds.
inline constexpr std::size_t kForwardBytesPerGhost = packed_bytes_per_particle<kGhostForward>();

// Writes the Bit fields of particles idx[0..n) to `out` (packed_bytes_per_particle<Bit> * n bytes); returns
// the end of what it wrote.
template <unsigned Bit, class Fields, class Index>
std::byte* pack_fields(const Fields& s, const Index* idx, std::size_t n, std::byte* out) {
  for_each_field_with<Bit>(s, [&](const auto&, const auto& v) {
    using T = typename std::remove_cvref_t<decltype(v)>::value_type;
    const T* src = v.data();
    for (std::size_t k = 0; k < n; ++k) std::memcpy(out + k * sizeof(T), src + idx[k], sizeof(T));
    out += n * sizeof(T);
  });
  if constexpr (Bit == kMigrate)
    for (int q = 0; q < s.n_walls; ++q, out += n * sizeof(ContactHistory))
      for (std::size_t k = 0; k < n; ++k)
        std::memcpy(out + k * sizeof(ContactHistory), &s.wall_history.get(idx[k], q), sizeof(ContactHistory));
  return out;
}

// Overwrites the Bit fields of particles [first, first + n) of s from `in` (as pack_fields wrote them);
// returns the end of what it read.
template <unsigned Bit, class Fields>
const std::byte* unpack_fields(Fields& s, const std::byte* in, std::size_t first, std::size_t n) {
  for_each_field_with<Bit>(s, [&](const auto&, auto& v) {
    using T = typename std::remove_cvref_t<decltype(v)>::value_type;
    if (n) std::memcpy(static_cast<void*>(v.data() + first), in, n * sizeof(T));
    in += n * sizeof(T);
  });
  if constexpr (Bit == kMigrate)
    for (int q = 0; q < s.n_walls; ++q, in += n * sizeof(ContactHistory))
      for (std::size_t k = 0; k < n; ++k) {
        ContactHistory h;
        std::memcpy(static_cast<void*>(&h), in + k * sizeof(ContactHistory), sizeof h);
        s.wall_history.set(first + k, q, h);
      }
  return in;
}

}  // namespace sid
