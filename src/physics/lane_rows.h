#pragma once
// Rows of four doubles moved into the columns of a lane batch: the per-pair state of a grain (x, v, w: three
// doubles each, side by side in the store) loaded four at a time and transposed in registers, so filling
// four lanes takes one vector store per component instead of one scalar store per lane and component.
// GCC / Clang vector extensions: AVX gives the 4-double vectors (the only builds that batch the pairs).
#include <cstddef>
#include <cstring>

#include "physics/contact_law.h"

// Builds without AVX never call these (they evaluate pairs one by one), and the helpers are always inlined,
// so the vector ABI GCC warns about never crosses a call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sid {

using Quad = double __attribute__((vector_size(32)));

SID_HOT_INLINE Quad load_quad(const double* p) {
  Quad q;
  std::memcpy(&q, p, sizeof q);
  return q;
}

// The row of Vec3 number i of an array of n: (x, y, z, next x). The last one has no next: copied first.
SID_HOT_INLINE Quad vec3_row(const double* base, std::size_t i, std::size_t n) {
  if (i + 1 < n) [[likely]]
    return load_quad(base + 3 * i);
  return Quad{base[3 * i], base[3 * i + 1], base[3 * i + 2], 0.0};
}

// Rows r0..r3 (one per lane) transposed: cols[k] holds component k of the four rows.
SID_HOT_INLINE void transpose4(Quad r0, Quad r1, Quad r2, Quad r3, Quad cols[4]) {
  const Quad t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);  // a0 b0 a2 b2
  const Quad t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);  // a1 b1 a3 b3
  const Quad t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);  // c0 d0 c2 d2
  const Quad t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);  // c1 d1 c3 d3
  cols[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  cols[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  cols[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  cols[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}

// Components First, First + 1 and First + 2 of rows r0..r3 (one per lane) into the columns c0, c1, c2 of four
// lanes (32-byte aligned, as lane batches are). The unused component's shuffle is dead code.
template <int First>
SID_HOT_INLINE void rows_to_columns3(Quad r0, Quad r1, Quad r2, Quad r3, double* c0, double* c1, double* c2) {
  static_assert(First == 0 || First == 1);
  Quad cols[4];
  transpose4(r0, r1, r2, r3, cols);
  std::memcpy(c0, &cols[First], sizeof(Quad));
  std::memcpy(c1, &cols[First + 1], sizeof(Quad));
  std::memcpy(c2, &cols[First + 2], sizeof(Quad));
}

}  // namespace sid

#pragma GCC diagnostic pop
