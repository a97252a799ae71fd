#include "io/config_schema.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "channel/prepare_spec.h"

namespace sid {

namespace {
// "loose 0.3, medium 0.25, compact 0.05": a preset-dependent default read from the recipes themselves, so
// the schema cannot drift from the code.
std::string per_preset(double FillRecipe::*field) {
  std::ostringstream o;
  const char* names[] = {"loose", "medium", "compact"};
  o << "from the preset (";
  for (int k = 0; k < 3; ++k) o << (k ? ", " : "") << names[k] << " " << preset_recipe(names[k]).*field;
  o << ")";
  return o.str();
}
}  // namespace

// The wave experiment's tables: [impact], its [sensors] and the decks' dump pair [post].
std::vector<SchemaEntry> experiment_schema() {
  return {
      {"impact", "v0", "float", "m/s", "10",
       "piston speed along +x: the strip's raft grains slide at v0 (the DSW driver)"},
      {"impact", "density_ratio", "float", "-", "1",
       "rho_i / rho: density of the piston strip's grains over their species'"},
      {"impact", "strip_width", "float", "m", "2 R",
       "piston strip: grains with centre within this of the xlo face, at every height"},
      {"impact", "raft_height", "float", "m", "1.6 R",
       "frozen floor raft: grains with centre within this of the floor"},
      {"impact", "landed_fraction", "float", "-", "0.01",
       "the run ends when the front is at the far end, the driver has left and the free kinetic energy is "
       "below this fraction of its peak"},
      {"impact", "max_time", "float", "s", "3 L / v0 + 10 sqrt(2 H / g)",
       "simulated-time limit of the impact run"},
      {"impact", "keep_spins", "bool", "-", "true",
       "keep the settling spins at the start, as the decks' velocity set does"},
      {"impact", "dilation", "bool", "-", "true",
       "measure the dilation: Voronoi packing per depth at the start and the end (%drho(z), z_SD, dz)"},
      {"sensors", "enabled", "bool", "-", "true",
       "measure the impact run with a sensor grid (docs/measurements.md)"},
      {"sensors", "series_x_R", "float array", "R", "[]",
       "columns (x / R from the piston wall) whose every depth row keeps a time series in sensors.h5 "
       "/series"},
      {"sensors", "series_every", "integer", "-", "1", "keep every n-th sample in the time series"},
      {"sensors", "pitch", "float", "m", "4 R",
       "sensor size: lateral columns and depth rows (the authors' 5 mm at R = 1.25 mm)"},
      {"sensors", "membership", "string", "-", "whole",
       "whole: a grain counts only if wholly inside a sensor (the authors'); centre: by its centre"},
      {"sensors", "every", "integer", "-", "from the physics",
       "steps between samples; automatic: 10 samples while the front crosses one sensor"},
      {"sensors", "peak_threshold", "float", "-", "100 at v0 >= 10 m/s, else 10",
       "the authors' peak detector: (peak - F0) / F0 above this"},
      {"sensors", "smoothing", "integer", "-", "5",
       "filtered wavefront detector: centred moving average over this many samples (odd)"},
      {"sensors", "prominence", "float", "-", "0.5",
       "filtered detector: the first smoothed maximum above this fraction of the largest"},
      {"sensors", "paper_interval", "float", "s", "pitch / (2 max(v0, c0))",
       "the authors' output interval for the paper's F_m rule (their 250 steps of 1e-6 s at 10 m/s)"},
      {"sensors", "cw_range_R", "float[2]", "R", "[6, 46]",
       "column centres (x - x_lo) / R of the c_w fit (the authors' bins 2..12)"},
      {"sensors", "cp_range_R", "float[2]", "R", "[78, 158]",
       "column centres of the c_p fit (the authors' bins 20..40)"},
      {"post", "every", "integer", "-", "the sensors' sampling interval",
       "steps between the decks' dump pair post/dump<N>.post + post_computes/dump_computes<N>.post "
       "(docs/measurements.md); an impact run also writes the start of the impact (the time origin)"},
      {"post", "frame", "string", "-", "sid",
       "sid: x length, y width; authors: the decks' axes (x width, y length), for their MATLAB"},
  };
}

const std::vector<SchemaEntry>& config_schema() {
  static const std::vector<SchemaEntry> s = [] {
    std::vector<SchemaEntry> all = {
        {"domain", "length", "float", "m", "from the bed file", "box extent along x (channel length)"},
        {"domain", "width", "float", "m", "from the bed file", "box extent along y (channel width)"},
        {"domain", "height", "float", "m", "from the bed file",
         "box extent along z; the top is a free surface"},
        {"domain", "origin", "float[3]", "m", "[0, 0, 0] or the data file's lower corner",
         "lower box corner"},
        {"domain", "periodic_y", "bool", "-", "true", "periodic width (y)"},
        {"domain", "periodic_x", "bool", "-", "false", "periodic length (x); needs no x walls"},
        {"domain", "periodic_z", "bool", "-", "false", "periodic height (z); needs no z walls"},
        {"domain", "walls", "string[]", "-", "[\"xlo\", \"xhi\", \"zlo\"]",
         "plane walls on box faces (xlo xhi ylo yhi zlo zhi), made of the wall species; a checkpointed bed "
         "brings its walls and periodic axes unless [domain] gives periodic_* or walls"},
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
        {"interaction", "rolling_friction", "float", "-", "0.8",
         "EPSD rolling friction mu_r (multiplies R*)"},
        {"interaction", "rolling_damping", "float", "-", "2.0",
         "EPSD rolling viscous damping eta_r (fraction of critical)"},
        {"interaction", "cohesion_energy_density", "float", "Pa", "1000", "SJKR cohesion energy density k_c"},
        {"interaction", "torsion", "bool", "-", "true",
         "resist twisting in particle pairs (torsionTorque on)"},
        {"interaction", "history", "string", "-", "contact",
         "lifetime of tangential and rolling springs: \"contact\" resets them when a pair (or grain and "
         "mover) "
         "separates; \"liggghts\" keeps them while listed as LIGGGHTS 3.8.0 does (use with "
         "movers_trigger_rebuild = true for exact comparisons)"},
        {"run", "timestep", "float", "s", "1e-6", "time step; > 2 % of the Hertz contact time is an error"},
        {"run", "steps", "integer", "-", "required (with [impact]: a limit, 0 = none)",
         "number of time steps"},
        {"run", "skin", "float", "m", "max radius / 2",
         "Verlet skin; lists are rebuilt after a move of skin/2"},
        {"run", "initial", "string", "-", "none ([generate] then)",
         "LIGGGHTS read_data file (atom_style granular), a text dump with id type x y z radius (density from "
         "[[species]]), or a sid checkpoint *.h5 (e.g. sid prepare's bed.h5: contact histories and frozen "
         "flags "
         "kept), relative to this file"},
        {"run", "final_dump", "string", "-", "final.dump", "LIGGGHTS-style text dump of the final state"},
        {"run", "dump_every", "integer", "steps", "0 (off)",
         "write a frame of trajectory.dump (LIGGGHTS text dump, OVITO-readable) every N steps"},
        {"run", "snapshot_every", "integer", "steps", "0 (off)",
         "write an H5MD 1.1 snapshot (parallel HDF5) + XDMF sidecar to snapshots/ every N steps, and at the "
         "end"},
        {"run", "max_start_overlap", "float", "-", "0.25",
         "deepest starting grain-grain overlap of a new run, over the smaller radius (above: an error naming "
         "the pair)"},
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
        {"run", "checkpoint_every", "integer", "steps", "0 (only on SIGTERM/SIGUSR1 and at the end)",
         "write a restart checkpoint (parallel HDF5, full state) to checkpoints/ every N steps"},
        {"run", "checkpoint_keep", "integer", "-", "2", "number of newest checkpoints kept"},
        {"prepare", "preset", "string", "-", "medium",
         "loose | medium | compact: the fill recipe (Voronoi phi0 ~ 55 / 59 / 62 % for the base material)"},
        {"prepare", "size_in_radii", "float[3]", "R", "[1600, 16, 160] (with from: the bed's box)",
         "channel length, width, bed height in radii of the first species (or give [domain] sizes in m); "
         "with "
         "from, a size that is not the bed's is refused (a new channel)"},
        {"prepare", "fractions", "float[]", "-", "[1, 0, ...]",
         "number fraction of each [[species]] in the fill (bi-/tri-disperse mixtures)"},
        {"prepare", "fill_friction", "float", "-", per_preset(&FillRecipe::friction),
         "sliding friction mu while filling"},
        {"prepare", "fill_rolling_friction", "float", "-", per_preset(&FillRecipe::rolling_friction),
         "rolling friction mu_r while filling"},
        {"prepare", "fill_restitution", "float", "-", per_preset(&FillRecipe::restitution),
         "restitution while filling (the authors' pours)"},
        {"prepare", "fill_rolling_damping", "float", "-", per_preset(&FillRecipe::rolling_damping),
         "rolling damping eta_r while filling"},
        {"prepare", "fill_speed_at_base_radius", "float", "m/s",
         per_preset(&FillRecipe::speed_at_base_radius),
         "insertion speed at R = 1.25 mm; scaled by R / 1.25 mm as the paper scales its fills"},
        {"prepare", "lattice_spacing", "float", "diameters", "1.1",
         "pitch of the jittered start lattice, in diameters of the largest grain"},
        {"prepare", "seed", "integer", "-", "1", "random seed of the start lattice jitter and species draw"},
        {"prepare", "zero_every", "integer", "steps", "0.025 s of simulated time",
         "settling: zero all velocities every N steps (the decks' velocity all set 0 0 0)"},
        {"prepare", "settle_max_speed", "float", "m/s", "0.02 sqrt(g R)",
         "settled when fewer than 2 % of the free grains move faster than this at the end of an interval"},
        {"prepare", "settle_mean_kinetic", "float", "J", "1e-4 m g R",
         "settled when the mean kinetic energy per particle stays below this"},
        {"prepare", "settle_unbalanced", "float", "-", "0.02",
         "settled when sum |F_net| / sum m g of the free grains is below this (static balance)"},
        {"prepare", "fill_unbalanced", "float", "-", "0.1",
         "the fill ends, landed and damped, when sum |F_net| / sum m g is below this (at rest before the "
         "final material locks the bed)"},
        {"prepare", "relax_unbalanced", "float", "-", "settle_unbalanced",
         "a resettle's relax (damped, at the fill friction) ends when sum |F_net| / sum m g is below this"},
        {"prepare", "settle_damping_time", "float", "s", "H / c0(H)",
         "once landed: viscous damping F -= gamma v with gamma = m / this (largest grain; 0 = off); unset: "
         "the bed height over the paper's sound speed at the floor (eq. 5)"},
        {"prepare", "max_steps", "integer", "steps", "400000", "limit per stage; reaching it is an error"},
        {"prepare", "floor_raft", "float", "m", "1.6 R",
         "grains with centres below floor + this are frozen: the rough floor of the piston runs"},
        {"prepare", "from", "string", "-", "none",
         "an existing bed (data file, dump or sid checkpoint): skip the fill, apply this material, resettle "
         "in the bed's channel (box; a checkpoint's walls, periodicity and floor raft): at rest at the bed's "
         "fill friction first (its recorded recipe, or preset / fill_* given here), then settled"},
        {"prepare", "shave", "bool", "-", "true (false with from)",
         "delete grains above the target height after the fill"},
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
    const std::vector<SchemaEntry> experiment = experiment_schema();
    all.insert(all.end(), experiment.begin(), experiment.end());
    return all;
  }();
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
  // Columns as wide as their longest entry plus two spaces, so long keys and units never run together.
  std::size_t wk = 0, wt = 0, wu = 0;
  for (const auto& e : config_schema()) {
    wk = std::max(wk, e.key.size());
    wt = std::max(wt, e.type.size());
    wu = std::max(wu, e.unit.size());
  }
  wk += 2, wt += 2, wu += 2;
  std::string last;
  for (const auto& e : config_schema()) {
    if (e.table != last) {
      const bool arr = e.table == "species" || e.table == "set";
      o << "\n" << (arr ? "[[" : "[") << e.table << (arr ? "]]" : "]") << "\n";
      last = e.table;
    }
    o << "  " << std::left << std::setw(static_cast<int>(wk)) << e.key << std::setw(static_cast<int>(wt))
      << e.type << std::setw(static_cast<int>(wu)) << e.unit << "default: " << e.fallback << "\n"
      << std::string(2 + wk, ' ') << e.meaning << "\n";
  }
  return o.str();
}

}  // namespace sid
