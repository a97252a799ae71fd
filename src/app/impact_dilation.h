#pragma once
// The impact run's packing probe: radical Voronoi cells of the whole bed (Voro++ on the slabs,
// decomposition/voronoi_parallel.h), binned by depth below the region's surface (region_surface: cells of
// 2 R) over the measurement region (the middle half), the same bits at any rank count. Collective.
#include <mpi.h>

#include "engine/simulation.h"
#include "sensors/dilation.h"

namespace sid {

DepthPacking measure_depth_packing(const Simulation& sim, MPI_Comm comm, double base_radius, double bin);

}  // namespace sid
