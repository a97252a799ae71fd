#include "app/impact_dilation.h"

#include "decomposition/voronoi_parallel.h"

namespace sid {

DepthPacking measure_depth_packing(const Simulation& sim, MPI_Comm comm, double base_radius, double bin) {
  const Domain& d = sim.settings().domain;
  DomainExchange& ex = sim.exchange();
  Communicator& cm = ex.comm();
  const std::vector<double> faces = ex.slab_faces();
  const int rank = cm.rank();
  const double L = d.length(0), x_lo = d.lo[0] + 0.25 * L, x_hi = d.hi[0] - 0.25 * L;
  const double line = region_surface(sim.store(), x_lo, x_hi, d.lo[1], d.hi[1], 2.0 * base_radius, cm);
  // The lid at the same height above the region's surface at the start and the end: a heap at the far wall
  // or a grain still in flight would otherwise raise it and stretch the top bin's cells (a false dilation).
  // Centres above it (in flight, on a heap) get no cell.
  VoronoiPackingOptions vo;
  vo.z_top = line + 2.0 * base_radius;
  const ParticleStore& s = sim.store();
  std::vector<VoronoiParticle> below;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (s.x[i][2] < vo.z_top)
      below.push_back({s.id[i], s.x[i], s.radius[i], s.frozen(i)}), index.push_back(i);
  const ParallelVoronoi vor = parallel_voronoi_packing(below, faces[rank], faces[rank + 1], d, comm, vo);
  std::vector<double> volume(s.n_owned(), 0.0);
  for (std::size_t k = 0; k < index.size(); ++k) volume[index[k]] = vor.volume[k];
  const DepthPackingLayout l =
      depth_packing_layout(line, d.lo[2], bin, x_lo, x_hi, d.length(0) * d.length(1) * d.length(2) * 4.0);
  std::vector<std::int64_t> sums = depth_packing_sums(s, volume, l);
  cm.sum(sums);
  DepthPacking p = finish_depth_packing(sums, l);
  p.bulk_phi0 = vor.profile.phi0;
  return p;
}

}  // namespace sid
