#include "io/campaign_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <sstream>

#include "io/config.h"
#include "io/config_schema.h"

namespace sid {

namespace fs = std::filesystem;

namespace {

std::string at(const std::string& file, const toml::node& n) {
  return file + ":" + std::to_string(n.source().begin.line);
}

// Every key of a table must be one of `allowed`.
void only_keys(const std::string& file, const toml::table& t, const std::string& name,
               const std::set<std::string>& allowed) {
  for (const auto& [k, v] : t)
    if (!allowed.count(std::string(k.str())))
      throw ConfigError(at(file, v) + ": [" + name + "] " + std::string(k.str()) + ": unknown key");
}

std::string need_string(const std::string& file, const toml::table& t, const std::string& name,
                        const std::string& key) {
  const toml::node* n = t.get(key);
  if (!n) throw ConfigError(file + ": [" + name + "] " + key + ": required");
  if (!n->is_string()) throw ConfigError(at(file, *n) + ": [" + name + "] " + key + ": expected a string");
  return n->value<std::string>().value();
}

// The TOML text of a swept value; floats in their shortest exact form (5e7, 0.1), not 17 digits.
std::string value_text(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, f->get());
    std::string s(buf, r.ptr);
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a float in TOML
    return s;
  }
  if (const toml::array* a = n.as_array()) {
    std::string s = "[";
    for (std::size_t k = 0; k < a->size(); ++k) s += (k ? ", " : "") + value_text((*a)[k]);
    return s + "]";
  }
  std::ostringstream o;
  n.visit([&](const auto& v) { o << toml::toml_formatter{v}; });
  return o.str();
}

// "species.0.youngs_modulus" or "impact.v0" must name a key of `sid schema`.
void check_swept_key(const std::string& file, const toml::node& n, const std::string& key) {
  const std::vector<std::string> p = split_key(key);
  const bool indexed =
      p.size() == 3 && !p[1].empty() && p[1].find_first_not_of("0123456789") == std::string::npos;
  const bool ok = (p.size() == 2 || indexed) && find_schema(p.front(), p.back()) != nullptr &&
                  (p.front() == "species") == indexed;
  if (!ok)
    throw ConfigError(at(file, n) + ": [[sweep]] " + key +
                      ": not a configuration key (a dotted `table.key` of `sid schema`; [[species]] keys as "
                      "species.N.key)");
}

std::vector<KeyValues> swept_lists(const std::string& file, const toml::node& n, const char* what) {
  const toml::table* t = n.as_table();
  if (!t) throw ConfigError(at(file, n) + ": [[sweep]] " + what + ": expected a table of lists");
  std::vector<KeyValues> out;
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    check_swept_key(file, v, key);
    const toml::array* a = v.as_array();
    if (!a || a->empty())
      throw ConfigError(at(file, v) + ": [[sweep]] " + what + " " + key + ": expected a non-empty list");
    KeyValues kv{key, {}};
    for (const toml::node& e : *a) kv.second.push_back(value_text(e));
    out.push_back(std::move(kv));
  }
  return out;
}

void read_sweeps(const std::string& file, const toml::node* n, CampaignSpec& c) {
  if (!n) return;
  const toml::array* blocks = n->as_array();
  if (!blocks || !blocks->is_array_of_tables())
    throw ConfigError(at(file, *n) + ": sweep: expected [[sweep]] tables");
  for (const toml::node& b : *blocks) {
    const toml::table& t = *b.as_table();
    only_keys(file, t, "sweep", {"product", "zip"});
    SweepBlock s;
    s.line = static_cast<int>(t.source().begin.line);
    if (const toml::node* p = t.get("product")) s.product = swept_lists(file, *p, "product");
    if (const toml::node* z = t.get("zip")) s.zip = swept_lists(file, *z, "zip");
    if (s.product.empty() && s.zip.empty())
      throw ConfigError(at(file, b) + ": [[sweep]]: give a product and/or a zip table of lists");
    try {
      expand_sweeps({s});  // a zip of unequal lengths, reported at its line
    } catch (const SweepError& e) {
      throw ConfigError(file + ":" + std::to_string(s.line) + ": " + e.what());
    }
    c.sweeps.push_back(std::move(s));
  }
}

