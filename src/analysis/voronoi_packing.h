#pragma once
// Local packing fraction from radical (Laguerre) Voronoi cells computed by Voro++: phi_i = V_sphere_i /
// V_cell_i, a phi(z) profile and the bulk phi0 (docs/voronoi.md). Pure computation, no MPI: the slab-parallel
// driver is decomposition/voronoi_parallel.h.
//
// Container: y periodic (or walled), floor = the domain's lo z, lid = max(z + r) + lid_margin, x closed by
// the domain's end walls (or periodic). Coordinates are shifted to the domain's lo corner and scaled by
// r_max before they reach Voro++, whose geometric tolerance (1e-11) is absolute.
//
// Exactness of a cell computed from local + ghost particles. Ghosts are all particles whose centre lies in
// the ghost window [x_lo - g, x_hi + g]; anything beyond a window face that is not a domain end wall is
// missing. A missing particle j cuts cell i only where its power |v - x_j|^2 - r_j^2 is below i's power. At
// a vertex v with distance D_v >= 0 to the missing half-space, j's power is at least D_v^2 - r_max^2, so if
//   D_v^2 - r_max^2 >= |v - x_i|^2 - r_i^2   at every vertex v,
// j cannot cut the (convex) cell: the power bisector is a plane, and the cell lies on i's side of it at all
// its vertices. Cells that fail are flagged, not guessed: the caller widens g and recomputes.
//
// Rank invariance: with global_block_grid (default) the Voro++ container spans the whole domain in x with
// one block grid fixed by global quantities, particles are inserted in id order and the lid and r_max are
// global, so an exact cell sees the same initial box and the same sequence of plane cuts on any slab layout
// (missing particles lie past the neighbouring blocks: by the time Voro++ tests them the cell is final, so
// they never cut; an argument, not a proof, checked bitwise by the unit and MPI tests) and its volume is
// bitwise that of the serial run. Each block costs about 350 bytes. Sums are accumulated in 64-bit fixed
// point, so they too are independent of the order and of the rank count.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/domain.h"
#include "core/vec3.h"

