#include "io/post_dump.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace sid {

namespace fs = std::filesystem;

namespace {

// The authors' column names (their in.shock decks), written with LIGGGHTS' trailing space.
const char* kAtomsHeader =
    "ITEM: ATOMS id type x y z vx vy vz radius fx fy fz mass c_stressed[1] c_stressed[2] c_stressed[3] "
    "c_stressed[4] c_stressed[5] c_stressed[6] ";
const char* kContactsHeader = "ITEM: ENTRIES c_deltas[1] c_deltas[2] c_deltas[4] ";

void write_header(std::FILE* out, const GrainFrame& f, const char* count_item, std::size_t count) {
  std::fprintf(out, "ITEM: TIMESTEP\n%llu\nITEM: %s\n%zu\nITEM: BOX BOUNDS %s %s %s\n",
               static_cast<unsigned long long>(f.timestep), count_item, count, f.bounds[0].c_str(),
               f.bounds[1].c_str(), f.bounds[2].c_str());
  for (int a = 0; a < 3; ++a) std::fprintf(out, "%.17g %.17g\n", f.lo[a], f.hi[a]);
}

// Writes through a temporary file renamed into place: a stopped run never leaves half a frame.
template <class Body>
void write_atomically(const std::string& path, Body body) {
  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = path + ".tmp";
  std::FILE* out = std::fopen(tmp.c_str(), "w");
  if (!out) throw std::runtime_error(path + ": cannot write");
  body(out);
  if (std::fclose(out) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": write failed");
}

// A LIGGGHTS dump file's header and body, read line by line with line numbers for the errors.
class DumpReader {
 public:
  explicit DumpReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error(path + ": cannot open");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  std::string line(const char* expecting) {
    std::string s;
    ++line_no_;
    if (!std::getline(in_, s)) fail(std::string("file ends; expected ") + expecting);
    if (!s.empty() && s.back() == '\r') s.pop_back();
    return s;
  }
  void item(const std::string& name) {
    const std::string s = line(name.c_str());
    if (s.rfind("ITEM: " + name, 0) != 0) fail("expected \"ITEM: " + name + "\", found \"" + s + "\"");
  }
  template <class T>
  T number(const char* what) {
    std::istringstream ls(line(what));
    T v{};
    if (!(ls >> v)) fail(std::string("expected ") + what);
    return v;
  }
  // TIMESTEP, the count, BOX BOUNDS; returns the count. `count_item`: NUMBER OF ATOMS / ENTRIES.
  std::size_t header(GrainFrame& f, const char* count_item) {
    item("TIMESTEP");
    f.timestep = number<std::uint64_t>("a timestep");
    item(count_item);
    const auto n = number<long long>("a count");
    if (n < 0) fail("negative count");
    const std::string b = line("ITEM: BOX BOUNDS");
    if (b.rfind("ITEM: BOX BOUNDS", 0) != 0) fail("expected \"ITEM: BOX BOUNDS\", found \"" + b + "\"");
    std::istringstream bs(b.substr(16));
    std::vector<std::string> codes;
    for (std::string c; bs >> c;) codes.push_back(c);
    if (codes.size() != 3)
      fail("a triclinic or malformed box (\"" + b + "\"): only orthogonal boxes are read");
    for (int a = 0; a < 3; ++a) {
      f.bounds[a] = codes[a];
      std::istringstream ls(line("box bounds"));
      if (!(ls >> f.lo[a] >> f.hi[a]) || !(f.hi[a] > f.lo[a])) fail("expected \"lo hi\" of the box");
    }
    return static_cast<std::size_t>(n);
  }
  // The column names after "ITEM: <name>".
  std::map<std::string, int> columns(const std::string& name, std::vector<std::string>* order = nullptr) {
    const std::string s = line(name.c_str());
    if (s.rfind("ITEM: " + name, 0) != 0) fail("expected \"ITEM: " + name + " ...\", found \"" + s + "\"");
    std::istringstream hs(s.substr(6 + name.size()));
    std::map<std::string, int> at;
    int k = 0;
    for (std::string c; hs >> c; ++k) {
      at[c] = k;
      if (order) order->push_back(c);
    }
    return at;
  }
  void values(std::vector<double>& v) {
    if (tokens_) tokens_->resize(v.size());
    std::istringstream ls(line("a data line"));
    for (std::size_t k = 0; k < v.size(); ++k) {
      std::string tok;
      if (!(ls >> tok))
        fail("short line: " + std::to_string(k) + " of " + std::to_string(v.size()) + " columns");
      if (tokens_) (*tokens_)[k] = tok;
      char* end = nullptr;
      v[k] = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0') fail("not a number: \"" + tok + "\"");
    }
  }

