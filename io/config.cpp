#include "io/config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "engine/time_step.h"
#include "io/config_schema.h"

namespace sid {

namespace {

std::string where(const std::string& file, const toml::source_region& src) {
  std::ostringstream o;
  o << file;
  if (src.begin.line > 0) o << ":" << src.begin.line;
  return o.str();
}

// Reads one table, remembering which keys were consumed so that leftovers are reported as unknown.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string name, std::string file)
      : t_(t), name_(std::move(name)), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    const toml::node* n = t_.get(key);
    throw ConfigError(where(file_, n ? n->source() : t_.source()) + ": [" + name_ + "] " + key + ": " + msg);
  }
  int line(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return n ? static_cast<int>(n->source().begin.line) : static_cast<int>(t_.source().begin.line);
  }
  const toml::node* node(const std::string& key) {
    if (!find_schema(name_, key)) throw std::logic_error("schema lacks " + name_ + "." + key);
    seen_.insert(key);
    return t_.get(key);
  }
  std::optional<double> number(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto v = n->value_exact<double>()) {
      // No key of sid takes nan or inf: they would only surface as a NaN state much later.
      if (!std::isfinite(*v)) fail(key, "must be a finite number, got " + std::to_string(*v));
      return *v;
    }
    if (auto v = n->value_exact<std::int64_t>()) return static_cast<double>(*v);
    fail(key, "expected a number, got " + type_name(*n));
  }
  std::optional<std::int64_t> integer(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto v = n->value_exact<std::int64_t>()) return *v;
    fail(key, "expected an integer, got " + type_name(*n));
  }
  std::optional<bool> boolean(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto v = n->value_exact<bool>()) return *v;
    fail(key, "expected true or false, got " + type_name(*n));
  }
  std::optional<std::string> string(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto v = n->value_exact<std::string>()) return *v;
    fail(key, "expected a string, got " + type_name(*n));
  }
  std::optional<std::vector<double>> numbers(const std::string& key, std::size_t size) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || (size && a->size() != size))
      fail(key, "expected an array of " + std::to_string(size) + " numbers");
    std::vector<double> out;
    for (const auto& e : *a) {
      if (auto v = e.value_exact<double>()) {
        if (!std::isfinite(*v)) fail(key, "array elements must be finite numbers, got " + std::to_string(*v));
        out.push_back(*v);
      } else if (auto vi = e.value_exact<std::int64_t>())
        out.push_back(static_cast<double>(*vi));
      else
        fail(key, "array elements must be numbers");
    }
    return out;
  }
  std::optional<std::vector<std::string>> strings(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of strings");
    std::vector<std::string> out;
    for (const auto& e : *a) {
      if (auto v = e.value_exact<std::string>())
        out.push_back(*v);
      else
        fail(key, "array elements must be strings");
    }
    return out;
  }
  std::optional<std::vector<std::int64_t>> integers(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) fail(key, "expected an array of integers");
    std::vector<std::int64_t> out;
    for (const auto& e : *a) {
      if (auto v = e.value_exact<std::int64_t>())
        out.push_back(*v);
      else
        fail(key, "array elements must be integers");
    }
    return out;
  }
  // Required positive / ranged helpers.
  double positive(const std::string& key, double fallback) {
    auto v = number(key);
    if (v && !(*v > 0 && std::isfinite(*v))) fail(key, "must be a positive finite number");
    return v.value_or(fallback);
  }
  double non_negative(const std::string& key, double fallback) {
    auto v = number(key);
    if (v && !(*v >= 0 && std::isfinite(*v))) fail(key, "must be >= 0");
    return v.value_or(fallback);
  }
  void finish() const {
    for (const auto& [k, v] : t_) {
      const std::string key(k.str());
      if (!seen_.count(key)) {
        throw ConfigError(where(file_, k.source()) + ": [" + name_ + "] " + key +
                          ": unknown key (run `sid schema` for the list)");
      }
    }
  }

 private:
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string:
        return "a string";
      case toml::node_type::integer:
        return "an integer";
      case toml::node_type::floating_point:
        return "a float";
      case toml::node_type::boolean:
        return "a boolean";
      case toml::node_type::array:
        return "an array";
      case toml::node_type::table:
        return "a table";
      default:
        return "a date/time";
    }
  }
  const toml::table& t_;
  std::string name_, file_;
  std::set<std::string> seen_;
};

const toml::table* sub_table(const toml::table& root, const std::string& name, const std::string& file) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) throw ConfigError(where(file, n->source()) + ": [" + name + "] must be a table");
  return n->as_table();
}

