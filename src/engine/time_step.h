#pragma once
// The time-step bound of a run: the shortest Hertz contact time over its species pairs and walls, from the
// theory module's exact Hertz contact time (theory/contact_time.h). io/config's check_timestep reports it.
#include "core/material_table.h"

namespace sid {

// Smallest exact Hertz contact time over species pairs and same-material walls of `wall_species` at
// approach speed `speed` [s]; r_min > 0 replaces the species radii (the smallest grain of a bed).
double min_hertz_contact_time(const MaterialTable& mt, double r_min, int wall_species, double speed);

}  // namespace sid
