#pragma once
// What `sid prepare` builds: a channel filled by fast deposition, settled, shaved and measured.
// See docs/preparation.md for the method and how the presets reach their packing fractions.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sid {

// Deposition material and speed of one preset (the rest of the material is the final one).
struct FillRecipe {
  double friction = 1.0;              // mu while filling
  double rolling_friction = 0.8;      // mu_r while filling
  double restitution = 0.06;          // e while filling (the authors' pour decks)
  double rolling_damping = 0.0;       // eta_r while filling (the authors' pour decks)
  double speed_at_base_radius = 0.5;  // m/s start speed of the column at R = 1.25 mm, scaled by R / 1.25 mm
};

// A recipe as a bed records it (bed.h5 meta, summary.json) and reads it back (nullopt: none recorded).
nlohmann::json recipe_json(const FillRecipe& r);
std::optional<FillRecipe> recipe_from_json(const nlohmann::json& j);

// Preset recipes: "loose", "medium", "compact"; throws std::invalid_argument for another name.
FillRecipe preset_recipe(const std::string& preset);
// Target Voronoi phi0 of a preset (monodisperse base material).
double preset_target_phi(const std::string& preset);

struct PrepareSpec {
  std::string preset = "medium";
  FillRecipe fill;
  bool fill_given = false;  // preset or a fill_* material key given (a resettle otherwise takes the bed's)
  std::vector<double> fractions;  // number fraction per species (normalised); empty = first species only
  double lattice_spacing = 1.1;   // start lattice pitch in diameters of the largest grain
  std::uint64_t seed = 1;
  // Settling: velocities are zeroed every zero_every steps (the decks' `velocity all set 0 0 0`); the bed is
  // settled when, just before a zeroing, max |v| < settle_max_speed and the mean kinetic energy per particle
  // < settle_mean_kinetic. 0 = automatic (docs/preparation.md).
  std::uint64_t zero_every = 0;
  double settle_max_speed = 0;
  double settle_mean_kinetic = 0;
  double settle_unbalanced = 0;     // sum |F_net| / sum m g of the free grains (static balance); 0 = 0.02
  double fill_unbalanced = 0;       // the fill ends in this static balance (sum |F_net| / sum m g); 0 = 0.1
  double relax_unbalanced = 0;      // a resettle's relax ends in this balance; 0 = the settle's
  double settle_damping_time = -1;  // m / gamma of the rest stages' viscous damping (s); -1 = H / c0, 0 = off
  std::uint64_t max_steps = 400000;  // fill + settle, per stage; reaching it is an error
  double floor_raft = 0;             // frozen floor layer thickness above the floor (m); 0 = 1.6 R
  std::string from;                  // an existing bed: skip the fill, swap the material and resettle
  bool shave = true;                 // delete grains above the target height after the fill
};

}  // namespace sid
