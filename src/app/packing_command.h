#pragma once
// `sid packing FILE`: Voronoi (radical, Voro++) packing fraction of a bed read from a LIGGGHTS data file or
// text dump: phi(z) profile, per-particle phi and the bulk phi0 (docs/voronoi.md). Runs under mpirun: x is
// cut into uniform slabs, one per rank.
#include <limits>
#include <string>

namespace CLI {
class App;
}

namespace sid {

struct PackingCommandOptions {
  std::string file;
  bool periodic_y = true;
  bool periodic_x = false;
  double bin = 0;   // m; 0: 2 R_max
  std::string out;  // PREFIX for PREFIX_profile.csv and PREFIX_particles.csv
  bool json = false;
  double frozen_below = std::numeric_limits<double>::quiet_NaN();  // m: centres below are frozen
  bool exclude_frozen = false;
  double floor_layer = 4.0, surface_layer = 4.0;  // R_max
};

// Registers the subcommand on app; opt receives the parsed options.
CLI::App* add_packing_subcommand(CLI::App& app, PackingCommandOptions& opt);

// Collective over MPI_COMM_WORLD; rank 0 prints and writes. Returns the exit code (0 ok, 1 failed, 2 bad
// input).
int packing_command(const PackingCommandOptions& opt);

}  // namespace sid
