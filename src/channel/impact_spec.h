#pragma once
// The wave start of the authors' decks (PHYSICS.md 3.3, MEASUREMENTS.md 1): what an [impact] table sets.
// Lengths in metres; 0 means the decks' value scaled with the base radius R of the first [[species]].

namespace sid {

struct ImpactSpec {
  double v0 = 10.0;               // piston speed along +x (m/s)
  double density_ratio = 1.0;     // rho_i / rho: density of the piston strip's grains over their species'
  double strip_width = 0;         // piston strip: centre within this of the xlo face (m); 0 = 2 R (the decks)
  double raft_height = 0;         // frozen floor raft: centre within this of the floor (m); 0 = 1.6 R
  double landed_fraction = 0.01;  // done once the front is at the far end and the free grains' kinetic
                                  // energy is below this fraction of its peak (lofted grains landed)
  double max_time = 0;            // simulated-time limit (s); 0 = 3 L / v0 + 10 sqrt(2 H / g)
  bool keep_spins = true;         // the decks' `velocity all set 0 0 0` leaves the settling spins
  bool dilation = true;           // Voronoi packing per depth at the start and the end (%drho, z_SD, dz)
};

}  // namespace sid
