#pragma once
// Packing fraction from exact sphere-slice volumes: the solid volume of every sphere falling in each
// horizontal slab of a window, divided by the slab volume. An independent check on the Voronoi phi (the two
// agree in the bulk; the slice profile has no free-surface or floor convention to choose).
#include <vector>

#include "core/vec3.h"

namespace sid {

struct SliceProfile {
  double z0 = 0, bin = 0;   // bin k covers [z0 + k bin, z0 + (k + 1) bin)
  std::vector<double> phi;  // solid fraction per bin
  double phi_window = 0;    // solid fraction of [z_lo, z_hi] of the window
};

// Volume of the part of a sphere (centre height zc, radius r) between heights a < b.
double sphere_slice_volume(double zc, double r, double a, double b);
// Spheres with centres in [x_lo, x_hi] (the window spans the whole periodic width `area_y`); slabs of
// `bin` from z0 up to z_top; phi_window over [z_lo, z_hi].
SliceProfile slice_packing(const std::vector<Vec3>& x, const std::vector<double>& r, double x_lo, double x_hi,
                           double width, double z0, double z_top, double bin, double z_lo, double z_hi);
// Height below which `fraction` of the sphere tops (z + r) of the window lie: a robust free-surface height.
double surface_height(const std::vector<Vec3>& x, const std::vector<double>& r, double x_lo, double x_hi,
                      double fraction = 0.99);

}  // namespace sid
