#pragma once
// The decomposition of a command's channel: one slab per rank along x over MPI, or the serial exchange on
// one rank, so the commands never branch on the rank count. Shared by `sid run` and `sid prepare`.
#include <memory>
#include <sstream>
#include <string>

#include "decomposition/mpi_slab_exchange.h"
#include "io/config.h"

namespace sid {

// Slabs one interaction range (pair cutoff + skin) wide per column, rebalanced as [run] says; a domain too
// short for the rank count is a ConfigError naming the maximum.
inline std::unique_ptr<DomainExchange> make_exchange(MPI_Comm comm, const RunConfig& cfg, const Domain& d,
                                                     double r_max) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  // A periodic axis holds a grain and its image apart only when it is two interaction ranges long.
  const double range = 2.0 * r_max + cfg.sim.skin;
  const char* key[3] = {"length", "width", "height"};
  for (int a = 0; a < 3; ++a)
    if (d.periodic[a] && d.length(a) < 2.0 * range) {
      std::ostringstream m;
      m << "[domain] " << key[a] << " = " << d.length(a)
        << " m is too short for a periodic axis: it must be at "
        << "least twice the pair cutoff + skin, 2 x (2 x " << r_max << " m largest radius + " << cfg.sim.skin
        << " m [run] skin) = " << 2.0 * range << " m; make it longer, or lower [run] skin or the largest "
        << "[[species]] radius";
      throw ConfigError(m.str());
    }
  if (ranks == 1) return std::make_unique<SerialExchange>(d);
  // rebalance_every = 0 switches both triggers off.
  const RebalancePolicy policy = cfg.rebalance_every > 0
                                     ? RebalancePolicy{cfg.rebalance_every, cfg.rebalance_imbalance}
                                     : RebalancePolicy{0, 0.0};
  try {
    // With a sensor grid the slab columns are its columns: a sensor is whole on one rank.
    const double columns = cfg.sensors ? sensor_pitch(*cfg.sensors, cfg.species.front().radius) : 0.0;
    return MpiSlabExchange::channel(comm, d, 2.0 * r_max + cfg.sim.skin,
                                    static_cast<int>(cfg.sim.walls.size()), policy, columns);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("cannot split the domain over ") + std::to_string(ranks) +
                      " ranks: " + e.what());
  }
}

}  // namespace sid
