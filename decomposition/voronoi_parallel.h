#pragma once
// Voronoi packing on MPI slabs along x (analysis/voronoi_packing.h does the geometry). Collective: every
// rank of `comm` calls it with its owned particles and its slab window; all ranks get the same profile.
//
// Ghosts: one MPI_Allgatherv of the owned particles that fall in some other rank's ghost window (window +-
// ghost width, periodic in x if the domain is). General for slabs of any thickness, the cost grows with the
// rank count. The ghost width starts at initial_ghost_width r_max and doubles until every cell on every rank
// passes the exactness test; a ghost window covering the domain always does. Profile sums are 64-bit
// fixed-point integers reduced with MPI_Allreduce, so the profile, phi0 and (with the default global block
// grid) every per-particle phi are bitwise the same at any rank count.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "analysis/voronoi_packing.h"
#include "core/domain.h"
#include "core/particle_store.h"

namespace sid {

struct ParallelVoronoi {
  // Per owned particle, in the order given (store order).
  std::vector<double> volume, phi;
  VoronoiProfile profile;        // global, identical on every rank
  double ghost_width = 0;        // m: the width that made every cell exact
  int attempts = 0;              // cell computations done (1 + retries)
  std::int64_t ghosts = 0;       // this rank's ghosts in the last attempt
  std::int64_t empty_cells = 0;  // global count of cells left empty by the power diagram
};

// Throws std::runtime_error on every rank alike (no particles anywhere, a centre outside the container, or
// cells still inexact at max_ghost_width).
ParallelVoronoi parallel_voronoi_packing(std::span<const VoronoiParticle> owned, double x_lo, double x_hi,
                                         const Domain& d, MPI_Comm comm, const VoronoiPackingOptions& o = {});
// The owned particles [0, n_owned()) of a store; frozen = the kFrozen flag.
ParallelVoronoi parallel_voronoi_packing(const ParticleStore& s, double x_lo, double x_hi, const Domain& d,
                                         MPI_Comm comm, const VoronoiPackingOptions& o = {});

}  // namespace sid