void read_slurm(const std::string& file, const toml::table* t, SlurmSettings& s) {
  if (!t) return;
  only_keys(file, *t, "slurm", {"partition", "account", "time", "prepare_time", "signal_seconds", "options"});
  if (t->get("partition")) s.partition = need_string(file, *t, "slurm", "partition");
  if (t->get("account")) s.account = need_string(file, *t, "slurm", "account");
  if (t->get("time")) s.time = need_string(file, *t, "slurm", "time");
  if (t->get("prepare_time")) s.prepare_time = need_string(file, *t, "slurm", "prepare_time");
  if (const toml::node* n = t->get("signal_seconds")) {
    if (!n->is_integer() || n->value<int>().value() < 10)
      throw ConfigError(at(file, *n) + ": [slurm] signal_seconds: expected an integer >= 10");
    s.signal_seconds = n->value<int>().value();
  }
  if (const toml::node* n = t->get("options")) {
    const toml::array* a = n->as_array();
    if (!a || !a->is_homogeneous(toml::node_type::string))
      throw ConfigError(at(file, *n) + ": [slurm] options: expected a list of strings");
    for (const toml::node& e : *a) s.options.push_back(e.value<std::string>().value());
  }
}

void read_cadence(const std::string& file, const toml::table* t, CampaignSpec& c) {
  if (!t) return;
  const std::vector<std::string>& keys = cadence_keys();
  for (const auto& [k, v] : *t) {
    const std::string key(k.str());
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string list;
      for (const std::string& x : keys) list += (list.empty() ? "" : ", ") + x;
      throw ConfigError(at(file, v) + ": [cadence] " + key + ": not an output interval (one of " + list +
                        ")");
    }
    if (!v.is_integer() || v.value<std::int64_t>().value() < 1)
      throw ConfigError(at(file, v) + ": [cadence] " + key + ": expected a whole number of steps >= 1");
    c.cadence.emplace_back(key, static_cast<std::uint64_t>(v.value<std::int64_t>().value()));
  }
}

std::string existing(const std::string& file, const std::string& base, const std::string& key) {
  const fs::path p = fs::absolute(fs::path(file).parent_path() / base).lexically_normal();
  if (!fs::exists(p)) throw ConfigError(file + ": [campaign] " + key + ": file not found: " + p.string());
  return p.string();
}

void read_campaign_table(const std::string& file, const toml::table& t, CampaignSpec& c) {
  only_keys(file, t, "campaign", {"name", "run", "bed", "ranks", "preparation", "rate"});
  c.name = need_string(file, t, "campaign", "name");
  if (c.name.empty() || c.name.find_first_of("/ \t") != std::string::npos)
    throw ConfigError(at(file, *t.get("name")) +
                      ": [campaign] name: a non-empty word (it names a directory)");
  c.run = existing(file, need_string(file, t, "campaign", "run"), "run");
  c.bed = existing(file, need_string(file, t, "campaign", "bed"), "bed");
  if (const toml::node* n = t.get("ranks")) {
    if (!n->is_integer() || n->value<int>().value() < 1)
      throw ConfigError(at(file, *n) + ": [campaign] ranks: expected an integer >= 1");
    c.ranks = n->value<int>().value();
  }
  if (t.get("preparation")) {
    const std::string p = need_string(file, t, "campaign", "preparation");
    if (p != "resettle" && p != "repour")
      throw ConfigError(at(file, *t.get("preparation")) +
                        ": [campaign] preparation: resettle or repour, got " + p);
    c.preparation = p == "resettle" ? Preparation::kResettle : Preparation::kRepour;
  }
  if (const toml::node* n = t.get("rate")) {
    const auto v = n->value<double>();
    if (!v || !(*v > 0)) throw ConfigError(at(file, *n) + ": [campaign] rate: expected a positive number");
    c.rate = *v;
  }
}

}  // namespace

