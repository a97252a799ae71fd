// Voronoi packing (analysis/voronoi_packing): lattices with known cells, volume conservation, the radical
// plane of a two-size pair, the exactness test against a too-narrow ghost window, profile and phi0 sums.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "analysis/voronoi_packing.h"

using namespace sid;

namespace {

constexpr double kA = 1e-3;  // lattice spacing, m: SI-sized like a real bed

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

Domain box(double lx, double ly, double lz, bool periodic_x = false) {
  Domain d;
  d.lo = Vec3::Zero();
  d.hi = Vec3(lx, ly, lz);
  d.periodic = {periodic_x, true, false};
  return d;
}

VoronoiGeometry serial(const Domain& d, double z_top = std::numeric_limits<double>::quiet_NaN()) {
  VoronoiGeometry g;
  g.domain = d;
  g.x_lo = d.lo[0];
  g.x_hi = d.hi[0];
  g.z_top = z_top;
  return g;
}

// Simple cubic, sites at (i + 1/2) a: walls at half a spacing.
std::vector<VoronoiParticle> cubic(int nx, int ny, int nz, double r, double jitter = 0, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<VoronoiParticle> p;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 x = kA * Vec3(i + 0.5 + u(rng), j + 0.5 + u(rng), k + 0.5 + u(rng));
        p.push_back({static_cast<std::int64_t>(p.size() + 1), x, r});
      }
  return p;
}

}  // namespace

TEST(VoronoiPacking, SimpleCubicCellsAreCubes) {
  const double r = 0.4 * kA;
  const auto p = cubic(6, 5, 4, r);
  const VoronoiCells c = compute_voronoi_cells(p, {}, serial(box(6 * kA, 5 * kA, 4 * kA), 4 * kA));
  ASSERT_EQ(c.volume.size(), p.size());
  EXPECT_EQ(c.n_inexact, 0u);
  EXPECT_EQ(c.n_outside, 0u);
  const double phi = sphere_volume(r) / (kA * kA * kA);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(c.volume[i] / (kA * kA * kA), 1.0, 1e-10);
    EXPECT_NEAR(c.phi[i], phi, 1e-10);
    EXPECT_TRUE(c.exact[i]);
  }
}

TEST(VoronoiPacking, SimpleCubicProfileAndPhi0) {
  const double r = 0.4 * kA;
  const auto p = cubic(8, 5, 10, r);
  VoronoiPackingOptions o;
  o.voronoi.lid_margin = 0.5 * kA - r;  // lid half a spacing above the top layer
  o.bin_width = kA;
  o.floor_layer = o.surface_layer = 2.0 * kA / r;  // two spacings
  const VoronoiPacking res = voronoi_packing(p, box(8 * kA, 5 * kA, 20 * kA), o);
  const double phi = sphere_volume(r) / (kA * kA * kA);
  const VoronoiProfile& pr = res.profile;
  EXPECT_NEAR(pr.layout.z_top, 10 * kA, 1e-15);
  ASSERT_EQ(pr.bins.size(), 10u);
  for (const auto& b : pr.bins) {
    EXPECT_EQ(b.count, 40);
    EXPECT_NEAR(b.phi, phi, 1e-10);
  }
  // Surface = median column top = top layer centre + r; phi0 region: x middle half (4 columns of sites),
  // z in [2a, 9.9a - 2a): layers 2..7.
  EXPECT_NEAR(pr.layout.h_surface, 9.5 * kA + r, 1e-15);
  EXPECT_EQ(pr.n_phi0, 4 * 5 * 6);
  EXPECT_NEAR(pr.phi0, phi, 1e-10);
  EXPECT_EQ(pr.n_cells, static_cast<std::int64_t>(p.size()));
}

