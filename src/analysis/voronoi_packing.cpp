#include "analysis/voronoi_packing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <voro++/voro++.hh>

namespace sid {

namespace {

constexpr double kLowest = std::numeric_limits<double>::lowest();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

int block_count(double length, double edge) {
  return std::max(1, static_cast<int>(std::floor(length / edge)));
}

// x + k L (k in -1, 0, 1) inside [a, b], or NaN: which periodic image of a ghost the window sees.
double image_in(double x, double a, double b, double L, bool periodic) {
  if (x >= a && x <= b) return x;
  if (periodic) {
    if (x - L >= a && x - L <= b) return x - L;
    if (x + L >= a && x + L <= b) return x + L;
  }
  return kNaN;
}

double wrap(double x, double lo, double L, bool periodic) {
  if (!periodic) return x;
  const double u = std::fmod(x - lo, L);
  return lo + (u < 0 ? u + L : u);
}

// The window seen by periodic x wraps onto the whole domain.
bool window_covers(const Domain& d, double wl, double wh) {
  return d.periodic[0] ? (wh - wl >= d.length(0)) : (wl <= d.lo[0] && wh >= d.hi[0]);
}

}  // namespace

bool in_ghost_window(double x, const Domain& d, double x_lo, double x_hi, double ghost_width) {
  const double wl = x_lo - ghost_width, wh = x_hi + ghost_width;
  return window_covers(d, wl, wh) || !std::isnan(image_in(x, wl, wh, d.length(0), d.periodic[0]));
}

VoronoiCells compute_voronoi_cells(std::span<const VoronoiParticle> local,
                                   std::span<const VoronoiParticle> ghosts, const VoronoiGeometry& g,
                                   const VoronoiOptions& o) {
  const Domain& d = g.domain;
  const std::size_t n = local.size();
  VoronoiCells out;
  out.volume.assign(n, 0.0);
  out.phi.assign(n, 0.0);
  out.exact.assign(n, 0);
  out.inside.assign(n, 0);

  double r_max = g.r_max, top = kLowest;
  for (auto set : {local, ghosts})
    for (const auto& p : set) {
      if (g.r_max <= 0) r_max = std::max(r_max, p.radius);
      top = std::max(top, p.x[2] + p.radius);
    }
  out.z_top = std::isnan(g.z_top) ? top + o.lid_margin : g.z_top;
  if (n == 0 || !(r_max > 0)) return out;

  // The ghost window and which of its faces are not real walls (missing particles may lie beyond those).
  const double Lx = d.length(0), Ly = d.length(1);
  const bool px = d.periodic[0], py = d.periodic[1];
  const double wl = g.x_lo - g.ghost_width, wh = g.x_hi + g.ghost_width;
  const bool covers = window_covers(d, wl, wh);
  const bool open_lo = !covers && (px || wl > d.lo[0]);
  const bool open_hi = !covers && (px || wh < d.hi[0]);

  // Container in scaled coordinates X = (x - lo) / r_max.
  const double s = r_max;
  const bool global = o.global_block_grid || covers;
  double ax = 0, bx = Lx / s;
  if (!global) {
    ax = (px ? wl : std::max(wl, d.lo[0])) - d.lo[0];
    bx = (px ? wh : std::min(wh, d.hi[0])) - d.lo[0];
    ax /= s;
    bx /= s;
  }
  const double by = Ly / s, bz = (out.z_top - d.lo[2]) / s;
  if (!(bz > 0)) throw std::invalid_argument("voronoi: the lid is not above the floor");
  const int nx = block_count(bx - ax, o.block_edge), ny = block_count(by, o.block_edge),
            nz = block_count(bz, o.block_edge);
  if (static_cast<double>(nx) * ny * nz > 1e9)
    throw std::invalid_argument("voronoi: more than 1e9 Voro++ blocks; raise block_edge");
  voro::container_poly con(ax, bx, 0.0, by, 0.0, bz, nx, ny, nz, global && px, py, false, 8);
  out.container_volume = (bx - ax) * by * bz * s * s * s;

  // Scaled position of each particle as inserted (ghosts at the periodic image the window sees in window
  // mode; the global periodic container maps images itself).
  auto scaled = [&](const Vec3& x, double xs) {
    return Vec3((xs - d.lo[0]) / s, (x[1] - d.lo[1]) / s, (x[2] - d.lo[2]) / s);
  };
  struct Entry {
    std::int64_t id;
    int index;  // >= 0: local, < 0: ghost -1 - j
    double x;   // x to insert (ghost image), m
  };
  std::vector<Entry> order;
  order.reserve(n + ghosts.size());
  for (std::size_t i = 0; i < n; ++i) order.push_back({local[i].id, static_cast<int>(i), local[i].x[0]});
  for (std::size_t j = 0; j < ghosts.size(); ++j) {
    const double xi = covers ? ghosts[j].x[0] : image_in(ghosts[j].x[0], wl, wh, Lx, px);
    if (std::isnan(xi)) continue;  // outside the ghost window: treated as missing, as the check assumes
    order.push_back({ghosts[j].id, -1 - static_cast<int>(j), global ? ghosts[j].x[0] : xi});
  }
  // Id order makes the order inside every block, hence the cut sequence, independent of the slab layout.
  std::sort(order.begin(), order.end(),
            [](const Entry& a, const Entry& b) { return a.id != b.id ? a.id < b.id : a.index > b.index; });
  voro::particle_order vo(static_cast<int>(2 * n + 16));
  std::vector<Vec3> X(n, Vec3::Zero());
  std::vector<std::uint8_t>& inside = out.inside;
  for (const Entry& e : order) {
    const VoronoiParticle& p = e.index >= 0 ? local[e.index] : ghosts[-1 - e.index];
    const Vec3 q = scaled(p.x, e.x);
    if (e.index >= 0) {
      X[e.index] = q;
      const auto before = vo.op - vo.o;
      con.put(vo, e.index, q[0], q[1], q[2], p.radius / s);
      inside[e.index] = vo.op - vo.o != before;  // Voro++ drops centres outside non-periodic faces
    } else {
      con.put(e.index, q[0], q[1], q[2], p.radius / s);
    }
  }
  con.max_radius = 1.0;  // the global r_max: the same search bound on every rank
  for (std::size_t i = 0; i < n; ++i) out.n_outside += !inside[i];

  const double WL = (wl - d.lo[0]) / s, WH = (wh - d.lo[0]) / s, s3 = s * s * s;
  voro::voronoicell c;
  std::vector<double> v;
  voro::c_loop_order loop(con, vo);
  if (loop.start()) do {
      const int i = loop.pid();
      const double ri = local[i].radius / s;
      if (!con.compute_cell(c, loop)) {  // a small sphere swallowed by larger neighbours' power regions
        out.exact[i] = 1;
        out.phi[i] = std::numeric_limits<double>::infinity();
        ++out.n_empty;
        continue;
      }
      out.volume[i] = c.volume() * s3;
      out.phi[i] = sphere_volume(local[i].radius) / out.volume[i];
      bool ok = true;
      if (open_lo || open_hi) {
        c.vertices(v);  // relative to the centre
        for (std::size_t k = 0; ok && k < v.size(); k += 3) {
          const double vx = X[i][0] + v[k];
          double D = std::numeric_limits<double>::infinity();
          if (open_lo) D = std::min(D, std::max(0.0, vx - WL));
          if (open_hi) D = std::min(D, std::max(0.0, WH - vx));
          const double power_i = v[k] * v[k] + v[k + 1] * v[k + 1] + v[k + 2] * v[k + 2] - ri * ri;
          ok = D * D - 1.0 - power_i >= o.exact_margin;  // r_max = 1 in scaled units
        }
      }
      out.exact[i] = ok;
      out.n_inexact += !ok;
    } while (loop.inc());
  return out;
}

SurfaceColumns surface_columns(const Domain& d, double r_max, const VoronoiPackingOptions& o) {
  SurfaceColumns c;
  c.x0 = d.lo[0] + o.measure_x_lo * d.length(0);
  const double wx = (o.measure_x_hi - o.measure_x_lo) * d.length(0);
  c.y0 = d.lo[1];
  c.width = o.column_width * r_max;
  c.nx = std::max(1, static_cast<int>(std::ceil(wx / c.width - 1e-9)));
  c.ny = std::max(1, static_cast<int>(std::ceil(d.length(1) / c.width - 1e-9)));
  c.x1 = c.x0 + wx;
  return c;
}

std::vector<double> column_tops(std::span<const VoronoiParticle> p, const SurfaceColumns& c,
                                const Domain& d) {
  std::vector<double> tops(static_cast<std::size_t>(c.nx) * c.ny, kLowest);
  for (const auto& q : p) {
    const double x = wrap(q.x[0], d.lo[0], d.length(0), d.periodic[0]);
    if (x < c.x0 || x >= c.x1) continue;
    const double y = wrap(q.x[1], d.lo[1], d.length(1), d.periodic[1]);
    const int ix = std::clamp(static_cast<int>(std::floor((x - c.x0) / c.width)), 0, c.nx - 1);
    const int iy = std::clamp(static_cast<int>(std::floor((y - c.y0) / c.width)), 0, c.ny - 1);
    double& t = tops[static_cast<std::size_t>(iy) * c.nx + ix];
    t = std::max(t, q.x[2] + q.radius);
  }
  return tops;
}

double median_column_top(const std::vector<double>& tops) {
  std::vector<double> t;
  for (double v : tops)
    if (v > kLowest) t.push_back(v);
  if (t.empty()) return kNaN;
  const auto mid = t.begin() + (t.size() - 1) / 2;  // lower median: a sample value, no averaging
  std::nth_element(t.begin(), mid, t.end());
  return *mid;
}

VoronoiLayout voronoi_layout(const Domain& d, double r_max, double z_top, double h_surface,
                             const VoronoiPackingOptions& o) {
  VoronoiLayout l;
  l.floor_z = d.lo[2];
  l.bin_width = o.bin_width > 0 ? o.bin_width : 2.0 * r_max;
  l.n_bins = std::max(1, static_cast<int>(std::ceil((z_top - l.floor_z) / l.bin_width)));
  l.x0 = d.lo[0] + o.measure_x_lo * d.length(0);
  l.x1 = d.lo[0] + o.measure_x_hi * d.length(0);
  l.z0 = l.floor_z + o.floor_layer * r_max;
  l.z1 = h_surface - o.surface_layer * r_max;
  l.h_surface = h_surface;
  l.r_max = r_max;
  l.z_top = z_top;
  l.exclude_frozen = o.exclude_frozen;
  l.profile_in_measure_x = o.profile_in_measure_x;
  l.domain = d;
  l.quantum = std::max(d.length(0) * d.length(1) * (z_top - l.floor_z), 1e-300) / std::ldexp(1.0, 60);
  return l;
}

void accumulate_voronoi(std::span<const VoronoiParticle> p, const VoronoiCells& c, const VoronoiLayout& l,
                        VoronoiSums& s) {
  const int nb = l.n_bins;
  std::int64_t* bin = s.v.data();
  std::int64_t* region = bin + 3 * nb;
  std::int64_t* total = region + 3;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!c.inside[i]) continue;  // centre outside the container: no cell
    // Per-cell rounding to the fixed-point unit: the same double always gives the same integer.
    const std::int64_t qs = std::llround(sphere_volume(p[i].radius) / l.quantum);
    const std::int64_t qc = std::llround(c.volume[i] / l.quantum);
    const double x = wrap(p[i].x[0], l.domain.lo[0], l.domain.length(0), l.domain.periodic[0]), z = p[i].x[2];
    const bool in_x = x >= l.x0 && x < l.x1;
    if (in_x || !l.profile_in_measure_x) {
      const int k = std::clamp(static_cast<int>(std::floor((z - l.floor_z) / l.bin_width)), 0, nb - 1);
      bin[k] += qs;
      bin[nb + k] += qc;
      bin[2 * nb + k] += 1;
    }
    if (in_x && z >= l.z0 && z < l.z1 && !(l.exclude_frozen && p[i].frozen)) {
      region[0] += qs;
      region[1] += qc;
      region[2] += 1;
    }
    total[0] += qs;
    total[1] += qc;
    total[2] += 1;
  }
}

