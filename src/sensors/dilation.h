#pragma once
// The dilation a wave leaves (MEASUREMENTS.md 5): the Voronoi packing fraction per depth below the surface,
// at the start and at the end, over the measurement region; %drho(z) = (phi_end - phi_0) / phi_0 x 100
// (negative = dilated); the simulated loft depth z_SD; and the channel height change dz from marker grains
// (the authors: each lateral bin's 20 top grains at t = 0, followed by id).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "core/particle_store.h"
#include "decomposition/communicator.h"
#include "sensors/sensor_grid.h"

namespace sid {

// Depth bins of `bin` m hanging from a surface height, over centres in [x_lo, x_hi); frozen grains left out.
struct DepthPackingLayout {
  double surface = 0, bin = 0, x_lo = 0, x_hi = 0, floor = 0;
  int bins = 0;        // down to the floor (the last one may be shorter)
  double quantum = 0;  // m^3 per fixed-point unit
};
DepthPackingLayout depth_packing_layout(double surface, double floor, double bin, double x_lo, double x_hi,
                                        double max_cell_volume_sum);

// The surface the depth bins hang from: the median over x-y cells of `cell` in [x_lo, x_hi) x the width of
// each cell's highest sphere top (z + r). The median ignores the few grains still in flight at the end and a
// heap at an end wall (the region is the middle half). Collective.
double region_surface(const ParticleStore& s, double x_lo, double x_hi, double y_lo, double y_hi, double cell,
                      Communicator& comm);

// Fixed-point sums per bin: sphere volume, cell volume, count (3 x bins), so any order and any rank count
// give the same bits once summed over ranks.
std::vector<std::int64_t> depth_packing_sums(const ParticleStore& s, std::span<const double> cell_volume,
                                             const DepthPackingLayout& l);

struct DepthPacking {
  double surface = 0, floor = 0, bin = 0;
  double bulk_phi0 = 0;  // the bed's phi0 as `sid prepare` reports it (surface and floor layers left out)
  std::vector<double> depth_top, phi;  // per bin: the top's depth below the surface (m), sum Vs / sum Vc
  std::vector<std::int64_t> count;
};
DepthPacking finish_depth_packing(std::span<const std::int64_t> sums, const DepthPackingLayout& l);
nlohmann::json to_json(const DepthPacking& p);
DepthPacking depth_packing_from_json(const nlohmann::json& j);

// %drho per depth bin (bins with grains in both), z_SD: the bottom of the deepest bin whose dilation exceeds
// 1 % ("the depth ... where the dilation profile last exceeds 1 %"; 0 when none does; "n/a" when it is the
// deepest bin: the dilation reaches the floor).
struct DilationProfile {
  std::vector<double> depth_mid_over_R, percent;  // per bin
  double z_sd_over_R = 0;
  bool reaches_floor = false;
  double mean_percent = 0;  // over every grain of the region (sum Vs / sum Vc of all bins)
};
DilationProfile dilation_profile(const DepthPacking& start, const DepthPacking& end, double base_radius);
nlohmann::json to_json(const DilationProfile& d);

// Marker grains for the height change: per sensor column, its `per_column` highest free grains (z + r; ties
// by id). Collective; the result is complete on rank 0 only.
struct SurfaceMarkers {
  std::vector<std::int64_t> id;
  std::vector<std::int32_t> column;
  std::vector<double> top;  // z + r at the pick (m)
};
SurfaceMarkers pick_surface_markers(const ParticleStore& s, const SensorGeometry& g, Communicator& comm,
                                    int per_column = 20);
nlohmann::json to_json(const SurfaceMarkers& m);
SurfaceMarkers surface_markers_from_json(const nlohmann::json& j);
// The markers' tops now (rank 0; -inf for a marker no longer in the store). Collective.
std::vector<double> marker_tops_now(const ParticleStore& s, const SurfaceMarkers& m, Communicator& comm);
// dz per column in % of R: the mean rise of its markers after dropping those beyond 2 sd (a thrown or lost
// grain is not a height change; the authors drop outliers of the heights instead), and over the columns in
// [c_begin, c_end).
nlohmann::json height_change(const SurfaceMarkers& m, std::span<const double> tops_now, int columns,
                             int c_begin, int c_end, double base_radius);

}  // namespace sid