std::vector<const toml::table*> table_array(const toml::table& root, const std::string& name,
                                            const std::string& file) {
  std::vector<const toml::table*> out;
  const toml::node* n = root.get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw ConfigError(where(file, n->source()) + ": " + name + " must be written [[" + name + "]]");
  for (const auto& e : *a) out.push_back(e.as_table());
  return out;
}

std::array<double, 6> region_of(TableReader& r, const std::string& key, const std::vector<double>& v) {
  std::array<double, 6> b{};
  for (int k = 0; k < 6; ++k) b[k] = v[k];
  for (int a = 0; a < 3; ++a)
    if (!(b[2 * a] < b[2 * a + 1])) r.fail(key, "each lower bound must be below its upper bound");
  return b;
}

}  // namespace

namespace {

int species_index(const RunConfig& c, TableReader& r, const std::string& key, const std::string& name) {
  for (std::size_t k = 0; k < c.species.size(); ++k)
    if (c.species[k].name == name) return static_cast<int>(k);
  r.fail(key, "no [[species]] named '" + name + "'");
}

void read_species(const toml::table& root, const std::string& path, RunConfig& c) {
  // [[species]]
  for (const toml::table* t : table_array(root, "species", path)) {
    TableReader r(*t, "species", path);
    Species s;
    auto name = r.string("name");
    if (!name || name->empty()) r.fail("name", "every [[species]] needs a name");
    s.name = *name;
    for (const auto& o : c.species)
      if (o.name == s.name) r.fail("name", "duplicate species name '" + s.name + "'");
    s.radius = r.positive("radius", s.radius);
    s.density = r.positive("density", s.density);
    s.youngs_modulus = r.positive("youngs_modulus", s.youngs_modulus);
    if (auto nu = r.number("poisson_ratio")) {
      if (!(*nu > -1.0 && *nu < 0.5)) r.fail("poisson_ratio", "must lie in (-1, 0.5)");
      s.poisson_ratio = *nu;
    }
    r.finish();
    c.species.push_back(s);
  }
  if (c.species
          .empty()) {  // the paper's base grains, said aloud by the commands (a forgotten table is common)
    c.species.push_back(Species{"base"});
    c.species_defaulted = true;
  }
  if (c.species.size() > 3)
    throw ConfigError(path + ": at most 3 [[species]] are supported (got " +
                      std::to_string(c.species.size()) + ")");
}

void read_interaction(const toml::table& root, const std::string& path, RunConfig& c) {
  // [interaction]
  if (const toml::table* t = sub_table(root, "interaction", path)) {
    TableReader r(*t, "interaction", path);
    InteractionParams& ip = c.interaction;
    if (auto e = r.number("restitution")) {
      if (!(*e > 0.05 && *e <= 1.0)) r.fail("restitution", "must lie in (0.05, 1] (LIGGGHTS' range)");
      ip.restitution = *e;
    }
    ip.friction = r.non_negative("friction", ip.friction);
    ip.rolling_friction = r.non_negative("rolling_friction", ip.rolling_friction);
    ip.rolling_damping = r.non_negative("rolling_damping", ip.rolling_damping);
    ip.cohesion_energy_density = r.non_negative("cohesion_energy_density", ip.cohesion_energy_density);
    ip.torsion = r.boolean("torsion").value_or(ip.torsion);
    if (auto h = r.string("history")) {
      if (*h == "contact")
        ip.history = HistoryMode::kContact;
      else if (*h == "liggghts")
        ip.history = HistoryMode::kLiggghts;
      else
        r.fail("history",
               "must be \"contact\" (springs reset when a contact separates) or \"liggghts\" "
               "(LIGGGHTS 3.8.0's list-bound lifetime, for comparisons)");
    }
    r.finish();
  }
}

void read_domain(const toml::table& root, const std::string& path, RunConfig& c) {
  // [domain]
  Domain& d = c.sim.domain;
  if (const toml::table* t = sub_table(root, "domain", path)) {
    TableReader r(*t, "domain", path);
    Vec3 origin = Vec3::Zero();
    if (auto o = r.numbers("origin", 3)) origin = Vec3((*o)[0], (*o)[1], (*o)[2]);
    d.lo = origin;
    const char* keys[3] = {"length", "width", "height"};
    for (int a = 0; a < 3; ++a)
      if (auto v = r.number(keys[a])) {
        if (!(*v > 0)) r.fail(keys[a], "must be positive");
        d.hi[a] = origin[a] + *v;
        c.box_given[a] = true;
      }
    c.shape_given = t->contains("periodic_x") || t->contains("periodic_y") || t->contains("periodic_z") ||
                    t->contains("walls");
    d.periodic[0] = r.boolean("periodic_x").value_or(false);
    d.periodic[1] = r.boolean("periodic_y").value_or(true);
    d.periodic[2] = r.boolean("periodic_z").value_or(false);
    if (auto w = r.strings("walls")) {
      for (const auto& name : *w) {
        const bool ok = name.size() == 3 && name[0] >= 'x' && name[0] <= 'z' &&
                        (name.substr(1) == "lo" || name.substr(1) == "hi");
        if (!ok) r.fail("walls", "unknown wall '" + name + "' (use xlo, xhi, ylo, yhi, zlo, zhi)");
        if (d.periodic[name[0] - 'x']) r.fail("walls", "wall '" + name + "' lies on a periodic axis");
      }
      c.sim.walls = *w;
    } else {
      // Default channel walls, minus those on periodic axes.
      std::vector<std::string> ws;
      for (const auto& name : c.sim.walls)
        if (!d.periodic[name[0] - 'x']) ws.push_back(name);
      c.sim.walls = ws;
    }
    if (auto ws = r.string("wall_species")) {
      c.wall_species = *ws;
      c.sim.wall_species = species_index(c, r, "wall_species", *ws);
    }
    if (const toml::node* g = t->get("gravity"); g && (g->is_integer() || g->is_floating_point())) {
      const double gz = r.number("gravity").value();
      c.sim.gravity = Vec3(0, 0, -gz);
    } else if (auto gv = r.numbers("gravity", 3)) {
      c.sim.gravity = Vec3((*gv)[0], (*gv)[1], (*gv)[2]);
    }
    r.finish();
  }
}

void read_run(const toml::table& root, const std::string& path, const std::filesystem::path& base,
              RunConfig& c) {
  // [run]
  const toml::table* run = sub_table(root, "run", path);
  const bool preparing = root.contains("prepare");
  const bool impact = root.contains("impact");  // ends by the physics: [run] steps is only a limit
  const toml::table empty_run;
  if (!run && !preparing) throw ConfigError(path + ": missing [run] table (at least [run] steps = N)");
  if (!run) run = &empty_run;
  {
    TableReader r(*run, "run", path);
    auto steps = r.integer("steps");
    if (!steps && !preparing && !impact)
      throw ConfigError(where(path, run->source()) + ": [run] steps: missing value (required)");
    if (!steps) steps = 0;
    if (*steps < 0) r.fail("steps", "must be >= 0");
    c.steps = static_cast<std::uint64_t>(*steps);
    c.sim.dt = r.positive("timestep", c.sim.dt);
    c.timestep_line = r.line("timestep");
    c.timestep_given = run->contains("timestep");
    if (auto s = r.number("skin")) {
      if (!(*s > 0)) r.fail("skin", "must be positive");
      c.sim.skin = *s;
      c.skin_given = true;
    }
    if (auto ini = r.string("initial")) {
      std::filesystem::path p(*ini);
      if (p.is_relative()) p = base / p;
      if (!std::filesystem::exists(p)) r.fail("initial", "file not found: " + p.string());
      c.initial = p.string();
      if (p.extension() == ".h5") c.checkpoint_initial = c.initial;
    }
    if (auto ce = r.integer("checkpoint_every")) {
      if (*ce < 0) r.fail("checkpoint_every", "must be >= 0");
      c.checkpoint_every = static_cast<std::uint64_t>(*ce);
    }
    if (auto ck = r.integer("checkpoint_keep")) {
      if (*ck < 1)
        r.fail("checkpoint_keep", "must be >= 1 (the previous checkpoint is what survives a fault)");
      c.checkpoint_keep = static_cast<int>(*ck);
    }
    if (auto fd = r.string("final_dump")) {
      if (fd->empty() || fd->find('/') != std::string::npos)
        r.fail("final_dump", "must be a plain file name");
      c.final_dump = *fd;
    }
    if (auto v = r.number("max_start_overlap")) {
      if (!(*v > 0)) r.fail("max_start_overlap", "must be positive (a fraction of the smaller radius)");
      c.max_start_overlap = *v;
    }
    if (auto v = r.number("impact_speed")) {
      if (!(*v > 0)) r.fail("impact_speed", "must be positive");
      c.impact_speed = *v;
    }
    if (auto lp = r.string("lost_particles")) {
      if (*lp == "error")
        c.sim.lost = LostPolicy::kError;
      else if (*lp == "delete")
        c.sim.lost = LostPolicy::kDelete;
      else
        r.fail("lost_particles", "must be \"error\" or \"delete\"");
    }
    if (auto se = r.integer("snapshot_every")) {
      if (*se < 0) r.fail("snapshot_every", "must be >= 0");
      c.snapshot_every = static_cast<std::uint64_t>(*se);
    }
    if (auto de = r.integer("dump_every")) {
      if (*de < 0) r.fail("dump_every", "must be >= 0");
      c.dump_every = static_cast<std::uint64_t>(*de);
    }
    if (auto rb = r.integer("rebalance_every")) {
      if (*rb < 0) r.fail("rebalance_every", "must be >= 0");
      c.rebalance_every = static_cast<int>(*rb);
    }
    if (auto ri = r.number("rebalance_imbalance")) {
      if (!(*ri >= 1.0)) r.fail("rebalance_imbalance", "must be >= 1");
      c.rebalance_imbalance = *ri;
    }
    c.sim.movers_trigger_rebuild = r.boolean("movers_trigger_rebuild").value_or(false);
    if (auto te = r.integer("thermo_every")) {
      if (*te < 1) r.fail("thermo_every", "must be >= 1");
      c.thermo_every = static_cast<std::uint64_t>(*te);
    }
    c.progress_seconds = r.positive("progress_seconds", c.progress_seconds);
    r.finish();
  }
}

void read_generate(const toml::table& root, const std::string& path, RunConfig& c) {
  const Domain& d = c.sim.domain;
  // [generate]
  if (const toml::table* t = sub_table(root, "generate", path)) {
    TableReader r(*t, "generate", path);
    GeneratorSpec g;
    g.pattern = r.string("pattern").value_or("random");
    if (g.pattern != "random" && g.pattern != "cubic" && g.pattern != "chain")
      r.fail("pattern", "must be random, cubic or chain");
    if (auto s = r.string("species")) g.species = species_index(c, r, "species", *s);
    auto count = r.integer("count");
    if (count && *count < 0) r.fail("count", "must be >= 0");
    if (!count && g.pattern != "cubic")
      throw ConfigError(where(path, t->source()) + ": [generate] count: missing value (required for " +
                        g.pattern + ")");
    g.count = count.value_or(0);
    if (auto reg = r.numbers("region", 6))
      g.region = region_of(r, "region", *reg);
    else
      g.region = {d.lo[0], d.hi[0], d.lo[1], d.hi[1], d.lo[2], d.hi[2]};
    g.spacing = r.non_negative("spacing", 0);
    if (const double dia = 2.0 * c.species[g.species].radius; g.spacing > 0 && g.spacing < dia) {
      std::ostringstream m;  // refused before a lattice is allocated
      m << g.spacing << " m is below one diameter of species " << c.species[g.species].name << " (" << dia
        << " m): the grains would start overlapping; use at least one diameter";
      r.fail("spacing", m.str());
    }
    if (auto s = r.integer("seed")) g.seed = static_cast<std::uint64_t>(*s);
    if (auto v = r.numbers("velocity", 3)) g.velocity = Vec3((*v)[0], (*v)[1], (*v)[2]);
    r.finish();
    c.generate = g;
  }
}

void read_prepare(const toml::table& root, const std::string& path, const std::filesystem::path& base,
                  RunConfig& c) {
  Domain& d = c.sim.domain;
  // [prepare]
  if (const toml::table* t = sub_table(root, "prepare", path)) {
    TableReader r(*t, "prepare", path);
    PrepareSpec p;
    const std::optional<std::string> preset = r.string("preset");
    p.preset = preset.value_or("medium");
    p.fill_given = preset.has_value();
    for (const char* k :
         {"fill_friction", "fill_rolling_friction", "fill_restitution", "fill_rolling_damping"})
      if (t->contains(k)) p.fill_given = true;
    try {
      p.fill = preset_recipe(p.preset);
    } catch (const std::invalid_argument&) {
      r.fail("preset", "must be loose, medium or compact");
    }
    const double base_r = c.species.front().radius;
    if (auto sz = r.numbers("size_in_radii", 3)) {
      const char* keys[3] = {"length", "width", "height"};
      for (int a = 0; a < 3; ++a) {
        if (!((*sz)[a] > 0)) r.fail("size_in_radii", "must be positive");
        if (c.box_given[a])
          r.fail("size_in_radii", std::string("give the size either here or as [domain] ") + keys[a]);
        d.hi[a] = d.lo[a] + (*sz)[a] * base_r;
        c.box_given[a] = true;
      }
    }
    if (auto f = r.numbers("fractions", 0)) {
      if (f->size() != c.species.size())
        r.fail("fractions",
               "needs one number fraction per [[species]] (" + std::to_string(c.species.size()) + ")");
      double sum = 0;
      for (double v : *f) {
        if (!(v >= 0)) r.fail("fractions", "must be >= 0");
        sum += v;
      }
      if (!(sum > 0)) r.fail("fractions", "at least one fraction must be positive");
      for (double v : *f) p.fractions.push_back(v / sum);
    }
    p.fill.friction = r.non_negative("fill_friction", p.fill.friction);
    p.fill.rolling_friction = r.non_negative("fill_rolling_friction", p.fill.rolling_friction);
    if (auto e = r.number("fill_restitution")) {
      if (!(*e > 0.05 && *e <= 1.0)) r.fail("fill_restitution", "must lie in (0.05, 1] (LIGGGHTS' range)");
      p.fill.restitution = *e;
    }
    p.fill.rolling_damping = r.non_negative("fill_rolling_damping", p.fill.rolling_damping);
    p.fill.speed_at_base_radius = r.non_negative("fill_speed_at_base_radius", p.fill.speed_at_base_radius);
    if (auto ls = r.number("lattice_spacing")) {
      if (!(*ls >= 1.02)) r.fail("lattice_spacing", "must be >= 1.02 diameters (room for the jitter)");
      p.lattice_spacing = *ls;
    }
    if (auto sd = r.integer("seed")) p.seed = static_cast<std::uint64_t>(*sd);
    if (auto z = r.integer("zero_every")) {
      if (*z < 1) r.fail("zero_every", "must be >= 1");
      p.zero_every = static_cast<std::uint64_t>(*z);
    }
    p.settle_max_speed = r.non_negative("settle_max_speed", 0);
    p.settle_mean_kinetic = r.non_negative("settle_mean_kinetic", 0);
    p.settle_unbalanced = r.non_negative("settle_unbalanced", 0);
    p.fill_unbalanced = r.non_negative("fill_unbalanced", 0);
    p.relax_unbalanced = r.non_negative("relax_unbalanced", 0);
    p.settle_damping_time = r.non_negative("settle_damping_time", -1);
    if (auto m = r.integer("max_steps")) {
      if (*m < 1) r.fail("max_steps", "must be >= 1");
      p.max_steps = static_cast<std::uint64_t>(*m);
    }
    p.floor_raft = r.non_negative("floor_raft", 0);
    if (auto fr = r.string("from")) {
      std::filesystem::path q(*fr);
      if (q.is_relative()) q = base / q;
      if (!std::filesystem::exists(q)) r.fail("from", "file not found: " + q.string());
      p.from = q.string();
    }
    p.shave = r.boolean("shave").value_or(p.from.empty());
    // A new channel is the paper's 1600 R x 16 R x 160 R unless sized; a resettle keeps its bed's box
    // (app/start_state.h adopt_bed_geometry), so only the sizes given here apply.
    if (p.from.empty())
      for (int a = 0; a < 3; ++a)
        if (!c.box_given[a]) {
          d.hi[a] = d.lo[a] + (a == 0 ? 1600.0 : a == 1 ? 16.0 : 160.0) * base_r;
          c.box_given[a] = true;
        }
    // Shaved at its height, a channel lower than a floor raft and a layer of grains holds no bed.
    if (const double h = (d.hi[2] - d.lo[2]) / base_r; c.box_given[2] && h < 4.0) {
      std::ostringstream m;
      m << "the channel (size_in_radii or [domain] height) is " << h
        << " R high: below 4 R (the floor raft and one layer) every grain is shaved off; give a height of at "
        << "least 4 R";
      r.fail("size_in_radii", m.str());
    }
    r.finish();
    if (c.generate || !c.initial.empty())
      throw ConfigError(path +
                        ": [prepare] builds its own bed: drop [generate] and [run] initial (use "
                        "[prepare] from = \"bed\" to resettle an existing one)");
    c.prepare = p;
  }
}

void read_impact(const toml::table& root, const std::string& path, RunConfig& c) {
  const toml::table* t = sub_table(root, "impact", path);
  if (!t) return;
  TableReader r(*t, "impact", path);
  ImpactSpec s;
  s.v0 = r.positive("v0", s.v0);
  s.density_ratio = r.positive("density_ratio", s.density_ratio);
  s.strip_width = r.non_negative("strip_width", 0);
  s.raft_height = r.non_negative("raft_height", 0);
  if (auto f = r.number("landed_fraction")) {
    if (!(*f > 0 && *f < 1)) r.fail("landed_fraction", "must lie in (0, 1)");
    s.landed_fraction = *f;
  }
  s.max_time = r.non_negative("max_time", 0);
  s.keep_spins = r.boolean("keep_spins").value_or(s.keep_spins);
  s.dilation = r.boolean("dilation").value_or(s.dilation);
  r.finish();
  if (c.prepare)
    throw ConfigError(
        path +
        ": [impact] runs on a prepared bed: give it in its own config with [run] initial = \"bed.h5\"");
  if (c.initial.empty())
    throw ConfigError(path + ": [impact] needs a settled bed: [run] initial = \"bed.h5\" (from sid prepare)");
  c.impact = s;
}

void read_sensors(const toml::table& root, const std::string& path, RunConfig& c) {
  const toml::table* t = sub_table(root, "sensors", path);
  if (t && !c.impact) throw ConfigError(path + ": [sensors] measure an impact run: add an [impact] table");
  if (!c.impact) return;
  SensorSettings s;
  // The authors' peak threshold: 100 at v0 = 10 m/s, 10 otherwise.
  s.detect.peak_threshold = c.impact->v0 >= 10.0 ? 100.0 : 10.0;
  if (!t) {
    c.sensors = s;
    return;
  }
  TableReader r(*t, "sensors", path);
  const bool enabled = r.boolean("enabled").value_or(true);
  s.pitch = r.non_negative("pitch", 0);
  if (auto m = r.string("membership")) {
    if (*m == "whole")
      s.rule = SensorMembership::kWhole;
    else if (*m == "centre")
      s.rule = SensorMembership::kCentre;
    else
      r.fail("membership", "must be \"whole\" (the authors') or \"centre\"");
  }
  if (auto e = r.integer("every")) {
    if (*e < 0) r.fail("every", "must be >= 0");
    s.every = static_cast<std::uint64_t>(*e);
  }
  s.detect.peak_threshold = r.positive("peak_threshold", s.detect.peak_threshold);
  if (auto w = r.integer("smoothing")) {
    if (*w < 1 || *w % 2 == 0) r.fail("smoothing", "must be an odd number >= 1");
    s.detect.smoothing = static_cast<int>(*w);
  }
  if (auto p = r.number("prominence")) {
    if (!(*p > 0 && *p <= 1)) r.fail("prominence", "must lie in (0, 1]");
    s.detect.prominence = *p;
  }
  if (auto v = r.numbers("series_x_R", 0)) {
    for (double x : *v)
      if (x < 0) r.fail("series_x_R", "positions along the channel from the piston wall, in R: must be >= 0");
    s.series_x_R = *v;
  }
  if (auto e = r.integer("series_every")) {
    if (*e < 1) r.fail("series_every", "must be >= 1 (keep every n-th sample)");
    s.series_every = static_cast<int>(*e);
  }
  s.paper_interval_s = r.positive("paper_interval", 0.0);
  for (const char* key : {"cw_range_R", "cp_range_R"})
    if (auto v = r.numbers(key, 2)) {
      if (!((*v)[0] >= 0 && (*v)[1] > (*v)[0])) r.fail(key, "must be [from, to] with 0 <= from < to");
      double* dst = std::string(key) == "cw_range_R" ? s.cw_range : s.cp_range;
      dst[0] = (*v)[0], dst[1] = (*v)[1];
    }
  r.finish();
  if (enabled) c.sensors = s;
}

void read_post(const toml::table& root, const std::string& path, RunConfig& c) {
  const toml::table* t = sub_table(root, "post", path);
  if (!t) return;
  TableReader r(*t, "post", path);
  PostSettings p;
  if (auto e = r.integer("every")) {
    if (*e < 0) r.fail("every", "must be >= 0");
    p.every = static_cast<std::uint64_t>(*e);
  }
  if (auto f = r.string("frame")) {
    if (*f != "sid" && *f != "authors")
      r.fail("frame", "must be \"sid\" (x length, y width) or \"authors\" (x width, y length)");
    p.axes = post_axes_from(*f);
  }
  r.finish();
  if (p.every == 0 && !c.sensors)
    r.fail("every",
           "missing value: without a sensor grid ([impact] with [sensors]) the steps between dumps "
           "must be given");
  c.post = p;
}

// Exactly one source of particles, and a box for a generator.
void check_particle_source(const std::string& path, const RunConfig& c) {
  if (c.generate && !c.initial.empty())
    throw ConfigError(path + ": give either [run] initial or [generate], not both");
  if (!c.generate && c.initial.empty() && !c.prepare)
    throw ConfigError(path + ": no particles: set [run] initial = \"bed.data\" or add a [generate] table");
  if (c.generate)
    for (int a = 0; a < 3; ++a)
      if (!c.box_given[a])
        throw ConfigError(path + ": [domain] " +
                          std::string(a == 0   ? "length"
                                      : a == 1 ? "width"
                                               : "height") +
                          ": missing value (required with [generate])");
}

void read_sets(const toml::table& root, const std::string& path, RunConfig& c) {
  // [[set]]
  for (const toml::table* t : table_array(root, "set", path)) {
    TableReader r(*t, "set", path);
    SetOp op;
    op.ids = r.integers("ids");
    if (auto reg = r.numbers("region", 6)) op.region = region_of(r, "region", *reg);
    if (auto v = r.numbers("velocity", 3)) op.velocity = Vec3((*v)[0], (*v)[1], (*v)[2]);
    if (auto v = r.numbers("omega", 3)) op.omega = Vec3((*v)[0], (*v)[1], (*v)[2]);
    op.frozen = r.boolean("frozen");
    r.finish();
    c.sets.push_back(op);
  }
}

}  // namespace

