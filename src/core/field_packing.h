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

// Bytes one particle occupies in a message of the fields with travel bit Bit.
template <unsigned Bit>
constexpr std::size_t packed_bytes_per_particle(int n_walls = 0) {
  std::size_t bytes = 0;
  for_each_field([&](const auto& field) {
    using F = std::remove_cvref_t<decltype(field)>;
    if constexpr (F::travels(Bit)) {
      if constexpr (F::extent == Extent::kOwnedPerWall)
        bytes += sizeof(typename F::value_type) * static_cast<std::size_t>(n_walls);
      else
        bytes += sizeof(typename F::value_type);
    }
  });
  return bytes;
}

// What one ghost receives every step between builds.
inline constexpr std::size_t kForwardBytesPerGhost = packed_bytes_per_particle<kGhostForward>();

// Writes the Bit fields of particles idx[0..n) to `out` (packed_bytes_per_particle<Bit> * n bytes); returns
// the end of what it wrote.
template <unsigned Bit, class Fields, class Index>
std::byte* pack_fields(const Fields& s, const Index* idx, std::size_t n, std::byte* out) {
  for_each_field_with<Bit>(s, [&](const auto& field, const auto& v) {
    using T = typename std::remove_cvref_t<decltype(field)>::value_type;
    const std::size_t per = field.per_particle(s.n_walls);
    const T* src = v.data();
    if (per == 1) {  // a compile-time constant except for per-wall fields
      for (std::size_t k = 0; k < n; ++k) std::memcpy(out + k * sizeof(T), src + idx[k], sizeof(T));
      out += n * sizeof(T);
    } else {
      const std::size_t bytes = per * sizeof(T);
      for (std::size_t k = 0; k < n; ++k) std::memcpy(out + k * bytes, src + idx[k] * per, bytes);
      out += n * bytes;
    }
  });
  return out;
}

// Overwrites the Bit fields of particles [first, first + n) of s from `in` (as pack_fields wrote them);
// returns the end of what it read.
template <unsigned Bit, class Fields>
const std::byte* unpack_fields(Fields& s, const std::byte* in, std::size_t first, std::size_t n) {
  for_each_field_with<Bit>(s, [&](const auto& field, auto& v) {
    using T = typename std::remove_cvref_t<decltype(field)>::value_type;
    const std::size_t bytes = n * field.per_particle(s.n_walls) * sizeof(T);
    if (bytes) std::memcpy(static_cast<void*>(v.data() + first * field.per_particle(s.n_walls)), in, bytes);
    in += bytes;
  });
  return in;
}

}  // namespace sid
