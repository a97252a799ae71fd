#include "app/impact_dilation.h"

#include "decomposition/voronoi_parallel.h"

namespace sid {

DepthPacking measure_depth_packing(const Simulation& sim, MPI_Comm comm, double base_radius, double bin) {
  const Domain& d = sim.settings().domain;
  DomainExchange& ex = sim.exchange();
  Communicator& cm = ex.comm();
  const std::vector<double> faces = ex.slab_faces();
  const int rank = cm.rank();
  const ParallelVoronoi vor = parallel_voronoi_packing(sim.store(), faces[rank], faces[rank + 1], d, comm);
  const double L = d.length(0), x_lo = d.lo[0] + 0.25 * L, x_hi = d.hi[0] - 0.25 * L;
  const double line = region_surface(sim.store(), x_lo, x_hi, d.lo[1], d.hi[1], 2.0 * base_radius, cm);
  const DepthPackingLayout l =
      depth_packing_layout(line, d.lo[2], bin, x_lo, x_hi, d.length(0) * d.length(1) * d.length(2) * 4.0);
  std::vector<std::int64_t> sums = depth_packing_sums(sim.store(), vor.volume, l);
  cm.sum(sums);
  DepthPacking p = finish_depth_packing(sums, l);
  p.bulk_phi0 = vor.profile.phi0;
  return p;
}

}  // namespace sid