namespace sid {

struct VoronoiParticle {
  std::int64_t id = 0;  // global id: fixes the insertion order, so also the bits of the result
  Vec3 x = Vec3::Zero();
  double radius = 0;
  bool frozen = false;  // e.g. the floor raft; may be kept out of phi0
};

struct VoronoiGeometry {
  Domain domain;              // box; floor at domain.lo z; periodic[0], periodic[1] used (z never)
  double x_lo = 0, x_hi = 0;  // the local slab window (serial: the domain's x extent)
  double ghost_width = 0;     // every particle within this x distance of the window is present
  double r_max = 0;           // largest radius in the whole system; 0: of the particles given
  double z_top = std::numeric_limits<double>::quiet_NaN();  // lid; NaN: max(z + r) given + lid_margin
};

struct VoronoiOptions {
  double lid_margin = 0.0;        // m above the highest sphere top: 0 = a lid touching it
  double block_edge = 3.0;        // Voro++ block edge in r_max (must stay below the ghost width)
  bool global_block_grid = true;  // false: container = window +- ghost width (less memory, rank-dependent
                                  // last bits)
  double exact_margin = 1e-9;     // slack in r_max^2 on the exactness inequality (round-off)
};

struct VoronoiCells {
  // Per local particle, in input order.
  std::vector<double> volume;        // m^3; 0 for a cell the power diagram leaves empty
  std::vector<double> phi;           // V_sphere / volume (+inf for an empty cell, 0 outside the container)
  std::vector<std::uint8_t> exact;   // 1: no particle outside the ghost window can cut this cell
  std::vector<std::uint8_t> inside;  // 0: centre outside the container, no cell (left out of every sum)
  std::size_t n_inexact = 0;         // local cells failing the exactness test
  std::size_t n_outside = 0;         // local centres outside the container (below the floor, past a wall)
  std::size_t n_empty = 0;           // local cells removed entirely by their neighbours' power planes
  double z_top = 0;                  // lid used (m)
  double container_volume = 0;       // m^3 of the Voro++ container
};

// Whether a particle at x belongs in the ghost window [x_lo - w, x_hi + w] (through a periodic image in x
// if the domain is periodic there); the senders of ghosts and compute_voronoi_cells agree through this.
bool in_ghost_window(double x, const Domain& d, double x_lo, double x_hi, double ghost_width);

// Cells of `local` given `ghosts` (other ranks' particles; those outside the ghost window are ignored).
VoronoiCells compute_voronoi_cells(std::span<const VoronoiParticle> local,
                                   std::span<const VoronoiParticle> ghosts, const VoronoiGeometry& g,
                                   const VoronoiOptions& o = {});

// ---- Profiles and phi0 ------------------------------------------------------------------------------------

struct VoronoiPackingOptions {
  double bin_width = 0;        // m; 0: 2 r_max, bins from the floor up to the lid
  double floor_layer = 4.0;    // r_max: centres below floor + this are out of phi0
  double surface_layer = 4.0;  // r_max: centres above h_surface - this are out of phi0
  double column_width = 2.0;   // r_max: x-y columns for the surface height
  double measure_x_lo = 0.25;  // phi0 region in x, as fractions of the channel length
  double measure_x_hi = 0.75;
  bool exclude_frozen = false;        // keep frozen particles out of phi0
  bool profile_in_measure_x = false;  // profile over the phi0 x range only (default: the whole length)
  double h_surface = std::numeric_limits<double>::quiet_NaN();  // m; NaN: the column median below
  VoronoiOptions voronoi;
  double initial_ghost_width = 6.0;  // r_max (parallel driver: doubled until every cell is exact)
  double max_ghost_width = 0;        // m; 0: no limit (the whole domain always gives exact cells)
  double z_top = std::numeric_limits<double>::quiet_NaN();  // parallel driver: the lid (m); NaN: max(z + r)
                                                            // + lid_margin. Every centre must lie below it.
};

// Surface height h_surface: x-y columns of column_width x column_width over the phi0 x range and the full
// width; each non-empty column's highest sphere top (z + r); h_surface = the median of those. The median
// ignores a few lofted grains and a few holes, which a maximum or a mean would not.
struct SurfaceColumns {
  double x0 = 0, x1 = 0, y0 = 0, width = 1;  // columns cover [x0, x1) x the full width
  int nx = 1, ny = 1;
};
SurfaceColumns surface_columns(const Domain& d, double r_max, const VoronoiPackingOptions& o);
// Highest sphere top per column (lowest double where empty): combine ranks with an elementwise max.
std::vector<double> column_tops(std::span<const VoronoiParticle> p, const SurfaceColumns& c, const Domain& d);
double median_column_top(const std::vector<double>& tops);  // NaN when every column is empty

// Everything the sums need, agreed by all ranks.
struct VoronoiLayout {
  double floor_z = 0, bin_width = 0;
  int n_bins = 1;
  double x0 = 0, x1 = 0, z0 = 0, z1 = 0;  // phi0 region: centres in [x0, x1) x [z0, z1)
  double h_surface = 0, r_max = 0, z_top = 0;
  bool exclude_frozen = false, profile_in_measure_x = false;
  double quantum = 0;  // m^3 per fixed-point unit: container box / 2^60, so no sum can overflow
  Domain domain;       // periodic x centres are wrapped into it before binning
};
VoronoiLayout voronoi_layout(const Domain& d, double r_max, double z_top, double h_surface,
                             const VoronoiPackingOptions& o);

// Fixed-point sums (exact, any order): per bin V_sphere, V_cell, count; then phi0's three; then totals.
struct VoronoiSums {
  std::vector<std::int64_t> v;
  explicit VoronoiSums(const VoronoiLayout& l) : v(3 * l.n_bins + 6, 0) {}
};
void accumulate_voronoi(std::span<const VoronoiParticle> p, const VoronoiCells& c, const VoronoiLayout& l,
                        VoronoiSums& s);

struct VoronoiBin {
  double z_lo = 0, z_hi = 0, phi = 0;  // phi = sum V_sphere / sum V_cell of centres in [z_lo, z_hi)
  std::int64_t count = 0;
};
struct VoronoiProfile {
  std::vector<VoronoiBin> bins;
  double phi0 = 0;  // sum V_sphere / sum V_cell over the phi0 region (NaN when it holds no centre)
  std::int64_t n_phi0 = 0;
  double phi_all = 0;  // over every cell
  std::int64_t n_cells = 0;
  VoronoiLayout layout;
};
VoronoiProfile finish_voronoi(const VoronoiSums& s, const VoronoiLayout& l);

// Serial convenience: every particle local, window = the domain.
struct VoronoiPacking {
  VoronoiCells cells;
  VoronoiProfile profile;
};
VoronoiPacking voronoi_packing(std::span<const VoronoiParticle> p, const Domain& d,
                               const VoronoiPackingOptions& o = {});

}  // namespace sid
