#include "app/packing_command.h"

#include <mpi.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "decomposition/slab_decomposition.h"
#include "decomposition/voronoi_parallel.h"
#include "io/checkpoint.h"
#include "io/liggghts_data.h"

namespace sid {

namespace {

using Json = nlohmann::ordered_json;

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trips: rank-count comparisons are bitwise
  return buf;
}

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

struct IdPhi {
  std::int64_t id;
  double phi;
};

// (id, phi) of every particle on rank 0, sorted by id.
std::vector<IdPhi> gather_phi(const std::vector<VoronoiParticle>& p, const std::vector<double>& phi, int size,
                              MPI_Comm comm) {
  std::vector<IdPhi> mine(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) mine[i] = {p[i].id, phi[i]};
  const int bytes = static_cast<int>(mine.size() * sizeof(IdPhi));
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; ++r) displs[r] = total, total += counts[r];
  std::vector<IdPhi> all(total / sizeof(IdPhi));
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0, comm);
  std::sort(all.begin(), all.end(), [](const IdPhi& a, const IdPhi& b) { return a.id < b.id; });
  return all;
}

// Counts the frames of a text dump: the command reads one bed, and which frame is meant must not be a guess.
int dump_frames(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind("ITEM: TIMESTEP", 0) == 0 ? 1 : 0;
  return n;
}

bool is_hdf5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  return in && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

// The bed to tessellate: a LIGGGHTS data file, a one-frame text dump, or a sid checkpoint (bed.h5 of sid
// prepare, a run's checkpoint), whose frozen grains come back in `frozen`.
DataFile read_packing_input(const std::string& path, MPI_Comm comm, std::set<std::int64_t>& frozen) {
  if (is_hdf5(path)) {
    RestartState st;
    try {
      st = read_checkpoint(path, comm);
    } catch (const CheckpointError& e) {
      throw std::runtime_error(std::string(e.what()) +
                               " (sid packing reads sid checkpoints, data files, dumps)");
    }
    DataFile d;
    d.lo = st.box_lo, d.hi = st.box_hi;
    for (std::size_t i = 0; i < st.size(); ++i) {
      DataAtom a;
      a.id = st.id[i], a.x = st.x[i], a.diameter = 2.0 * st.radius[i];
      d.atoms.push_back(a);
      if (st.flags[i] & kFrozen) frozen.insert(st.id[i]);
    }
    return d;
  }
  if (is_liggghts_dump(path)) {
    if (const int n = dump_frames(path); n > 1)
      throw std::runtime_error(path + " holds " + std::to_string(n) +
                               " frames; sid packing measures one bed: give a one-frame dump (e.g. the run's "
                               "final.dump) or a checkpoint");
    return read_liggghts_dump_as_bed(path, std::vector<double>(64, 2500.0));
  }
  return read_liggghts_data(path);
}

}  // namespace

CLI::App* add_packing_subcommand(CLI::App& app, PackingCommandOptions& opt) {
  CLI::App* cmd = app.add_subcommand(
      "packing",
      "Voronoi (radical, Voro++) packing fraction of a bed: phi(z) profile, per-particle phi, phi0");
  cmd->add_option("file", opt.file, "LIGGGHTS data file or text dump")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--periodic-y,!--no-periodic-y", opt.periodic_y, "y (width) periodic (default on)");
  cmd->add_flag("--periodic-x", opt.periodic_x, "x periodic instead of end walls");
  cmd->add_option("--bin", opt.bin, "profile bin width in m (default 2 R_max)")
      ->check(
          CLI::Validator([](std::string& v) { return std::stod(v) > 0 ? "" : "must be > 0 (m)"; }, "> 0"));
  cmd->add_option("--out", opt.out, "write PREFIX_profile.csv and PREFIX_particles.csv");
  cmd->add_flag("--json", opt.json, "print a JSON summary (with the profile) instead of text");
  cmd->add_option("--frozen-below", opt.frozen_below, "centres below this z (m) are frozen floor particles");
  cmd->add_flag("--exclude-frozen", opt.exclude_frozen, "leave frozen particles out of phi0");
  cmd->add_option("--floor-layer", opt.floor_layer, "phi0 excludes centres below floor + this (R_max)")
      ->capture_default_str();
  cmd->add_option("--surface-layer", opt.surface_layer, "phi0 excludes centres above surface - this (R_max)")
      ->capture_default_str();
  return cmd;
}