RunConfig load_config(const std::string& path) {
  RunConfig c;
  c.path = path;
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream o;
    o << path << ":" << e.source().begin.line << ": TOML syntax error: " << e.description();
    throw ConfigError(o.str());
  } catch (const std::exception& e) {
    throw ConfigError(path + ": cannot read: " + e.what());
  }
  const std::set<std::string> known = {"domain", "species", "interaction", "run",     "generate",
                                       "set",    "prepare", "impact",      "sensors", "post"};
  for (const auto& [k, v] : root)
    if (!known.count(std::string(k.str())))
      throw ConfigError(where(path, k.source()) + ": " + std::string(k.str()) +
                        ": unknown table or key at top level (tables: domain, species, interaction, run, "
                        "generate, set, prepare, impact, sensors, post)");
  const std::filesystem::path base = std::filesystem::path(path).parent_path();

  read_species(root, path, c);
  read_interaction(root, path, c);
  read_domain(root, path, c);
  read_run(root, path, base, c);
  read_generate(root, path, c);
  read_prepare(root, path, base, c);
  read_impact(root, path, c);
  read_sensors(root, path, c);
  read_post(root, path, c);
  check_particle_source(path, c);
  read_sets(root, path, c);
  return c;
}

std::string check_timestep(const RunConfig& c, const MaterialTable& mt, double r_min, double speed) {
  const double tau = min_hertz_contact_time(mt, r_min, c.sim.wall_species, speed);
  const double ratio = c.sim.dt / tau;
  std::ostringstream o;
  o.precision(4);
  o << c.path << ":" << c.timestep_line << ": [run] timestep: dt = " << c.sim.dt << " s is " << 100 * ratio
    << " % of the Hertz contact time " << tau << " s at impact speed " << speed << " m/s";
  if (ratio > 0.02) throw ConfigError(o.str() + " (limit 2 %)");
  if (ratio > 0.01) return "warning: " + o.str() + " (above 1 %)";
  return {};
}

