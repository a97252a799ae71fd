#include "app/prepare_start.h"

#include <algorithm>
#include <cmath>

namespace sid {

std::vector<double> fill_fractions(const RunConfig& cfg) {
  std::vector<double> fractions = cfg.prepare->fractions;
  if (fractions.empty()) fractions.assign(cfg.species.size(), 0.0), fractions[0] = 1.0;
  return fractions;
}

void fill_radii(const RunConfig& cfg, double& r_min, double& r_max) {
  const std::vector<double> fractions = fill_fractions(cfg);
  r_max = 0, r_min = 1e300;
  for (std::size_t k = 0; k < cfg.species.size(); ++k)
    if (fractions[k] > 0) {
      r_max = std::max(r_max, cfg.species[k].radius);
      r_min = std::min(r_min, cfg.species[k].radius);
    }
}

std::int64_t place_prepare_start(Simulation& sim, const DomainExchange& ex, const RunConfig& cfg,
                                 const PreparePlan& plan, const FillLattice& lat, StartState& from,
                                 const StartState* resumed, const MaterialTable& final_mt) {
  const PrepareSpec& P = *cfg.prepare;
  auto keep = [&](const Vec3& x) { return ex.owns(x); };
  if (resumed) {
    sim.restore(resumed->restart);  // exactly where the stopped preparation was, with the stage's material
    return static_cast<std::int64_t>(resumed->restart.size());
  }
  if (P.from.empty())
    return place_fill_lattice(sim, cfg.sim.domain, lat, cfg.species, fill_fractions(cfg), plan.speed, P.seed,
                              keep);
  if (!from.checkpoint.empty()) {
    // The settled bed with its contact histories; the new material and density apply from here on.
    from.restart.step = 0;
    from.restart.time = 0;
    try {
      sim.restore(from.restart);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(P.from + ": " + e.what());
    }
    ParticleStore& s = sim.store();
    for (std::size_t i = 0; i < s.n_owned(); ++i) {
      const double r = s.radius[i];
      s.mass[i] = 4.0 / 3.0 * M_PI * r * r * r * cfg.species[s.species[i]].density;
    }
    sim.set_materials(final_mt);
    return static_cast<std::int64_t>(from.restart.size());
  }
  for (const auto& a : from.data.atoms)
    if (keep(a.x)) {
      const int sp = a.type - 1;  // a material swap takes the density of the new [[species]], not the file's
      sim.add_particle(a.id, sp, 0.5 * a.diameter, cfg.species[sp].density, a.x, a.v, a.w);
    }
  return static_cast<std::int64_t>(from.data.atoms.size());
}

}  // namespace sid