int packing_command(const PackingCommandOptions& opt) {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const bool root = rank == 0;

  // Every rank reads the file and keeps its slab: errors here are the same on every rank.
  DataFile data;
  std::set<std::int64_t> frozen_from_file;  // a checkpoint's frozen grains (the floor raft)
  Domain d;
  std::vector<VoronoiParticle> mine;
  double x_lo = 0, x_hi = 0;
  try {
    data = read_packing_input(opt.file, comm, frozen_from_file);
    if (data.atoms.empty()) throw std::runtime_error(opt.file + ": no atoms");
    d.lo = data.lo;
    d.hi = data.hi;
    d.periodic = {opt.periodic_x, opt.periodic_y, false};
    double r_max = 0;
    for (const auto& a : data.atoms) r_max = std::max(r_max, 0.5 * a.diameter);
    SlabGeometry geo{d.lo[0], d.hi[0], 2.0 * r_max, 0.0, opt.periodic_x};
    const SlabDecomposition slabs = [&] {
      try {
        return SlabDecomposition::uniform(geo, size);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error("cannot cut x into " + std::to_string(size) +
                                 " slabs of whole 2 R_max columns (" + e.what() + ")");
      }
    }();
    x_lo = size > 1 ? slabs.lo(rank) : d.lo[0];
    x_hi = size > 1 ? slabs.hi(rank) : d.hi[0];
    for (const auto& a : data.atoms)
      if (size == 1 || slabs.owner(a.x[0]) == rank)
        mine.push_back(
            {a.id, a.x, 0.5 * a.diameter,
             std::isnan(opt.frozen_below) ? frozen_from_file.count(a.id) > 0 : a.x[2] < opt.frozen_below});
  } catch (const std::exception& e) {  // bad file or too many ranks for the box
    if (root) std::cerr << "sid packing: " << e.what() << "\n";
    return 2;
  }

  VoronoiPackingOptions o;
  o.bin_width = opt.bin;
  o.floor_layer = opt.floor_layer;
  o.surface_layer = opt.surface_layer;
  o.exclude_frozen = opt.exclude_frozen;
  ParallelVoronoi res;
  MPI_Barrier(comm);
  const double t0 = MPI_Wtime();
  try {
    res = parallel_voronoi_packing(mine, x_lo, x_hi, d, comm, o);
  } catch (const std::exception& e) {  // thrown on every rank alike
    if (root) std::cerr << "sid packing: " << e.what() << "\n";
    return 1;
  }
  double seconds = MPI_Wtime() - t0;
  MPI_Allreduce(MPI_IN_PLACE, &seconds, 1, MPI_DOUBLE, MPI_MAX, comm);
  const std::vector<IdPhi> all =
      opt.out.empty() ? std::vector<IdPhi>{} : gather_phi(mine, res.phi, size, comm);
  if (!root) return 0;

  const VoronoiProfile& pr = res.profile;
  const VoronoiLayout& l = pr.layout;
  // No cells between the floor and surface layers (a bed thinner than both, a few grains): say why, no nan.
  if (pr.n_phi0 == 0 || !std::isfinite(pr.phi0)) {
    std::cerr << "sid packing: " << opt.file << ": no grains between floor + " << opt.floor_layer
              << " R_max and surface - " << opt.surface_layer << " R_max (floor " << l.floor_z
              << " m, surface "
              << (std::isfinite(l.h_surface) ? std::to_string(l.h_surface) + " m" : std::string("undefined"))
              << ", R_max " << l.r_max << " m, " << data.atoms.size()
              << " grains): phi0 is undefined; lower --floor-layer / --surface-layer, or give a deeper bed\n";
    return 2;
  }
  const double R = l.r_max, n = static_cast<double>(data.atoms.size());
  if (!opt.out.empty()) {
    std::ofstream pf(opt.out + "_profile.csv"), qf(opt.out + "_particles.csv");
    if (!pf || !qf) {
      std::cerr << "sid packing: cannot write " << opt.out << "_profile.csv / _particles.csv\n";
      return 1;
    }
    pf << "z_lo_m,z_hi_m,z_mid_over_R,phi,count\n";
    for (const auto& b : pr.bins)
      pf << g17(b.z_lo) << "," << g17(b.z_hi) << "," << g17((0.5 * (b.z_lo + b.z_hi) - l.floor_z) / R) << ","
         << g17(b.phi) << "," << b.count << "\n";
    qf << "id,phi\n";
    for (const auto& q : all) qf << q.id << "," << g17(q.phi) << "\n";
  }
  if (opt.json) {
    Json j;
    j["file"] = opt.file;
    j["particles"] = data.atoms.size();
    j["ranks"] = size;
    j["r_max_m"] = R;
    j["phi0"] = number(pr.phi0);
    j["phi0_cells"] = pr.n_phi0;
    j["phi_all"] = number(pr.phi_all);
    j["measurement_region_m"] = {{"x", {l.x0, l.x1}}, {"z", {l.z0, l.z1}}};
    j["surface_height_m"] = number(l.h_surface);
    j["lid_m"] = l.z_top;
    j["bin_width_m"] = l.bin_width;
    j["ghost_width_m"] = res.ghost_width;
    j["attempts"] = res.attempts;
    j["empty_cells"] = res.empty_cells;
    j["seconds"] = seconds;
    j["cells_per_second"] = n / seconds;
    Json bins = Json::array();
    for (const auto& b : pr.bins)
      bins.push_back({{"z_lo_m", b.z_lo}, {"phi", number(b.phi)}, {"count", b.count}});
    j["profile"] = bins;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "sid packing: " << opt.file << ", " << data.atoms.size() << " particles, " << size
            << (size == 1 ? " rank\n" : " ranks\n");
  std::cout << "phi0 = " << g17(pr.phi0) << "  (" << pr.n_phi0 << " cells)\n";
  std::cout << "measurement region: x [" << l.x0 << ", " << l.x1 << ") m, z [" << l.z0 << ", " << l.z1
            << ") m (floor + " << opt.floor_layer << " R_max to surface - " << opt.surface_layer
            << " R_max; surface " << l.h_surface << " m = median column top)\n";
  std::cout << "phi over all cells = " << g17(pr.phi_all) << ", lid " << l.z_top << " m, ghost width "
            << res.ghost_width / R << " R_max, " << res.attempts << " attempt(s), " << seconds << " s ("
            << n / seconds << " cells/s)\n";
  if (res.empty_cells > 0) std::cout << res.empty_cells << " cells empty in the power diagram\n";
  if (!opt.out.empty()) std::cout << "wrote " << opt.out << "_profile.csv, " << opt.out << "_particles.csv\n";
  return 0;
}

}  // namespace sid
