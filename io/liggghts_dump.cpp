#include "io/liggghts_dump.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sid {

DumpFrame dump_header(const Simulation& sim) {
  const Domain& d = sim.settings().domain;
  DumpFrame fr;
  fr.timestep = sim.counters().step;
  fr.lo = d.lo;
  fr.hi = d.hi;
  fr.bounds.clear();
  for (int a = 0; a < 3; ++a) fr.bounds += std::string(a ? " " : "") + (d.periodic[a] ? "pp" : "ff");
  return fr;
}

DumpAtom dump_atom(const ParticleStore& s, std::size_t i) {
  return {s.id[i], s.species[i] + 1, s.x[i], s.v[i], s.f[i], s.w[i], s.radius[i]};
}

DumpFrame dump_frame(const Simulation& sim) {
  const ParticleStore& s = sim.store();
  DumpFrame fr = dump_header(sim);
  fr.atoms.reserve(s.n_owned());
  for (std::size_t i = 0; i < s.n_owned(); ++i) fr.atoms.push_back(dump_atom(s, i));
  std::sort(fr.atoms.begin(), fr.atoms.end(),
            [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
  return fr;
}

void write_dump(const std::string& path, const DumpFrame& fr) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write dump");
  append_dump(f, fr);
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": dump write failed");
}

void append_dump(std::FILE* f, const DumpFrame& fr) {
  append_dump_header(f, fr, fr.atoms.size());
  append_dump_atoms(f, fr.atoms);
}

void append_dump_header(std::FILE* f, const DumpFrame& fr, std::size_t n) {
  std::fprintf(f, "ITEM: TIMESTEP\n%llu\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS %s\n",
               static_cast<unsigned long long>(fr.timestep), n, fr.bounds.c_str());
  for (int a = 0; a < 3; ++a) std::fprintf(f, "%.17g %.17g\n", fr.lo[a], fr.hi[a]);
  std::fprintf(f, "ITEM: ATOMS id type x y z vx vy vz fx fy fz omegax omegay omegaz radius\n");
}

void append_dump_atoms(std::FILE* f, const std::vector<DumpAtom>& atoms) {
  for (const auto& a : atoms)
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                 static_cast<long long>(a.id), a.type, a.x[0], a.x[1], a.x[2], a.v[0], a.v[1], a.v[2], a.f[0],
                 a.f[1], a.f[2], a.w[0], a.w[1], a.w[2], a.radius);
}

DumpFrame read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open dump");
  DumpFrame fr;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      in >> fr.timestep;
      std::getline(in, line);
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      in >> n;
      std::getline(in, line);
    } else if (line.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      fr.bounds = line.size() > 17 ? line.substr(17) : "";
      for (int a = 0; a < 3; ++a) in >> fr.lo[a] >> fr.hi[a];
      std::getline(in, line);
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream hs(line.substr(11));
      std::vector<std::string> cols;
      for (std::string c; hs >> c;) cols.push_back(c);
      std::map<std::string, int> at;
      for (std::size_t k = 0; k < cols.size(); ++k) at[cols[k]] = static_cast<int>(k);
      auto col = [&](const char* name) {
        auto it = at.find(name);
        return it == at.end() ? -1 : it->second;
      };
      const int cid = col("id");
      if (cid < 0) throw std::runtime_error(path + ": dump has no id column");
      const char* names[] = {"x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "omegax", "omegay", "omegaz"};
      int ci[12];
      for (int k = 0; k < 12; ++k) ci[k] = col(names[k]);
      const int ct = col("type"), cr = col("radius");
      std::vector<double> vals(cols.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::getline(in, line)) throw std::runtime_error(path + ": dump truncated");
        std::istringstream ls(line);
        for (auto& v : vals)
          if (!(ls >> v)) throw std::runtime_error(path + ": short dump line");
        DumpAtom a;
        a.id = static_cast<std::int64_t>(vals[cid]);
        a.type = ct >= 0 ? static_cast<int>(vals[ct]) : 1;
        Vec3* dst[4] = {&a.x, &a.v, &a.f, &a.w};
        for (int k = 0; k < 12; ++k) (*dst[k / 3])[k % 3] = ci[k] >= 0 ? vals[ci[k]] : 0.0;
        a.radius = cr >= 0 ? vals[cr] : 0.0;
        fr.atoms.push_back(a);
      }
      break;
    }
  }
  std::sort(fr.atoms.begin(), fr.atoms.end(),
            [](const DumpAtom& a, const DumpAtom& b) { return a.id < b.id; });
  return fr;
}

}  // namespace sid
