#pragma once
// Rows of four doubles moved into the columns of a lane batch: the per-pair state of a grain (x, v, w: three
// doubles each, side by side in the store) loaded four at a time and transposed in registers, so filling
// four lanes takes one vector store per component instead of one scalar store per lane and component.
// GCC / Clang vector extensions: AVX gives the 4-double vectors (the only builds that batch the pairs).
#include <cstddef>
#include <cstring>

#include "physics/contact_law.h"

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

// Rows r0..r3 (one per lane) into columns: c0[0..3] = the rows' first components, c1 the second, c2 the
// third (the fourth is dropped). The columns are 32-byte aligned (lane batches are).
SID_HOT_INLINE void rows_to_columns3(Quad r0, Quad r1, Quad r2, Quad r3, double* c0, double* c1, double* c2) {
  const Quad t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);  // x0 x1 z0 z1
  const Quad t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);  // y0 y1 . .
  const Quad t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);  // x2 x3 z2 z3
  const Quad t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);  // y2 y3 . .
  const Quad x = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  const Quad y = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  const Quad z = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  std::memcpy(c0, &x, sizeof x);
  std::memcpy(c1, &y, sizeof y);
  std::memcpy(c2, &z, sizeof z);
}

// The same for the rows' second to fourth components (c0 gets the second).
SID_HOT_INLINE void rows_to_columns3_high(Quad r0, Quad r1, Quad r2, Quad r3, double* c0, double* c1,
                                          double* c2) {
  const Quad t0 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);  // y0 y1 w0 w1
  const Quad t1 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);  // . . z0 z1
  const Quad t2 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);  // y2 y3 w2 w3
  const Quad t3 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);  // . . z2 z3
  const Quad y = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  const Quad z = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  const Quad w = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  std::memcpy(c0, &y, sizeof y);
  std::memcpy(c1, &z, sizeof z);
  std::memcpy(c2, &w, sizeof w);
}

}  // namespace sid
