#include "app/start_state.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "engine/generators.h"
#include "io/liggghts_dump.h"

namespace sid {

namespace {

void scan_radii(StartState& st) {
  st.r_max = 0, st.r_min = 1e300;
  for (double r : st.restart.radius) st.r_max = std::max(st.r_max, r), st.r_min = std::min(st.r_min, r);
  for (const auto& a : st.data.atoms) {
    st.r_max = std::max(st.r_max, 0.5 * a.diameter);
    st.r_min = std::min(st.r_min, 0.5 * a.diameter);
  }
}

}  // namespace

StartState read_checkpoint_start(const std::string& path, const std::vector<Species>& species,
                                 MPI_Comm comm) {
  StartState st;
  try {
    st.restart = read_checkpoint(path, comm, &st.meta);
  } catch (const CheckpointError& e) {
    throw ConfigError(e.what());
  }
  st.checkpoint = st.file = path;
  for (std::int32_t sp : st.restart.species)
    if (sp >= static_cast<std::int32_t>(species.size()))
      throw ConfigError(path + ": the bed has species " + std::to_string(sp + 1) + " but only " +
                        std::to_string(species.size()) + " [[species]]");
  scan_radii(st);
  return st;
}

StartState read_bed_file(const std::string& path, const std::vector<Species>& species, MPI_Comm comm) {
  StartState st;
  if (std::filesystem::path(path).extension() == ".h5") {
    return read_checkpoint_start(path, species, comm);
  } else {
    try {
      if (is_liggghts_dump(path)) {  // a user's existing bed as a LIGGGHTS dump
        std::vector<double> rho;
        for (const Species& sp : species) rho.push_back(sp.density);
        st.data = read_liggghts_dump_as_bed(path, rho);
      } else {
        st.data = read_liggghts_data(path);
      }
    } catch (const std::runtime_error& e) {
      throw ConfigError(e.what());  // bad input: exit code 2 like a bad config
    }
    st.has_data = true;
    st.file = path;
    if (st.data.atom_types > static_cast<int>(species.size()))
      throw ConfigError(path + ": the bed has " + std::to_string(st.data.atom_types) +
                        " atom types but only " + std::to_string(species.size()) +
                        " [[species]] are defined (type k is the k-th [[species]])");
  }
  scan_radii(st);
  return st;
}

StartState read_run_start(RunConfig& cfg, const std::string& resume_dir, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  StartState st;
  if (!resume_dir.empty()) {
    for (const std::string& c : list_checkpoints(resume_dir)) {
      try {
        st.restart = read_checkpoint(c, comm, &st.meta);
        st.checkpoint = c;
        break;
      } catch (const CheckpointError& e) {
        if (rank == 0) std::cerr << "sid: warning: skipping checkpoint " << e.what() << "\n";
      }
    }
    if (st.checkpoint.empty())
      throw ConfigError(resume_dir + ": no valid checkpoint in " +
                        (std::filesystem::path(resume_dir) / "checkpoints").string() +
                        " (stopped before its first one): start the run again with `sid run CONFIG -o " +
                        resume_dir + " --overwrite`");
    scan_radii(st);
  } else if (!cfg.checkpoint_initial.empty()) {
    st = read_checkpoint_start(cfg.checkpoint_initial, cfg.species, comm);
    st.restart.step = 0;  // a prepared bed starts a new run: its histories stay, its clock restarts
    st.restart.time = 0;
  } else if (!cfg.initial.empty()) {
    st = read_bed_file(cfg.initial, cfg.species, comm);
  } else {
    st.r_max = st.r_min = cfg.species[cfg.generate->species].radius;
  }
  adopt_bed_geometry(cfg, st);
  return st;
}

void adopt_bed_geometry(RunConfig& cfg, StartState& st) {
  BedGeometry& g = st.geometry;
  if (st.checkpoint.empty() && !st.has_data) return;
  g.source = st.file.empty() ? st.checkpoint : st.file;
  g.lo = st.checkpoint.empty() ? st.data.lo : st.restart.box_lo;
  g.hi = st.checkpoint.empty() ? st.data.hi : st.restart.box_hi;
  Domain& d = cfg.sim.domain;
  const char* keys[3] = {"length", "width", "height"};
  for (int a = 0; a < 3; ++a) {
    const double tol = 1e-9 * std::max(std::abs(g.hi[a] - g.lo[a]), 1e-300);
    if (!cfg.box_given[a]) {
      d.lo[a] = g.lo[a], d.hi[a] = g.hi[a];
      g.box_taken[a] = true;
    } else if (std::abs(d.lo[a] - g.lo[a]) > tol || std::abs(d.hi[a] - g.hi[a]) > tol) {
      std::ostringstream o;
      o.precision(6);
      o << keys[a] << " [" << d.lo[a] << ", " << d.hi[a] << "] m (the bed's [" << g.lo[a] << ", " << g.hi[a]
        << "] m)";
      g.differs.push_back(o.str());
    }
  }
  if (!st.checkpoint.empty()) {
    g.frozen = 0;
    for (std::uint8_t f : st.restart.flags) g.frozen += (f & kFrozen) ? 1 : 0;
    const std::optional<ChannelShape> shape = channel_shape_of_echo(st.meta.config_text);
    if (shape && !cfg.shape_given) {  // the bed's channel: its periodic axes and walls
      d.periodic = shape->periodic;
      cfg.sim.walls = shape->walls;
      g.shape_taken = true;
    }
  }
}

std::string describe_bed_geometry(const RunConfig& cfg, const BedGeometry& g) {
  const Domain& d = cfg.sim.domain;
  const double R = cfg.species.front().radius;
  std::ostringstream o;
  o.precision(4);
  o << d.length(0) << " x " << d.length(1) << " x " << d.length(2) << " m (" << std::llround(d.length(0) / R)
    << " R x " << std::llround(d.length(1) / R) << " R x " << std::llround(d.length(2) / R) << " R), box ";
  const bool all = g.box_taken[0] && g.box_taken[1] && g.box_taken[2];
  o << (all                                                  ? "from the bed"
        : g.box_taken[0] || g.box_taken[1] || g.box_taken[2] ? "partly from the config"
                                                             : "from the config");
  o << "; periodic";
  bool any = false;
  for (int a = 0; a < 3; ++a)
    if (d.periodic[a]) o << " " << char('x' + a), any = true;
  if (!any) o << " none";
  o << ", walls";
  for (const std::string& w : cfg.sim.walls) o << " " << w;
  if (cfg.sim.walls.empty()) o << " none";
  o << (g.shape_taken ? " (the bed's)" : " (the config's)");
  if (g.frozen >= 0) o << "; floor raft: " << g.frozen << " frozen grains (the bed's)";
  o << "; from " << g.source;
  return o.str();
}

void place_run_start(Simulation& sim, const DomainExchange& ex, const StartState& st, const RunConfig& cfg) {
  if (!st.checkpoint.empty()) {
    try {
      sim.restore(st.restart);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(st.checkpoint + ": " + e.what());
    }
    return;
  }
  if (st.has_data) {
    sim.store().reserve(st.data.atoms.size());
    for (const auto& a : st.data.atoms)
      if (ex.owns(a.x))  // every rank reads the file and keeps its own slab
        sim.add_particle(a.id, a.type - 1, 0.5 * a.diameter, a.density, a.x, a.v, a.w);
  } else {
    const std::int64_t placed = generate_particles(sim, *cfg.generate);
    if (placed < cfg.generate->count)
      throw ConfigError(cfg.path + ": [generate] count: could place only " + std::to_string(placed) + " of " +
                        std::to_string(cfg.generate->count) + " non-overlapping particles in the region");
  }
  // Generators run identically on every rank (and data files are read whole): keep this slab's part.
  ParticleStore& s = sim.store();
  std::vector<std::size_t> foreign;
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (!ex.owns(s.x[i])) foreign.push_back(i);
  s.remove_owned(foreign);
}

}  // namespace sid
