#include "io/config_schema.h"

#include <iomanip>
#include <sstream>

namespace sid {

const std::vector<SchemaEntry>& config_schema() {
  static const std::vector<SchemaEntry> s = {
      {"domain", "length", "float", "m", "from the data file", "box extent along x (channel length)"},
      {"domain", "width", "float", "m", "from the data file", "box extent along y (channel width)"},
      {"domain", "height", "float", "m", "from the data file",
       "box extent along z; the top is a free surface"},
      {"domain", "origin", "float[3]", "m", "[0, 0, 0] or the data file's lower corner", "lower box corner"},
      {"domain", "periodic_y", "bool", "-", "true", "periodic width (y)"},
      {"domain", "periodic_x", "bool", "-", "false", "periodic length (x); needs no x walls"},
      {"domain", "periodic_z", "bool", "-", "false", "periodic height (z); needs no z walls"},
      {"domain", "walls", "string[]", "-", "[\"xlo\", \"xhi\", \"zlo\"]",
       "plane walls on box faces (xlo xhi ylo yhi zlo zhi), made of the wall species"},
      {"domain", "wall_species", "string", "-", "the first species", "material of the walls"},
      {"domain", "gravity", "float[3] or float", "m/s^2", "[0, 0, -1.625]",
       "gravitational acceleration vector; a single number g means [0, 0, -g]"},
      {"species", "name", "string", "-", "required",
       "species name; the k-th [[species]] is data-file type k"},
      {"species", "radius", "float", "m", "1.25e-3",
       "radius used by generators (data files carry their own)"},
      {"species", "density", "float", "kg/m^3", "2500",
       "grain density (generators; data files carry their own)"},
      {"species", "youngs_modulus", "float", "Pa", "5e6", "Young's modulus E"},
      {"species", "poisson_ratio", "float", "-", "0.2", "Poisson ratio nu, in (-1, 0.5)"},
      {"interaction", "restitution", "float", "-", "0.55", "coefficient of restitution e, in (0.05, 1]"},
      {"interaction", "friction", "float", "-", "1.0", "Coulomb friction coefficient mu"},
      {"interaction", "rolling_friction", "float", "-", "0.8", "EPSD rolling friction mu_r (multiplies R*)"},
      {"interaction", "rolling_damping", "float", "-", "2.0",
       "EPSD rolling viscous damping eta_r (fraction of critical)"},
      {"interaction", "cohesion_energy_density", "float", "Pa", "1000", "SJKR cohesion energy density k_c"},
      {"interaction", "torsion", "bool", "-", "true", "resist twisting in particle pairs (torsionTorque on)"},
      {"run", "timestep", "float", "s", "1e-6", "time step; > 2 % of the Hertz contact time is an error"},
      {"run", "steps", "integer", "-", "required", "number of time steps"},
      {"run", "skin", "float", "m", "max radius / 2",
       "Verlet skin; lists are rebuilt after a move of skin/2"},
      {"run", "initial", "string", "-", "none ([generate] then)",
       "LIGGGHTS read_data file (atom_style granular) or a text dump with id type x y z radius (density from "
       "[[species]]), relative to this file"},
      {"run", "final_dump", "string", "-", "final.dump", "LIGGGHTS-style text dump of the final state"},
      {"run", "dump_every", "integer", "steps", "0 (off)",
       "write a frame of trajectory.dump (LIGGGHTS text dump, OVITO-readable) every N steps"},
      {"run", "snapshot_every", "integer", "steps", "0 (off)",
       "write an H5MD 1.1 snapshot (parallel HDF5) + XDMF sidecar to snapshots/ every N steps, and at the "
       "end"},
      {"run", "impact_speed", "float", "m/s", "max(max |v| after [[set]], sqrt(2 g height))",
       "speed at which the time-step check evaluates the Hertz contact time"},
      {"run", "lost_particles", "string", "-", "error",
       "a particle leaving the box: \"error\" stops the run naming it, \"delete\" removes and counts it"},
      {"run", "movers_trigger_rebuild", "bool", "-", "false",
       "rebuild neighbor lists when a frozen mover moved skin/2, as LIGGGHTS does (for exact comparisons)"},
      {"run", "rebalance_every", "integer", "rebuilds", "50",
       "multi-rank runs: move the slab faces to the measured load every N neighbor rebuilds (0 = never)"},
      {"run", "rebalance_imbalance", "float", "-", "1.2",
       "multi-rank runs: also rebalance when max/mean slab load exceeds this (times the last balanced "
       "value)"},
      {"run", "thermo_every", "integer", "steps", "steps / 100", "interval of thermo.csv rows"},
      {"run", "progress_seconds", "float", "s", "5", "wall-clock interval of progress lines"},
      {"generate", "pattern", "string", "-", "random",
       "random (non-overlapping), cubic (lattice), chain (along x)"},
      {"generate", "species", "string", "-", "the first species", "species of the generated particles"},
      {"generate", "count", "integer", "-", "required for random and chain",
       "number of particles (cubic: 0 = fill)"},
      {"generate", "region", "float[6]", "m", "the whole box",
       "xlo xhi ylo yhi zlo zhi of the generated bed"},
      {"generate", "spacing", "float", "m", "one diameter", "cubic/chain centre distance"},
      {"generate", "seed", "integer", "-", "1", "random seed"},
      {"generate", "velocity", "float[3]", "m/s", "[0, 0, 0]", "initial velocity"},
      {"set", "ids", "integer[]", "-", "all", "select these global ids"},
      {"set", "region", "float[6]", "m", "all", "select centres inside xlo xhi ylo yhi zlo zhi"},
      {"set", "velocity", "float[3]", "m/s", "unchanged", "set the velocity of the selection"},
      {"set", "omega", "float[3]", "rad/s", "unchanged", "set the angular velocity of the selection"},
      {"set", "frozen", "bool", "-", "unchanged",
       "freeze (LIGGGHTS fix freeze: force and torque zeroed, still moving at its velocity)"},
  };
  return s;
}

const SchemaEntry* find_schema(const std::string& table, const std::string& key) {
  for (const auto& e : config_schema())
    if (e.table == table && e.key == key) return &e;
  return nullptr;
}

std::string schema_text() {
  std::ostringstream o;
  o << "sid configuration keys (TOML, SI units). [[species]] and [[set]] are arrays of tables.\n";
  std::string last;
  for (const auto& e : config_schema()) {
    if (e.table != last) {
      const bool arr = e.table == "species" || e.table == "set";
      o << "\n" << (arr ? "[[" : "[") << e.table << (arr ? "]]" : "]") << "\n";
      last = e.table;
    }
    o << "  " << std::left << std::setw(24) << e.key << std::setw(18) << e.type << std::setw(8) << e.unit
      << "default: " << e.fallback << "\n"
      << std::string(26, ' ') << e.meaning << "\n";
  }
  return o.str();
}

}  // namespace sid
