#include "channel/prepare_spec.h"

#include <stdexcept>

namespace sid {

// Packing is set by the friction during the fill (the classic control: frictionless spheres pour to ~64 %,
// very rough ones far looser). Every preset starts the column at 0.5 m/s (x R / 1.25 mm) with the decks' pour
// restitution (0.06) and no rolling damping; the final material is applied after the fill. The friction
// values were tuned on 64 R x 16 R x 48 R channels of the base material (docs/preparation.md has every run):
// with the fill coming to rest at its friction, phi0 is 0.625 at mu 0.05, 0.621 at 0.065, 0.617 at 0.08,
// 0.614 at 0.1, 0.593 at 0.25 and 0.551 at (0.3, mu_r 0.2); earlier tuning runs in docs/preparation.md.
FillRecipe preset_recipe(const std::string& preset) {
  FillRecipe r;
  r.restitution = 0.06;
  r.rolling_damping = 0.0;
  r.speed_at_base_radius = 0.5;
  if (preset == "compact") {
    r.friction = 0.07;  // 0.05 before the fill came to rest at its friction (issue 15): 0.625 then
    r.rolling_friction = 0.0;
    return r;
  }
  if (preset == "medium") {
    r.friction = 0.25;
    r.rolling_friction = 0.0;
    return r;
  }
  if (preset == "loose") {
    r.friction = 0.3;
    r.rolling_friction = 0.2;
    return r;
  }
  throw std::invalid_argument("unknown preset '" + preset + "' (loose, medium or compact)");
}

nlohmann::json recipe_json(const FillRecipe& r) {
  return {{"friction", r.friction},
          {"rolling_friction", r.rolling_friction},
          {"restitution", r.restitution},
          {"rolling_damping", r.rolling_damping},
          {"speed_at_base_radius", r.speed_at_base_radius}};
}

std::optional<FillRecipe> recipe_from_json(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("friction")) return std::nullopt;
  FillRecipe r;
  r.friction = j.at("friction").get<double>();
  r.rolling_friction = j.at("rolling_friction").get<double>();
  r.restitution = j.at("restitution").get<double>();
  r.rolling_damping = j.at("rolling_damping").get<double>();
  r.speed_at_base_radius = j.value("speed_at_base_radius", r.speed_at_base_radius);
  return r;
}

double preset_target_phi(const std::string& preset) {
  if (preset == "loose") return 0.55;
  if (preset == "medium") return 0.59;
  if (preset == "compact") return 0.62;
  throw std::invalid_argument("unknown preset '" + preset + "'");
}

}  // namespace sid