std::optional<ChannelShape> channel_shape_of_echo(const std::string& config_text) {
  toml::table root;
  try {
    root = toml::parse(config_text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
  const toml::table* d = root["domain"].as_table();
  if (!d) return std::nullopt;
  ChannelShape s;
  const char* keys[3] = {"periodic_x", "periodic_y", "periodic_z"};
  for (int a = 0; a < 3; ++a) s.periodic[a] = (*d)[keys[a]].value_or(s.periodic[a]);
  if (const toml::array* w = (*d)["walls"].as_array())
    for (const auto& e : *w)
      if (auto n = e.value<std::string>()) s.walls.push_back(*n);
  return s;
}

std::string config_echo(const RunConfig& c) {
  toml::table root;
  const Domain& d = c.sim.domain;
  toml::array walls;
  for (const auto& w : c.sim.walls) walls.push_back(w);
  root.insert("domain",
              toml::table{{"origin", toml::array{d.lo[0], d.lo[1], d.lo[2]}},
                          {"length", d.length(0)},
                          {"width", d.length(1)},
                          {"height", d.length(2)},
                          {"periodic_x", d.periodic[0]},
                          {"periodic_y", d.periodic[1]},
                          {"periodic_z", d.periodic[2]},
                          {"walls", walls},
                          {"wall_species", c.species[c.sim.wall_species].name},
                          {"gravity", toml::array{c.sim.gravity[0], c.sim.gravity[1], c.sim.gravity[2]}}});
  toml::array sp;
  for (const auto& s : c.species)
    sp.push_back(toml::table{{"name", s.name},
                             {"radius", s.radius},
                             {"density", s.density},
                             {"youngs_modulus", s.youngs_modulus},
                             {"poisson_ratio", s.poisson_ratio}});
  root.insert("species", sp);
  const InteractionParams& ip = c.interaction;
  root.insert("interaction",
              toml::table{{"restitution", ip.restitution},
                          {"friction", ip.friction},
                          {"rolling_friction", ip.rolling_friction},
                          {"rolling_damping", ip.rolling_damping},
                          {"cohesion_energy_density", ip.cohesion_energy_density},
                          {"torsion", ip.torsion},
                          {"history", ip.history == HistoryMode::kContact ? "contact" : "liggghts"}});
  toml::table run{{"timestep", c.sim.dt},
                  {"steps", static_cast<std::int64_t>(c.steps)},
                  {"skin", c.sim.skin},
                  {"final_dump", c.final_dump},
                  {"lost_particles", c.sim.lost == LostPolicy::kError ? "error" : "delete"},
                  {"movers_trigger_rebuild", c.sim.movers_trigger_rebuild},
                  {"rebalance_every", static_cast<std::int64_t>(c.rebalance_every)},
                  {"rebalance_imbalance", c.rebalance_imbalance},
                  {"dump_every", static_cast<std::int64_t>(c.dump_every)},
                  {"snapshot_every", static_cast<std::int64_t>(c.snapshot_every)},
                  {"checkpoint_every", static_cast<std::int64_t>(c.checkpoint_every)},
                  {"checkpoint_keep", static_cast<std::int64_t>(c.checkpoint_keep)},
                  {"progress_seconds", c.progress_seconds}};
  if (!c.initial.empty()) run.insert("initial", std::filesystem::absolute(c.initial).string());
  // Automatic values are echoed only once they are known (run_command fills them in).
  if (c.impact_speed > 0) run.insert("impact_speed", c.impact_speed);
  run.insert("max_start_overlap", c.max_start_overlap);
  if (c.thermo_every > 0) run.insert("thermo_every", static_cast<std::int64_t>(c.thermo_every));
  root.insert("run", run);
  if (c.generate) {
    const GeneratorSpec& g = *c.generate;
    root.insert("generate",
                toml::table{{"pattern", g.pattern},
                            {"species", c.species[g.species].name},
                            {"count", g.count},
                            {"region", toml::array{g.region[0], g.region[1], g.region[2], g.region[3],
                                                   g.region[4], g.region[5]}},
                            {"spacing", g.spacing},
                            {"seed", static_cast<std::int64_t>(g.seed)},
                            {"velocity", toml::array{g.velocity[0], g.velocity[1], g.velocity[2]}}});
  }
  toml::array sets;
  for (const auto& op : c.sets) {
    toml::table t;
    if (op.ids) {
      toml::array a;
      for (auto i : *op.ids) a.push_back(i);
      t.insert("ids", a);
    }
    if (op.region) {
      const auto& b = *op.region;
      t.insert("region", toml::array{b[0], b[1], b[2], b[3], b[4], b[5]});
    }
    if (op.velocity)
      t.insert("velocity", toml::array{(*op.velocity)[0], (*op.velocity)[1], (*op.velocity)[2]});
    if (op.omega) t.insert("omega", toml::array{(*op.omega)[0], (*op.omega)[1], (*op.omega)[2]});
    if (op.frozen) t.insert("frozen", *op.frozen);
    sets.push_back(t);
  }
  if (!sets.empty()) root.insert("set", sets);
  if (c.impact) {  // a resumed impact run reads its experiment back from here
    const ImpactSpec& m = *c.impact;
    toml::table t{{"v0", m.v0},
                  {"density_ratio", m.density_ratio},
                  {"landed_fraction", m.landed_fraction},
                  {"keep_spins", m.keep_spins},
                  {"dilation", m.dilation}};
    if (m.strip_width > 0) t.insert("strip_width", m.strip_width);
    if (m.raft_height > 0) t.insert("raft_height", m.raft_height);
    if (m.max_time > 0) t.insert("max_time", m.max_time);
    root.insert("impact", t);
    toml::table st{{"enabled", c.sensors.has_value()}};
    if (c.sensors) {
      const SensorSettings& m = *c.sensors;
      if (m.pitch > 0) st.insert("pitch", m.pitch);
      st.insert("membership", m.rule == SensorMembership::kWhole ? "whole" : "centre");
      if (m.every > 0) st.insert("every", static_cast<std::int64_t>(m.every));
      st.insert("peak_threshold", m.detect.peak_threshold);
      st.insert("smoothing", m.detect.smoothing);
      st.insert("prominence", m.detect.prominence);
      st.insert("cw_range_R", toml::array{m.cw_range[0], m.cw_range[1]});
      st.insert("cp_range_R", toml::array{m.cp_range[0], m.cp_range[1]});
      if (m.paper_interval_s > 0) st.insert("paper_interval", m.paper_interval_s);
      if (!m.series_x_R.empty()) {
        toml::array xs;
        for (double x : m.series_x_R) xs.push_back(x);
        st.insert("series_x_R", xs);
        st.insert("series_every", m.series_every);
      }
    }
    root.insert("sensors", st);
  }
  if (c.post) {
    toml::table pt{{"frame", c.post->axes == PostAxes::kAuthors ? "authors" : "sid"}};
    if (c.post->every > 0) pt.insert("every", static_cast<std::int64_t>(c.post->every));
    root.insert("post", pt);
  }
  std::ostringstream o;
  o << "# sid effective configuration (defaults filled in), from " << c.path << "\n"
    << toml::toml_formatter{root} << "\n";
  return o.str();
}

}  // namespace sid
