#pragma once
// `sid run` configuration: a strict TOML file (toml++). Every key is declared in config_schema.cpp;
// an unknown key, a wrong type, a missing value or a non-physical value is a ConfigError naming the file,
// line and key.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "channel/impact_spec.h"
#include "channel/prepare_spec.h"
#include "core/species.h"
#include "engine/generators.h"
#include "engine/simulation.h"
#include "io/post_dump.h"
#include "sensors/sensor_settings.h"

namespace sid {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A LIGGGHTS-like `velocity set` / `fix freeze` applied to a group of particles before the run.
struct SetOp {
  std::optional<std::vector<std::int64_t>> ids;
  std::optional<std::array<double, 6>> region;  // centre inside [xlo,xhi]x[ylo,yhi]x[zlo,zhi]
  std::optional<Vec3> velocity, omega;
  std::optional<bool> frozen;
};

struct RunConfig {
  std::string path;        // the config file
  SimulationSettings sim;  // domain (box filled from the data file if not given), walls, g, dt, skin
  bool box_given[3] = {false, false, false};
  bool shape_given = false;  // [domain] gives a periodic_* or walls key (else a bed's own apply)
  std::vector<Species> species;
  InteractionParams interaction;
  std::uint64_t steps = 0;
  std::string initial;  // resolved data-file path; empty when [generate] is used
  std::optional<GeneratorSpec> generate;
  std::optional<PrepareSpec> prepare;  // `sid prepare`: build the bed instead of reading or generating it
  std::optional<ImpactSpec> impact;    // the wave experiment on the bed of [run] initial
  std::optional<SensorSettings>
      sensors;                         // its sensor grid (on with [impact] unless [sensors] enabled = false)
  std::string checkpoint_initial;      // [run] initial names a sid checkpoint (.h5): full state, histories
  std::uint64_t checkpoint_every = 0;  // steps between checkpoints (0 = only on a signal and at the end)
  int checkpoint_keep = 2;             // checkpoints kept in checkpoints/
  std::optional<PostSettings> post;    // the decks' dump pair ([post]; off without the table)
  std::vector<SetOp> sets;
  std::string final_dump = "final.dump";
  double impact_speed = 0;           // 0 = automatic
  bool species_defaulted = false;    // no [[species]] table: the paper's base material
  double max_start_overlap = 0.25;   // deepest starting overlap / smaller radius a new run accepts
  std::uint64_t thermo_every = 0;    // 0 = steps / 100
  std::uint64_t dump_every = 0;      // 0 = no trajectory
  std::uint64_t snapshot_every = 0;  // 0 = no H5MD snapshots
  int rebalance_every = 50;          // rebuilds between load-balance checks (0 = never)
  double rebalance_imbalance = 1.2;
  double progress_seconds = 5.0;
  std::string wall_species;  // name; empty = first species
  bool skin_given = false;
  int timestep_line = 0;
  bool timestep_given = false;
};

// Parses and validates; physical checks that need the particles (time step) are in check_timestep.
RunConfig load_config(const std::string& path);
// Errors if dt > 2 % of the smallest Hertz contact time at `speed` (engine/time_step.h), naming the config
// file and line; returns a warning text above 1 %.
std::string check_timestep(const RunConfig& c, const MaterialTable& mt, double r_min, double speed);
// TOML text of the effective configuration (defaults filled in).
std::string config_echo(const RunConfig& c);

// The channel shape a bed was made in, from its checkpoint's config echo: periodic axes and walls (empty
// when the text holds no [domain] table).
struct ChannelShape {
  std::array<bool, 3> periodic = {false, true, false};
  std::vector<std::string> walls;
};
std::optional<ChannelShape> channel_shape_of_echo(const std::string& config_text);

}  // namespace sid