CampaignSpec load_campaign(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ConfigError(path + ":" + std::to_string(e.source().begin.line) +
                      ": TOML syntax error: " + std::string(e.description()));
  }
  CampaignSpec c;
  c.path = path;
  only_keys(path, root, "campaign file", {"campaign", "slurm", "sweep", "cadence"});
  const toml::table* t = root["campaign"].as_table();
  if (!t) throw ConfigError(path + ": [campaign] table required (name, run, bed)");
  read_campaign_table(path, *t, c);
  read_slurm(path, root["slurm"].as_table(), c.slurm);
  read_sweeps(path, root.get("sweep"), c);
  read_cadence(path, root["cadence"].as_table(), c);
  for (const SweepBlock& b : c.sweeps)  // a swept interval and a scaled one would fight over the key
    for (const auto* lists : {&b.product, &b.zip})
      for (const auto& kv : *lists)
        for (const auto& [key, steps] : c.cadence)
          if (kv.first == key)
            throw ConfigError(path + ":" + std::to_string(b.line) + ": " + key +
                              " is both swept and in [cadence]: give it in one place");
  return c;
}

const std::vector<std::string>& cadence_keys() {
  static const std::vector<std::string> keys = {"run.dump_every",       "run.snapshot_every",
                                                "run.checkpoint_every", "run.thermo_every",
                                                "post.every",           "sensors.every"};
  return keys;
}

namespace {

// The table a dotted key lives in, made if missing; [[species]] entries must exist in the base file.
toml::table& table_for(toml::table& root, const std::vector<std::string>& p, const std::string& base) {
  if (p.size() == 2) {
    if (!root.get(p[0])) root.insert(p[0], toml::table{});
    if (toml::table* t = root.get(p[0])->as_table()) return *t;
    throw ConfigError(base + ": " + p[0] + " is not a table");
  }
  toml::array* a = root.get(p[0]) ? root.get(p[0])->as_array() : nullptr;
  const std::size_t k = std::stoul(p[1]);
  if (!a || k >= a->size() || !(*a)[k].as_table())
    throw ConfigError(base + ": the campaign sets " + p[0] + "." + p[1] + "." + p[2] +
                      " but the file has no [[" + p[0] + "]] number " + p[1] + " (counted from 0)");
  return *(*a)[k].as_table();
}

void put(toml::table& root, const Assignment& a, const std::string& base) {
  const std::vector<std::string> p = split_key(a.key);
  toml::table parsed = toml::parse("v = " + a.value);
  toml::table& t = table_for(root, p, base);
  parsed.get("v")->visit([&](const auto& v) { t.insert_or_assign(p.back(), v); });
}

void absolute_path(toml::table& root, const char* table, const char* key, const fs::path& dir) {
  toml::table* t = root[table].as_table();
  if (!t || !t->get(key) || !t->get(key)->is_string()) return;
  const fs::path p = t->get(key)->value<std::string>().value();
  if (p.is_relative()) t->insert_or_assign(key, (dir / p).lexically_normal().string());
}

}  // namespace

std::string configured_toml(const std::string& base, const RunPoint& assign, const RunPoint& overrides) {
  toml::table root;
  try {
    root = toml::parse_file(base);
  } catch (const toml::parse_error& e) {
    throw ConfigError(base + ":" + std::to_string(e.source().begin.line) +
                      ": TOML syntax error: " + std::string(e.description()));
  }
  const fs::path dir = fs::absolute(base).parent_path();
  absolute_path(root, "run", "initial", dir);
  absolute_path(root, "prepare", "from", dir);
  for (const Assignment& a : assign) put(root, a, base);
  for (const Assignment& a : overrides) put(root, a, base);
  std::ostringstream o;
  o << root << "\n";
  return o.str();
}

namespace {

// Gravity as its magnitude along -z (a number g, or [0, 0, -g]); -1 for any other vector.
double gravity_magnitude(const toml::node& n) {
  if (auto v = n.value<double>()) return std::abs(*v);
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3 || (*a)[0].value_or(1.0) != 0 || (*a)[1].value_or(1.0) != 0) return -1;
  return std::abs((*a)[2].value_or(0.0));
}