TEST(VoronoiPacking, FccInteriorIsClosePacked) {
  // FCC, cubic cell a, touching spheres r = a / (2 sqrt 2); periodic in x and y, floor and lid in z.
  const double r = kA / (2.0 * std::sqrt(2.0));
  const int n = 4;
  const Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::vector<VoronoiParticle> p;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const Vec3& b : basis)
          p.push_back(
              {static_cast<std::int64_t>(p.size() + 1), kA * (Vec3(i, j, k) + b + Vec3::Constant(0.25)), r});
  const VoronoiCells c = compute_voronoi_cells(p, {}, serial(box(n * kA, n * kA, n * kA, true), n * kA));
  int interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].x[2] < 1.2 * kA || p[i].x[2] > (n - 1.2) * kA) continue;  // floor and lid cut the outer cells
    ++interior;
    EXPECT_NEAR(c.volume[i], 0.25 * kA * kA * kA, 1e-10 * kA * kA * kA);
    EXPECT_NEAR(c.phi[i], std::numbers::pi / (3.0 * std::sqrt(2.0)), 1e-10);
  }
  EXPECT_GT(interior, 100);
  EXPECT_NEAR(std::numbers::pi / (3.0 * std::sqrt(2.0)), 0.74048, 1e-5);
}

TEST(VoronoiPacking, PolydisperseCellsFillTheContainer) {
  for (bool periodic_x : {false, true}) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(0, 10 * kA), uy(0, 8 * kA), uz(0, 6 * kA),
        ur(0.3 * kA, 0.9 * kA);
    std::vector<VoronoiParticle> p;
    for (int t = 0; t < 20000 && p.size() < 250; ++t) {  // random sequential addition, no overlaps
      const Vec3 x(ux(rng), uy(rng), uz(rng));
      const double rad = ur(rng);
      if (x[2] < rad || x[2] > 6 * kA - rad || (!periodic_x && (x[0] < rad || x[0] > 10 * kA - rad)))
        continue;
      bool free = true;
      for (const auto& q : p) {
        Vec3 dx = q.x - x;
        dx[1] -= 8 * kA * std::round(dx[1] / (8 * kA));
        if (periodic_x) dx[0] -= 10 * kA * std::round(dx[0] / (10 * kA));
        free = free && dx.norm() >= rad + q.radius;
      }
      if (free) p.push_back({static_cast<std::int64_t>(p.size() + 1), x, rad});
    }
    ASSERT_GE(p.size(), 150u);
    const VoronoiCells c = compute_voronoi_cells(p, {}, serial(box(10 * kA, 8 * kA, 6 * kA, periodic_x)));
    double sum = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      sum += c.volume[i];
      EXPECT_LT(c.phi[i], 1.0);  // non-overlapping spheres lie inside their radical cells
    }
    EXPECT_EQ(c.n_empty, 0u);
    EXPECT_NEAR(sum / c.container_volume, 1.0, 1e-9);
    double top = 0;
    for (const auto& q : p) top = std::max(top, q.x[2] + q.radius);
    EXPECT_NEAR(c.container_volume, 10 * kA * 8 * kA * top, 1e-12 * c.container_volume);
  }
}

TEST(VoronoiPacking, RadicalPlaneOfTwoSizes) {
  // Two spheres on a line along x in a 4 x 2 x 2 mm box: the power plane sits at
  // x_i + (d^2 + r_i^2 - r_j^2) / (2 d) from i, not at the midpoint.
  const double ri = 0.5 * kA, rj = 0.8 * kA, dist = 1.5 * kA;
  const std::vector<VoronoiParticle> p = {{1, kA * Vec3(1, 1, 1), ri},
                                          {2, kA * Vec3(1, 1, 1) + Vec3(dist, 0, 0), rj}};
  const VoronoiCells c = compute_voronoi_cells(p, {}, serial(box(4 * kA, 2 * kA, 2 * kA), 2 * kA));
  const double plane = kA + (dist * dist + ri * ri - rj * rj) / (2 * dist);
  const double section = 2 * kA * 2 * kA;
  EXPECT_NEAR(c.volume[0], plane * section, 1e-12 * c.container_volume);
  EXPECT_NEAR(c.volume[1], (4 * kA - plane) * section, 1e-12 * c.container_volume);
  EXPECT_GT(std::abs(plane - (kA + 0.5 * dist)), 0.1 * kA);  // visibly off the ordinary Voronoi midplane
}

