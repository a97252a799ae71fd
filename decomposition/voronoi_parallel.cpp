#include "decomposition/voronoi_parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "engine/collective_error.h"

namespace sid {

namespace {

struct PackedGhost {  // sent as bytes: every rank runs the same binary
  std::int64_t id;
  double x, y, z, r;
};

// Every rank's ghosts from the others: owned particles inside any other rank's ghost window.
std::vector<VoronoiParticle> gather_ghosts(std::span<const VoronoiParticle> owned,
                                           const std::vector<double>& win, const Domain& d, double G,
                                           int rank, int size, MPI_Comm comm) {
  std::vector<PackedGhost> send;
  for (const auto& p : owned)
    for (int r = 0; r < size; ++r)
      if (r != rank && in_ghost_window(p.x[0], d, win[2 * r], win[2 * r + 1], G)) {
        send.push_back({p.id, p.x[0], p.x[1], p.x[2], p.radius});
        break;
      }
  const int bytes = static_cast<int>(send.size() * sizeof(PackedGhost));
  std::vector<int> counts(size), displs(size);
  MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  long long total = 0;
  for (int r = 0; r < size; ++r) {
    displs[r] = static_cast<int>(total);
    total += counts[r];
  }
  if (total > std::numeric_limits<int>::max())
    throw CollectiveError("voronoi: ghost exchange above 2 GiB; use fewer ranks or a smaller ghost width");
  std::vector<PackedGhost> recv(total / sizeof(PackedGhost));
  MPI_Allgatherv(send.data(), bytes, MPI_BYTE, recv.data(), counts.data(), displs.data(), MPI_BYTE, comm);
  std::vector<VoronoiParticle> ghosts;
  const std::size_t own_lo = displs[rank] / sizeof(PackedGhost),
                    own_hi = own_lo + counts[rank] / sizeof(PackedGhost);
  for (std::size_t k = 0; k < recv.size(); ++k)
    if (k < own_lo || k >= own_hi)
      ghosts.push_back({recv[k].id, Vec3(recv[k].x, recv[k].y, recv[k].z), recv[k].r});
  return ghosts;
}

}  // namespace

ParallelVoronoi parallel_voronoi_packing(std::span<const VoronoiParticle> owned, double x_lo, double x_hi,
                                         const Domain& d, MPI_Comm comm, const VoronoiPackingOptions& o) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);

  // Global r_max and lid (max and min are exact in any order), particle count.
  double mx[2] = {0.0, std::numeric_limits<double>::lowest()};
  double win[2] = {x_lo, x_hi};  // widened to every owned centre: particles may sit just past a slab face
  for (const auto& p : owned) {
    mx[0] = std::max(mx[0], p.radius);
    mx[1] = std::max(mx[1], p.x[2] + p.radius);
    win[0] = std::min(win[0], p.x[0]);
    win[1] = std::max(win[1], p.x[0]);
  }
  MPI_Allreduce(MPI_IN_PLACE, mx, 2, MPI_DOUBLE, MPI_MAX, comm);
  long long n_all = static_cast<long long>(owned.size());
  MPI_Allreduce(MPI_IN_PLACE, &n_all, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (n_all == 0 || !(mx[0] > 0)) throw CollectiveError("voronoi: no particles (or no positive radius)");
  std::vector<double> windows(2 * size);
  MPI_Allgather(win, 2, MPI_DOUBLE, windows.data(), 2, MPI_DOUBLE, comm);

  VoronoiGeometry g;
  g.domain = d;
  g.x_lo = win[0];
  g.x_hi = win[1];
  g.r_max = mx[0];
  g.z_top = std::isfinite(o.z_top) ? o.z_top : mx[1] + o.voronoi.lid_margin;
  ParallelVoronoi out;
  VoronoiCells cells;
  double G = o.initial_ghost_width * g.r_max;
  for (;;) {
    const std::vector<VoronoiParticle> ghosts = gather_ghosts(owned, windows, d, G, rank, size, comm);
    g.ghost_width = G;
    cells = compute_voronoi_cells(owned, ghosts, g, o.voronoi);
    ++out.attempts;
    out.ghosts = static_cast<std::int64_t>(ghosts.size());
    long long bad[3] = {static_cast<long long>(cells.n_inexact), static_cast<long long>(cells.n_outside),
                        static_cast<long long>(cells.n_empty)};
    MPI_Allreduce(MPI_IN_PLACE, bad, 3, MPI_LONG_LONG, MPI_SUM, comm);
    out.empty_cells = bad[2];
    if (bad[1] > 0)
      throw CollectiveError("voronoi: " + std::to_string(bad[1]) +
                            " particle centres lie outside the box (below the floor or past an end wall)");
    if (bad[0] == 0) break;
    // A ghost window as long as the domain holds every particle: no cell can fail past that.
    if (G > 2.0 * d.length(0)) throw std::logic_error("voronoi: inexact cells with every particle present");
    if (o.max_ghost_width > 0 && G >= o.max_ghost_width)
      throw CollectiveError("voronoi: " + std::to_string(bad[0]) + " cells not exact at ghost width " +
                            std::to_string(G) + " m (max_ghost_width)");
    G = o.max_ghost_width > 0 ? std::min(2.0 * G, o.max_ghost_width) : 2.0 * G;
  }
  out.ghost_width = G;
  out.volume = cells.volume;
  out.phi = cells.phi;

  // Surface height from the global column maxima, then the fixed-point sums.
  const SurfaceColumns cols = surface_columns(d, g.r_max, o);
  std::vector<double> tops = column_tops(owned, cols, d);
  MPI_Allreduce(MPI_IN_PLACE, tops.data(), static_cast<int>(tops.size()), MPI_DOUBLE, MPI_MAX, comm);
  const double h = std::isnan(o.h_surface) ? median_column_top(tops) : o.h_surface;
  const VoronoiLayout l = voronoi_layout(d, g.r_max, g.z_top, h, o);
  VoronoiSums sums(l);
  accumulate_voronoi(owned, cells, l, sums);
  MPI_Allreduce(MPI_IN_PLACE, sums.v.data(), static_cast<int>(sums.v.size()), MPI_INT64_T, MPI_SUM, comm);
  out.profile = finish_voronoi(sums, l);
  return out;
}

ParallelVoronoi parallel_voronoi_packing(const ParticleStore& s, double x_lo, double x_hi, const Domain& d,
                                         MPI_Comm comm, const VoronoiPackingOptions& o) {
  std::vector<VoronoiParticle> p(s.n_owned());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = {s.id[i], s.x[i], s.radius[i], s.frozen(i)};
  return parallel_voronoi_packing(p, x_lo, x_hi, d, comm, o);
}

}  // namespace sid