bool same_value(const toml::node& x, const toml::node& y) {
  const auto nx = x.value<double>(), ny = y.value<double>();
  if (nx && ny && (x.is_number() && y.is_number()))
    return std::abs(*nx - *ny) <= 1e-12 * std::max(std::abs(*nx), std::abs(*ny));
  const toml::array *ax = x.as_array(), *ay = y.as_array();
  if (ax && ay) {
    if (ax->size() != ay->size()) return false;
    for (std::size_t k = 0; k < ax->size(); ++k)
      if (!same_value((*ax)[k], (*ay)[k])) return false;
    return true;
  }
  if (x.is_string() && y.is_string()) return x.value<std::string>() == y.value<std::string>();
  return false;
}

}  // namespace

std::function<bool(const Assignment&)> base_value_test(const std::string& base) {
  auto root = std::make_shared<toml::table>(toml::parse_file(base));
  return [root](const Assignment& a) {
    const std::vector<std::string> p = split_key(a.key);
    const toml::table parsed = toml::parse("v = " + a.value);
    const toml::node& want = *parsed.get("v");
    const toml::node* have =
        p.size() == 3 ? (*root)[p[0]][std::stoul(p[1])][p[2]].node() : (*root)[p[0]][p[1]].node();
    toml::table fallback;
    if (!have) {
      const SchemaEntry* e = find_schema(p.front(), p.back());
      if (!e) return false;
      if (e->type == "string") return want.value<std::string>() == e->fallback;
      try {
        fallback = toml::parse("v = " + e->fallback);
      } catch (const toml::parse_error&) {
        return false;  // a described default ("from the preset"): not a value to compare
      }
      have = fallback.get("v");
    }
    if (a.key == "domain.gravity") return gravity_magnitude(*have) == gravity_magnitude(want);
    return same_value(*have, want);
  };
}

ConfigFigures config_figures(const std::string& toml_text) {
  const toml::table t = toml::parse(toml_text);
  ConfigFigures f;
  if (const toml::array* s = t["prepare"]["size_in_radii"].as_array())
    for (std::size_t k = 0; k < 3 && k < s->size(); ++k)
      f.size_R[k] = (*s)[k].value<double>().value_or(f.size_R[k]);
  f.preset = t["prepare"]["preset"].value_or(f.preset);
  f.radius = t["species"][0]["radius"].value_or(f.radius);
  if (const toml::array* g = t["domain"]["gravity"].as_array(); g && g->size() == 3)
    f.g = std::abs((*g)[2].value_or(-f.g));
  else
    f.g = std::abs(t["domain"]["gravity"].value_or(f.g));
  const char* axes[3] = {"length", "width", "height"};
  for (int k = 0; k < 3; ++k) f.size_m[k] = t["domain"][axes[k]].value_or(0.0);
  f.youngs_modulus = t["species"][0]["youngs_modulus"].value_or(f.youngs_modulus);
  f.poisson_ratio = t["species"][0]["poisson_ratio"].value_or(f.poisson_ratio);
  f.density = t["species"][0]["density"].value_or(f.density);
  if (const toml::array* sp = t["species"].as_array())
    for (const toml::node& e : *sp)
      if (const toml::table* st = e.as_table()) f.radii.push_back((*st)["radius"].value_or(1.25e-3));
  if (const toml::array* fr = t["prepare"]["fractions"].as_array())
    for (const toml::node& e : *fr) f.fractions.push_back(e.value<double>().value_or(0.0));
  f.pitch = t["sensors"]["pitch"].value_or(0.0);
  f.dt = t["run"]["timestep"].value_or(f.dt);
  f.steps = t["run"]["steps"].value_or<std::uint64_t>(0);
  f.dump_every = t["run"]["dump_every"].value_or<std::uint64_t>(0);
  f.checkpoint_keep = t["run"]["checkpoint_keep"].value_or(f.checkpoint_keep);
  f.checkpoint_every = t["run"]["checkpoint_every"].value_or<std::uint64_t>(0);
  f.v0 = t["impact"]["v0"].value_or(f.v0);
  f.max_time = t["impact"]["max_time"].value_or(0.0);
  return f;
}

}  // namespace sid