TEST(VoronoiPacking, ExactnessFlagsNarrowGhostWindows) {
  const double r = 0.4 * kA;
  const auto all = cubic(24, 5, 6, r, 0.1, 3);
  const Domain d = box(24 * kA, 5 * kA, 6 * kA);
  const VoronoiCells ref = compute_voronoi_cells(all, {}, serial(d));
  VoronoiGeometry g = serial(d);
  g.x_lo = 9 * kA;
  g.x_hi = 15 * kA;
  g.r_max = r;
  g.z_top = ref.z_top;
  std::vector<VoronoiParticle> local, ghosts;
  std::vector<double> ref_volume;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].x[0] >= g.x_lo && all[i].x[0] < g.x_hi) {
      local.push_back(all[i]);
      ref_volume.push_back(ref.volume[i]);
    } else {
      ghosts.push_back(all[i]);  // compute_voronoi_cells keeps those within the ghost width
    }
  for (bool global : {true, false}) {
    VoronoiOptions o;
    o.global_block_grid = global;
    g.ghost_width = 0.3 * kA;  // not even the next layer: the face layers' cells reach into the void
    const VoronoiCells narrow = compute_voronoi_cells(local, ghosts, g, o);
    EXPECT_GE(narrow.n_inexact, 2u * 5 * 6);  // at least both face layers
    for (std::size_t i = 0; i < local.size(); ++i)
      if (narrow.exact[i]) {
        EXPECT_NEAR(narrow.volume[i], ref_volume[i], 1e-12 * ref_volume[i]);  // an exact flag is never wrong
      }
    g.ghost_width = 4 * r;
    const VoronoiCells wide = compute_voronoi_cells(local, ghosts, g, o);
    EXPECT_EQ(wide.n_inexact, 0u);
    for (std::size_t i = 0; i < local.size(); ++i) {
      if (global) {
        EXPECT_EQ(wide.volume[i], ref_volume[i]);  // bitwise: same grid, same id order, same cuts
      } else {
        EXPECT_NEAR(wide.volume[i], ref_volume[i], 1e-12 * ref_volume[i]);
      }
    }
  }
}

TEST(VoronoiPacking, SurfaceIsTheMedianColumnTop) {
  Domain d = box(4 * kA, 2 * kA, 10 * kA);
  VoronoiPackingOptions o;
  o.measure_x_lo = 0;
  o.measure_x_hi = 1;
  o.column_width = 2.0;  // r_max = 0.5 mm: 1 mm columns, 4 x 2 of them
  const SurfaceColumns c = surface_columns(d, 0.5 * kA, o);
  ASSERT_EQ(c.nx, 4);
  ASSERT_EQ(c.ny, 2);
  std::vector<VoronoiParticle> p;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) p.push_back({0, kA * Vec3(i + 0.5, j + 0.5, 3), 0.5 * kA});
  p.push_back({0, kA * Vec3(0.5, 0.5, 9), 0.5 * kA});  // one lofted grain does not move the median
  const auto tops = column_tops(p, c, d);
  EXPECT_DOUBLE_EQ(median_column_top(tops), 3.5 * kA);
  EXPECT_TRUE(std::isnan(median_column_top(std::vector<double>(3, std::numeric_limits<double>::lowest()))));
}

TEST(VoronoiPacking, CentresOutsideTheBoxHaveNoCell) {
  const Domain d = box(2 * kA, 2 * kA, 2 * kA);
  const std::vector<VoronoiParticle> p = {{1, kA * Vec3(1, 1, 1), 0.4 * kA},
                                          {2, kA * Vec3(2.5, 1, 1), 0.4 * kA}};
  const VoronoiCells c = compute_voronoi_cells(p, {}, serial(d));
  EXPECT_EQ(c.n_outside, 1u);
  EXPECT_TRUE(c.inside[0]);
  EXPECT_FALSE(c.inside[1]);
}
