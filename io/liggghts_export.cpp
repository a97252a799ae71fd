#include "io/liggghts_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/liggghts_data.h"
#include "io/liggghts_impact_deck.h"

namespace sid {

void export_liggghts(const std::string& dir, const RunConfig& cfg, const Simulation& sim) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const ParticleStore& s = sim.store();
  const Domain& d = cfg.sim.domain;
  DataFile data;
  data.lo = d.lo;
  data.hi = d.hi;
  data.atom_types = static_cast<int>(cfg.species.size());
  std::ostringstream frozen_ids;
  std::size_t n_frozen = 0;
  for (std::size_t i = 0; i < s.n_owned(); ++i) {
    const double r = s.radius[i];
    const double rho = s.mass[i] / (4.0 / 3.0 * M_PI * r * r * r);  // the store keeps mass, LIGGGHTS density
    data.atoms.push_back({s.id[i], s.species[i] + 1, 2.0 * r, rho, s.x[i], s.v[i], s.w[i]});
    if (s.frozen(i)) {
      frozen_ids << " " << s.id[i];
      ++n_frozen;
    }
  }
  // sid's top is open (no wall): a grain may sit above the domain's top, which LIGGGHTS' read_data refuses
  // ("Did not assign all atoms correctly"); the written box holds every grain.
  if (!d.periodic[2])
    for (std::size_t i = 0; i < s.n_owned(); ++i) data.hi[2] = std::max(data.hi[2], s.x[i][2] + s.radius[i]);
  std::sort(data.atoms.begin(), data.atoms.end(),
            [](const DataAtom& a, const DataAtom& b) { return a.id < b.id; });
  write_liggghts_data((fs::path(dir) / "bed.data").string(), data, "exported by sid export-liggghts");

  const int nt = data.atom_types;
  auto per_type = [&](auto get) {
    std::ostringstream o;
    o.precision(17);
    for (const Species& sp : cfg.species) o << " " << get(sp);
    return o.str();
  };
  auto per_pair = [&](double v) {
    std::ostringstream o;
    o.precision(17);
    o << " " << nt;
    for (int k = 0; k < nt * nt; ++k) o << " " << v;
    return o.str();
  };
  const InteractionParams& ip = cfg.interaction;
  bool hard = false, soft = false;
  for (const Species& sp : cfg.species)
    hard |= sp.youngs_modulus > 1e9, soft |= sp.youngs_modulus <= 5e6 * 1.0000001;
  std::ostringstream in;
  in.precision(17);
  const char* b[3] = {d.periodic[0] ? "p" : "f", d.periodic[1] ? "p" : "f", d.periodic[2] ? "p" : "fm"};
  in << "# LIGGGHTS 3.8 deck exported by sid from " << cfg.path << "\n"
     << "units si\natom_style granular\natom_modify map array\nboundary " << b[0] << " " << b[1] << " "
     << b[2] << "\nnewton off\ncommunicate single vel yes\n"
     << (soft ? "soft_particles yes\n" : "") << (hard ? "hard_particles yes\n" : "") << "read_data bed.data\n"
     << "neighbor " << cfg.sim.skin << " bin\nneigh_modify delay 0\n"
     << "fix m1 all property/global youngsModulus peratomtype"
     << per_type([](const Species& sp) { return sp.youngs_modulus; })
     << "\nfix m2 all property/global poissonsRatio peratomtype"
     << per_type([](const Species& sp) { return sp.poisson_ratio; })
     << "\nfix m3 all property/global coefficientRestitution peratomtypepair" << per_pair(ip.restitution)
     << "\nfix m4 all property/global coefficientFriction peratomtypepair" << per_pair(ip.friction)
     << "\nfix m5 all property/global characteristicVelocity scalar 0.01"
     << "\nfix m6 all property/global cohesionEnergyDensity peratomtypepair"
     << per_pair(ip.cohesion_energy_density)
     << "\nfix m7 all property/global coefficientRollingFriction peratomtypepair"
     << per_pair(ip.rolling_friction)
     << "\nfix m8 all property/global coefficientRollingViscousDamping peratomtypepair"
     << per_pair(ip.rolling_damping)
     << "\npair_style gran model hertz tangential history cohesion sjkr rolling_friction epsd"
     << (ip.torsion ? " torsionTorque on" : "") << "\npair_coeff * *\n";
  int k = 0;
  for (const PlaneWall& w : sim.walls()) {
    const int axis = w.name[0] - 'x';
    in << "fix wall_" << ++k
       << " all wall/gran model hertz tangential history cohesion sjkr rolling_friction epsd "
       << "primitive type " << w.species + 1 << " " << char('x' + axis) << "plane " << w.point[axis] << "\n";
  }
  const Vec3 g = cfg.sim.gravity;
  in << "timestep " << cfg.sim.dt << "\nfix integr all nve/sphere\n";
  if (g.norm() > 0)
    in << "fix grav all gravity " << g.norm() << " vector " << g[0] / g.norm() << " " << g[1] / g.norm()
       << " " << g[2] / g.norm() << "\n";
  if (n_frozen > 0) in << "group frozen id" << frozen_ids.str() << "\nfix freezer frozen freeze\n";
  if (cfg.impact) {  // the same set-up, then the impact experiment with the decks' dump pair
    LiggghtsImpactDeck deck = liggghts_impact_deck(cfg, sim);
    deck.frozen_group_exists = n_frozen > 0;
    std::string setup = in.str();
    if (!deck.keep_spins) {  // LIGGGHTS 3.8's `set` has no omega: the spins are zeroed in the data file
      const std::string zeroed = "bed_spins_zeroed.data";
      for (DataAtom& a : data.atoms) a.w = Vec3::Zero();
      write_liggghts_data((fs::path(dir) / zeroed).string(), data,
                          "exported by sid export-liggghts, spins zeroed ([impact] keep_spins = false)");
      setup.replace(setup.find("read_data bed.data"), 18, "read_data " + zeroed);
    }
    std::ofstream(fs::path(dir) / "in.impact") << setup << liggghts_impact_commands(deck);
    fs::create_directories(fs::path(dir) / "post");
    fs::create_directories(fs::path(dir) / "post_computes");
  }
  in << "thermo_modify lost ignore\nrun 0\n"
     << "write_dump all custom dump0.txt id type x y z vx vy vz fx fy fz omegax omegay omegaz radius modify "
        "sort id "
        "format \"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"\n";
  std::ofstream((fs::path(dir) / "in.sid")) << in.str();
}

}  // namespace sid