VoronoiProfile finish_voronoi(const VoronoiSums& s, const VoronoiLayout& l) {
  auto ratio = [](std::int64_t a, std::int64_t b) {
    return b > 0 ? static_cast<double>(static_cast<long double>(a) / static_cast<long double>(b)) : kNaN;
  };
  VoronoiProfile pr;
  pr.layout = l;
  const int nb = l.n_bins;
  for (int k = 0; k < nb; ++k) {
    const double a = l.floor_z + k * l.bin_width;
    pr.bins.push_back({a, a + l.bin_width, ratio(s.v[k], s.v[nb + k]), s.v[2 * nb + k]});
  }
  const std::int64_t* region = s.v.data() + 3 * nb;
  pr.phi0 = ratio(region[0], region[1]);
  pr.n_phi0 = region[2];
  pr.phi_all = ratio(region[3], region[4]);
  pr.n_cells = region[5];
  return pr;
}

VoronoiPacking voronoi_packing(std::span<const VoronoiParticle> p, const Domain& d,
                               const VoronoiPackingOptions& o) {
  VoronoiGeometry g;
  g.domain = d;
  g.x_lo = d.lo[0];
  g.x_hi = d.hi[0];
  for (const auto& q : p) g.r_max = std::max(g.r_max, q.radius);
  VoronoiPacking out;
  out.cells = compute_voronoi_cells(p, {}, g, o.voronoi);
  const double r_max = g.r_max > 0 ? g.r_max : 1.0;
  const SurfaceColumns cols = surface_columns(d, r_max, o);
  const double h = std::isnan(o.h_surface) ? median_column_top(column_tops(p, cols, d)) : o.h_surface;
  const VoronoiLayout l = voronoi_layout(d, r_max, out.cells.z_top, h, o);
  VoronoiSums s(l);
  accumulate_voronoi(p, out.cells, l, s);
  out.profile = finish_voronoi(s, l);
  return out;
}

}  // namespace sid