  // Keep the text of each value too (ids must be written exactly).
  void keep_tokens(std::vector<std::string>* t) { tokens_ = t; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
  std::vector<std::string>* tokens_ = nullptr;
};

int find_col(const std::map<std::string, int>& at, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (auto it = at.find(n); it != at.end()) return it->second;
  return -1;
}

// The six stress/atom columns: c_stressed[1..6] (the authors'), else the one compute with [1]..[6].
std::array<int, 6> stress_columns(const std::map<std::string, int>& at) {
  std::array<int, 6> c{-1, -1, -1, -1, -1, -1};
  std::vector<std::string> names;
  static const std::regex six(R"(c_([A-Za-z0-9_]+)\[6\])");
  for (const auto& [n, k] : at)
    if (std::smatch m; std::regex_match(n, m, six)) names.push_back(m[1]);
  std::string pick;
  if (std::find(names.begin(), names.end(), "stressed") != names.end())
    pick = "stressed";
  else if (names.size() == 1)
    pick = names.front();
  else
    return c;
  for (int a = 0; a < 6; ++a)
    c[a] = find_col(at, {("c_" + pick + "[" + std::to_string(a + 1) + "]").c_str()});
  return c;
}

std::int64_t id_value(double v, DumpReader& r) {
  const double rounded = std::round(v);
  if (rounded != v || !(std::abs(v) < 9e15)) r.fail("not an integer id: " + std::to_string(v));
  return static_cast<std::int64_t>(rounded);
}

}  // namespace

PostAxes post_axes_from(const std::string& name) {
  if (name == "sid") return PostAxes::kSid;
  if (name == "authors") return PostAxes::kAuthors;
  throw std::invalid_argument("frame \"" + name +
                              "\": must be \"sid\" (x length, y width) or \"authors\" "
                              "(x width, y length)");
}

std::string post_atoms_path(const std::string& dir, std::uint64_t step) {
  return (fs::path(dir) / "post" / ("dump" + std::to_string(step) + ".post")).string();
}

std::string post_contacts_path(const std::string& dir, std::uint64_t step) {
  return (fs::path(dir) / "post_computes" / ("dump_computes" + std::to_string(step) + ".post")).string();
}

void write_post_atoms(const std::string& path, const GrainFrame& f) {
  write_atomically(path, [&](std::FILE* out) {
    write_header(out, f, "NUMBER OF ATOMS", f.grains.size());
    std::fprintf(out, "%s\n", kAtomsHeader);
    for (const GrainState& g : f.grains) {
      std::fprintf(out, "%lld %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g",
                   static_cast<long long>(g.id), g.type, g.x[0], g.x[1], g.x[2], g.v[0], g.v[1], g.v[2],
                   g.radius, g.f[0], g.f[1], g.f[2], g.mass);
      for (double s : g.stress) std::fprintf(out, " %.17g", s);
      std::fprintf(out, " \n");
    }
  });
}

void write_post_contacts(const std::string& path, const GrainFrame& f) {
  write_atomically(path, [&](std::FILE* out) {
    write_header(out, f, "NUMBER OF ENTRIES", f.contacts.size());
    std::fprintf(out, "%s\n", kContactsHeader);
    for (const GrainContact& c : f.contacts)
      std::fprintf(out, "%lld %lld %.17g \n", static_cast<long long>(c.id1), static_cast<long long>(c.id2),
                   c.delta);
  });
}

void write_post_pair(const std::string& dir, const GrainFrame& f, PostAxes axes) {
  const GrainFrame& out = axes == PostAxes::kAuthors ? swap_xy(f) : f;
  write_post_atoms(post_atoms_path(dir, f.timestep), out);
  write_post_contacts(post_contacts_path(dir, f.timestep), out);
}

GrainFrame read_post_atoms(const std::string& path) {
  DumpReader r(path);
  GrainFrame f;
  const std::size_t n = r.header(f, "NUMBER OF ATOMS");
  const auto at = r.columns("ATOMS");
  const int cid = find_col(at, {"id"}), ctype = find_col(at, {"type"});
  const int crad = find_col(at, {"radius"}), cdia = find_col(at, {"diameter"});
  const int cmass = find_col(at, {"mass"});
  int cvec[9];
  const char* vec_names[9] = {"x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz"};
  for (int k = 0; k < 9; ++k) {
    cvec[k] = find_col(at, {vec_names[k]});
    if (cvec[k] < 0)
      r.fail(std::string("no ") + vec_names[k] + " column (positions, velocities and forces are needed)");
  }
  if (cid < 0) r.fail("no id column");
  if (crad < 0 && cdia < 0) r.fail("no radius (or diameter) column");
  const std::array<int, 6> cs = stress_columns(at);
  std::vector<double> v(at.size());
  f.grains.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.values(v);
    GrainState& g = f.grains[i];
    g.id = id_value(v[cid], r);
    g.type = ctype >= 0 ? static_cast<int>(v[ctype]) : 1;
    for (int k = 0; k < 3; ++k) g.x[k] = v[cvec[k]], g.v[k] = v[cvec[3 + k]], g.f[k] = v[cvec[6 + k]];
    g.radius = crad >= 0 ? v[crad] : 0.5 * v[cdia];
    g.mass = cmass >= 0 ? v[cmass] : 0.0;
    for (int a = 0; a < 6; ++a) g.stress[a] = cs[a] >= 0 ? v[cs[a]] : 0.0;
  }
  std::sort(f.grains.begin(), f.grains.end(),
            [](const GrainState& a, const GrainState& b) { return a.id < b.id; });
  for (std::size_t i = 1; i < n; ++i)
    if (f.grains[i].id == f.grains[i - 1].id)
      throw std::runtime_error(path + ": grain id " + std::to_string(f.grains[i].id) + " appears twice");
  return f;
}

