#include "io/liggghts_impact_deck.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "channel/impact_stage.h"
#include "sensors/sensor_reducer.h"

namespace sid {

LiggghtsImpactDeck liggghts_impact_deck(const RunConfig& cfg, const Simulation& sim) {
  if (!cfg.impact) throw std::invalid_argument("liggghts_impact_deck: the config has no [impact] table");
  const ImpactSpec& spec = *cfg.impact;
  const SimulationSettings& st = cfg.sim;
  const double r = cfg.species.front().radius;
  LiggghtsImpactDeck deck;
  deck.v0 = spec.v0;
  // The same rules as start_impact: strip and raft default to 2 R and 1.6 R of the base grain.
  deck.strip_x = st.domain.lo[0] + (spec.strip_width > 0 ? spec.strip_width : 2.0 * r);
  deck.raft_z = st.domain.lo[2] + (spec.raft_height > 0 ? spec.raft_height : 1.6 * r);
  if (spec.density_ratio != 1.0)
    for (const Species& sp : cfg.species) deck.strip_density.push_back(spec.density_ratio * sp.density);
  deck.keep_spins = spec.keep_spins;
  deck.start_step = sim.counters().step;
  // sid's sampling interval: [sensors] every, else the sensor pitch crossed 10 times at the wave speed.
  const SensorSettings sensors = cfg.sensors.value_or(SensorSettings{});
  deck.dump_every =
      sensors.every > 0
          ? sensors.every
          : sensor_sampling_steps(sensor_pitch(sensors, r), impact_wave_speed(spec, cfg.species, st), st.dt);
  // sid checks its end every impact_check_steps from the start step + 1 and ends at the first check whose
  // time since then (step x dt, the same arithmetic) reaches the time limit. The physics end (front arrived,
  // grains landed) can come earlier: then pass -var end_step.
  const std::uint64_t block = impact_check_steps(st.dt), begin = deck.start_step + 1;
  const double limit = impact_time_limit(spec, st), t0 = static_cast<double>(begin) * st.dt;
  deck.end_step = begin;
  do {
    deck.end_step += block;
  } while (static_cast<double>(deck.end_step) * st.dt - t0 < limit);
  if (cfg.steps > 0 && cfg.steps < deck.end_step) deck.end_step = cfg.steps;
  return deck;
}

std::string liggghts_impact_commands(const LiggghtsImpactDeck& deck) {
  std::ostringstream o;
  o.precision(17);
  o << "\n# ---- the impact (sid [impact], the authors' in.shock sequence; PHYSICS.md 3.3) ----\n"
    << "reset_timestep " << deck.start_step << "\n"
    << "compute deltas all pair/gran/local id delta\ncompute stressed all stress/atom\n"
    << "thermo_style custom step atoms ke cpu\nthermo_modify lost ignore norm no\nthermo 1000\n"
    << "velocity all set 0 0 0 units box\n"
    << (deck.keep_spins ? "" : "# spins zeroed: read_data bed_spins_zeroed.data above\n")
    << "run 1\n"
    // Groups are evaluated after the step, as sid does; `group frozen region` adds to the set-up's group.
    << "region sid_raft block INF INF INF INF INF " << deck.raft_z << " units box\n"
    << "group frozen region sid_raft\n"
    << (deck.frozen_group_exists ? "" : "fix freezer frozen freeze\n")
    << "velocity frozen set 0 0 0 units box\n"
    << "region sid_strip block INF " << deck.strip_x << " INF INF INF INF units box\n"
    << "group pistons region sid_strip\n"
    << "velocity pistons set " << deck.v0 << " 0 0 units box\n";
  for (std::size_t t = 0; t < deck.strip_density.size(); ++t)
    o << "group sid_type" << t + 1 << " type " << t + 1 << "\ngroup sid_strip" << t + 1
      << " intersect pistons sid_type" << t + 1 << "\nset group sid_strip" << t + 1 << " density "
      << deck.strip_density[t] << "\n";
  // The decks' dump pair (MEASUREMENTS.md 7), defined after the start: the first frame is the start state
  // (the time origin, `first yes`), then one at every step sid's sensors sample (multiples of dump_every).
  o << "dump dmp all custom " << deck.dump_every << " post/dump*.post id type x y z vx vy vz radius fx fy fz "
    << "mass c_stressed[1] c_stressed[2] c_stressed[3] c_stressed[4] c_stressed[5] c_stressed[6]\n"
    << "dump_modify dmp sort id\n"
    << "dump dmp_local all local " << deck.dump_every
    << " post_computes/dump_computes*.post c_deltas[1] c_deltas[2] c_deltas[4]\n"
    << "dump_modify dmp first yes\ndump_modify dmp_local first yes\n"
    << "variable end_step index " << deck.end_step << "\nrun ${end_step} upto\n";
  return o.str();
}

}  // namespace sid
