#include "io/liggghts_data.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "io/liggghts_dump.h"

namespace sid {

namespace {
std::string strip(const std::string& s) {
  const auto h = s.find('#');
  std::string t = h == std::string::npos ? s : s.substr(0, h);
  const auto b = t.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = t.find_last_not_of(" \t\r");
  return t.substr(b, e - b + 1);
}
}  // namespace

DataFile read_liggghts_data(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open data file");
  DataFile d;
  std::string line;
  int ln = 0;
  auto fail = [&](const std::string& m) -> void {
    throw std::runtime_error(path + ":" + std::to_string(ln) + ": " + m);
  };
  std::getline(in, line);  // title
  ++ln;
  std::int64_t n_atoms = -1;
  bool box[3] = {false, false, false};
  std::string section;
  std::unordered_map<std::int64_t, std::size_t> index;
  std::unordered_set<std::int64_t>
      has_velocity;  // a second velocity for one atom is a mistake, not an update
  while (std::getline(in, line)) {
    ++ln;
    const std::string s = strip(line);
    if (s.empty()) continue;
    if (s == "Atoms" || s == "Velocities") {
      section = s;
      if (s == "Atoms" && n_atoms < 0) fail("Atoms section before the 'atoms' count");
      continue;
    }
    if (!s.empty() && std::isalpha(static_cast<unsigned char>(s[0]))) {
      fail("unsupported section '" + s + "' (sid reads Atoms and Velocities of atom_style granular)");
    }
    std::istringstream is(s);
    if (section.empty()) {
      double a, b;
      std::string w1, w2;
      if (s.find("atom types") != std::string::npos) {
        is >> d.atom_types;
      } else if (s.find("atoms") != std::string::npos) {
        is >> n_atoms;
        if (n_atoms < 0) fail("bad atom count");
        d.atoms.reserve(n_atoms);
      } else if ((is >> a >> b >> w1 >> w2) && (w1 == "xlo" || w1 == "ylo" || w1 == "zlo")) {
        const int ax = w1[0] - 'x';
        d.lo[ax] = a;
        d.hi[ax] = b;
        box[ax] = true;
        if (!(b > a)) fail("box bound " + w1 + " " + w2 + " is empty");
      } else if (s.find("xy xz yz") != std::string::npos) {
        fail("triclinic boxes are not supported");
      } else {
        fail("unrecognised header line '" + s + "'");
      }
      continue;
    }
    if (section == "Atoms") {
      DataAtom a;
      if (!(is >> a.id >> a.type >> a.diameter >> a.density >> a.x[0] >> a.x[1] >> a.x[2]))
        fail("Atoms line needs 'id type diameter density x y z' (atom_style granular)");
      if (a.type < 1 || a.type > d.atom_types) fail("atom type " + std::to_string(a.type) + " out of range");
      if (!(a.diameter > 0) || !(a.density > 0)) fail("diameter and density must be positive");
      if (!std::isfinite(a.diameter) || !std::isfinite(a.density) || !a.x.allFinite())
        fail("diameter, density and position must be finite numbers");
      if (index.count(a.id)) fail("duplicate atom id " + std::to_string(a.id));
      index[a.id] = d.atoms.size();
      d.atoms.push_back(a);
    } else {
      std::int64_t id;
      Vec3 v, w;
      if (!(is >> id >> v[0] >> v[1] >> v[2] >> w[0] >> w[1] >> w[2]))
        fail("Velocities line needs 'id vx vy vz wx wy wz'");
      auto it = index.find(id);
      if (it == index.end()) fail("velocity for unknown atom id " + std::to_string(id));
      if (!has_velocity.insert(id).second) fail("duplicate Velocities id " + std::to_string(id));
      if (!v.allFinite() || !w.allFinite()) fail("velocities must be finite numbers");
      d.atoms[it->second].v = v;
      d.atoms[it->second].w = w;
    }
  }
  if (n_atoms < 0) throw std::runtime_error(path + ": no 'atoms' count in the header");
  if (static_cast<std::int64_t>(d.atoms.size()) != n_atoms)
    throw std::runtime_error(path + ": header says " + std::to_string(n_atoms) +
                             " atoms, Atoms section has " + std::to_string(d.atoms.size()));
  for (int a = 0; a < 3; ++a)
    if (!box[a])
      throw std::runtime_error(path + ": missing " + std::string(1, char('x' + a)) + "lo " +
                               std::string(1, char('x' + a)) + "hi line");
  return d;
}

void write_liggghts_data(const std::string& path, const DataFile& d, const std::string& title) {
  const std::string tmp = path + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  std::fprintf(f, "%s\n\n%zu atoms\n%d atom types\n\n", title.c_str(), d.atoms.size(), d.atom_types);
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", d.lo[0],
               d.hi[0], d.lo[1], d.hi[1], d.lo[2], d.hi[2]);
  for (const auto& a : d.atoms)
    std::fprintf(f, "%lld %d %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(a.id), a.type,
                 a.diameter, a.density, a.x[0], a.x[1], a.x[2]);
  std::fprintf(f, "\nVelocities\n\n");
  for (const auto& a : d.atoms)
    std::fprintf(f, "%lld %.17g %.17g %.17g %.17g %.17g %.17g\n", static_cast<long long>(a.id), a.v[0],
                 a.v[1], a.v[2], a.w[0], a.w[1], a.w[2]);
  if (std::fclose(f) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": write failed");
}

}  // namespace sid

namespace sid {

bool is_liggghts_dump(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  return first.rfind("ITEM: TIMESTEP", 0) == 0;
}

DataFile read_liggghts_dump_as_bed(const std::string& path, const std::vector<double>& density_of_type) {
  const DumpFrame fr = read_dump(path);
  DataFile d;
  d.lo = fr.lo;
  d.hi = fr.hi;
  d.atom_types = static_cast<int>(density_of_type.size());
  for (const DumpAtom& a : fr.atoms) {
    if (a.type < 1 || a.type > d.atom_types)
      throw std::runtime_error(path + ": atom " + std::to_string(a.id) + " has type " +
                               std::to_string(a.type) + " but only " + std::to_string(d.atom_types) +
                               " [[species]] are defined");
    if (!(a.radius > 0)) throw std::runtime_error(path + ": the dump needs a positive radius column");
    d.atoms.push_back({a.id, a.type, 2.0 * a.radius, density_of_type[a.type - 1], a.x, a.v, a.w});
  }
  if (d.atoms.empty()) throw std::runtime_error(path + ": dump has no atoms");
  return d;
}

}  // namespace sid
