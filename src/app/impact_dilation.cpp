#include "app/impact_dilation.h"

#include "decomposition/voronoi_parallel.h"
#include "sensors/sensor_grid.h"

namespace sid {

DepthPacking measure_depth_packing(const Simulation& sim, MPI_Comm comm, double base_radius, double bin) {
  const Domain& d = sim.settings().domain;
  DomainExchange& ex = sim.exchange();
  Communicator& cm = ex.comm();
  const std::vector<double> faces = ex.slab_faces();
  const int rank = cm.rank();
  const ParallelVoronoi vor = parallel_voronoi_packing(sim.store(), faces[rank], faces[rank + 1], d, comm);
  // The grain line as the sensor grid draws it: surface cells of 8 R, their highest tops averaged.
  std::vector<double> tops =
      surface_cell_tops(sim.store(), d.lo[0], d.hi[0], d.lo[1], d.hi[1], 8.0 * base_radius);
  cm.max(tops);
  const double line = grain_line_from_cells(tops);
  const double L = d.length(0);
  const DepthPackingLayout l =
      depth_packing_layout(line, d.lo[2], bin, d.lo[0] + 0.25 * L, d.hi[0] - 0.25 * L,
                           d.length(0) * d.length(1) * d.length(2) * 4.0);
  std::vector<std::int64_t> sums = depth_packing_sums(sim.store(), vor.volume, l);
  cm.sum(sums);
  return finish_depth_packing(sums, l);
}

}  // namespace sid