std::vector<GrainContact> read_post_contacts(const std::string& path, std::uint64_t* timestep) {
  DumpReader r(path);
  GrainFrame f;
  const std::size_t n = r.header(f, "NUMBER OF ENTRIES");
  std::vector<std::string> order;
  const auto at = r.columns("ENTRIES", &order);
  // By name (id1 id2 delta, or the authors' pair/gran/local columns [1] [2] [4]), else three in order.
  int c1 = find_col(at, {"id1", "c_deltas[1]"}), c2 = find_col(at, {"id2", "c_deltas[2]"});
  int cd = find_col(at, {"delta", "c_deltas[4]"});
  if ((c1 < 0 || c2 < 0 || cd < 0) && order.size() == 3) c1 = 0, c2 = 1, cd = 2;
  if (c1 < 0 || c2 < 0 || cd < 0)
    r.fail("cannot tell the id1 id2 delta columns (name them, or write exactly three in that order)");
  std::vector<double> v(order.size());
  std::vector<std::string> tokens;
  r.keep_tokens(&tokens);
  std::vector<GrainContact> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    r.values(v);
    // LIGGGHTS prints a local compute's ids with %g: from 1000000 on, 6 digits lose the id.
    for (const int c : {c1, c2})
      if (tokens[c].find_first_of("eE") != std::string::npos)
        r.fail("id \"" + tokens[c] +
               "\" in exponent notation: the digits of the id are lost; write them exactly "
               "(LIGGGHTS: dump_modify <dump-id> format \"%.0f %.0f %.17g\")");
    const std::int64_t a = id_value(v[c1], r), b = id_value(v[c2], r);
    if (a == b) r.fail("a contact of grain " + std::to_string(a) + " with itself");
    out[k] = {std::min(a, b), std::max(a, b), v[cd]};
  }
  std::sort(out.begin(), out.end(), [](const GrainContact& a, const GrainContact& b) {
    return a.id1 != b.id1 ? a.id1 < b.id1 : a.id2 < b.id2;
  });
  // Each pair once (a code writing both sides of a contact is read as one).
  out.erase(std::unique(out.begin(), out.end(),
                        [](const GrainContact& a, const GrainContact& b) {
                          return a.id1 == b.id1 && a.id2 == b.id2;
                        }),
            out.end());
  if (timestep) *timestep = f.timestep;
  return out;
}

std::vector<std::uint64_t> list_post_steps(const std::string& dir) {
  std::vector<std::uint64_t> steps;
  const fs::path p = fs::path(dir) / "post";
  if (!fs::is_directory(p)) return steps;
  static const std::regex name(R"(dump([0-9]+)\.post)");
  for (const auto& e : fs::directory_iterator(p)) {
    const std::string s = e.path().filename().string();
    if (std::smatch m; std::regex_match(s, m, name)) steps.push_back(std::stoull(m[1]));
  }
  std::sort(steps.begin(), steps.end());
  return steps;
}

GrainFrame read_post_pair(const std::string& dir, std::uint64_t step, PostAxes axes) {
  const std::string atoms = post_atoms_path(dir, step);
  GrainFrame f = read_post_atoms(atoms);
  if (f.timestep != step)
    throw std::runtime_error(atoms + ": holds timestep " + std::to_string(f.timestep) + ", not " +
                             std::to_string(step));
  const std::string contacts = post_contacts_path(dir, step);
  if (fs::exists(contacts)) {
    std::uint64_t t = 0;
    f.contacts = read_post_contacts(contacts, &t);
    if (t != step)
      throw std::runtime_error(contacts + ": holds timestep " + std::to_string(t) + ", not " +
                               std::to_string(step));
    f.has_contacts = true;
  }
  return axes == PostAxes::kAuthors ? swap_xy(std::move(f)) : f;
}

}  // namespace sid
