// Strict configuration: every bad input is an error naming file, line and key (issue 2, item 5).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/time_step.h"
#include "io/config.h"
#include "io/config_schema.h"
#include "support/base_case.h"

using namespace sid;

namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sid_config_tests";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

const char* kValid = R"([domain]
length = 0.05
width = 0.02
height = 0.05
[[species]]
name = "base"
[generate]
count = 10
[run]
steps = 10
)";

std::string error_of(const std::string& name, const std::string& text) {
  try {
    load_config(write_config(name, text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Config, ValidFileLoadsWithDefaults) {
  RunConfig c = load_config(write_config("valid.toml", kValid));
  EXPECT_EQ(c.steps, 10u);
  EXPECT_DOUBLE_EQ(c.sim.dt, 1e-6);
  ASSERT_EQ(c.species.size(), 1u);
  EXPECT_DOUBLE_EQ(c.species[0].youngs_modulus, 5e6);
  EXPECT_DOUBLE_EQ(c.interaction.restitution, 0.55);
  EXPECT_TRUE(c.sim.domain.periodic[1]);
  EXPECT_EQ(c.sim.walls, (std::vector<std::string>{"xlo", "xhi", "zlo"}));
  EXPECT_DOUBLE_EQ(c.sim.gravity.z(), -1.625);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  std::string t = kValid;
  t.replace(t.find("count = 10"), 10, "count = 10\ncolour = 3");
  const std::string e = error_of("unknown.toml", t);
  EXPECT_NE(e.find("unknown.toml:9"), std::string::npos) << e;
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(Config, UnknownTableIsAnError) {
  const std::string e = error_of("table.toml", std::string(kValid) + "[pistn]\nspeed = 1\n");
  EXPECT_NE(e.find("pistn"), std::string::npos) << e;
}

TEST(Config, MissingRequiredValue) {
  std::string t = kValid;
  t.replace(t.find("steps = 10"), 10, "timestep = 1e-7");
  const std::string e = error_of("missing.toml", t);
  EXPECT_NE(e.find("[run] steps"), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesExpectedType) {
  std::string t = kValid;
  t.replace(t.find("steps = 10"), 10, "steps = \"ten\"");
  const std::string e = error_of("type.toml", t);
  EXPECT_NE(e.find("type.toml:10"), std::string::npos) << e;
  EXPECT_NE(e.find("expected an integer"), std::string::npos) << e;
}

TEST(Config, NonPhysicalValuesAreRejected) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name = \"base\"", "name = \"base\"\nradius = -1e-3"},
      {"name = \"base\"", "name = \"base\"\npoisson_ratio = 0.5"},
      {"name = \"base\"", "name = \"base\"\nyoungs_modulus = 0"},
      {"[run]", "[interaction]\nrestitution = 0.05\n[run]"},
      {"[run]", "[interaction]\nrestitution = 1.2\n[run]"},
      {"[run]", "[interaction]\nfriction = -1\n[run]"},
      {"steps = 10", "steps = 10\ntimestep = -1e-6"},
  };
  for (const auto& [from, to] : cases) {
    std::string t = kValid;
    t.replace(t.find(from), from.size(), to);
    const std::string e = error_of("phys.toml", t);
    EXPECT_FALSE(e.empty()) << "accepted: " << to;
    EXPECT_NE(e.find("phys.toml:"), std::string::npos) << e;
  }
}

TEST(Config, TimestepAboveTwoPercentOfContactTimeIsAnError) {
  RunConfig c = load_config(write_config("dt.toml", kValid));
  MaterialTable mt(c.species, c.interaction);
  // Base pair at 10 m/s: tau_c = 2.168e-4 s (PHYSICS.md V2); 2 % is 4.3e-6 s.
  c.sim.dt = 5e-6;
  EXPECT_THROW(check_timestep(c, mt, 1.25e-3, 10.0), ConfigError);
  c.sim.dt = 1e-6;
  EXPECT_TRUE(check_timestep(c, mt, 1.25e-3, 10.0).empty());
  // The wall contact (R* = R, m* = m) is the shortest at 10 m/s: 2.49e-4 s... the pair 2.17e-4 s is
  // shorter, so 1 % of it (2.17e-6) warns and 2 % errors.
  c.sim.dt = 3e-6;
  EXPECT_NE(check_timestep(c, mt, 1.25e-3, 10.0).find("warning"), std::string::npos);
}

TEST(Config, TimestepBoundIsTheShortestContactOfTheRun) {
  RunConfig c = load_config(write_config("dt_bound.toml", kValid));
  MaterialTable mt(c.species, c.interaction);
  // PHYSICS.md V2: the base pair at 10 m/s lasts 2.168040e-4 s, shorter than the wall contact (2.49e-4 s).
  EXPECT_NEAR(min_hertz_contact_time(mt, 1.25e-3, 0, 10.0), 2.168040e-4, 2e-9);
}

TEST(Config, SchemaDocumentsEveryTable) {
  const std::string s = schema_text();
  for (const char* t : {"[domain]", "[[species]]", "[interaction]", "[run]", "[generate]", "[[set]]"})
    EXPECT_NE(s.find(t), std::string::npos) << t;
  for (const auto& e : config_schema()) {
    EXPECT_FALSE(e.unit.empty()) << e.key;
    EXPECT_FALSE(e.meaning.empty()) << e.key;
  }
}

TEST(Config, EchoRoundTripsThroughTheParser) {
  RunConfig c = load_config(write_config("echo_src.toml", kValid));
  const std::string echo = config_echo(c);
  RunConfig d = load_config(write_config("echo.toml", echo));
  EXPECT_EQ(d.steps, c.steps);
  EXPECT_DOUBLE_EQ(d.sim.dt, c.sim.dt);
  EXPECT_DOUBLE_EQ(d.interaction.rolling_friction, c.interaction.rolling_friction);
  EXPECT_EQ(d.sim.walls, c.sim.walls);
}

TEST(Config, HistoryModeDefaultsToContactAndRoundTrips) {
  EXPECT_EQ(load_config(write_config("hist0.toml", kValid)).interaction.history, HistoryMode::kContact);
  const std::string t = std::string(kValid) + "[interaction]\nhistory = \"liggghts\"\n";
  RunConfig c = load_config(write_config("hist1.toml", t));
  EXPECT_EQ(c.interaction.history, HistoryMode::kLiggghts);
  RunConfig d = load_config(write_config("hist1_echo.toml", config_echo(c)));
  EXPECT_EQ(d.interaction.history, HistoryMode::kLiggghts);
  const std::string e =
      error_of("hist2.toml", std::string(kValid) + "[interaction]\nhistory = \"forever\"\n");
  EXPECT_NE(e.find("hist2.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("[interaction] history"), std::string::npos) << e;
  EXPECT_NE(e.find("\"contact\""), std::string::npos) << e;
}

// `sid schema` must say what the code does: the stated defaults of the material keys are the structs'.
TEST(Config, SchemaDefaultsMatchTheCode) {
  const InteractionParams ip;
  const Species sp;
  const std::pair<const char*, double> interaction[] = {
      {"restitution", ip.restitution},
      {"friction", ip.friction},
      {"rolling_friction", ip.rolling_friction},
      {"rolling_damping", ip.rolling_damping},
      {"cohesion_energy_density", ip.cohesion_energy_density}};
  for (const auto& [key, value] : interaction) {
    const SchemaEntry* e = find_schema("interaction", key);
    ASSERT_NE(e, nullptr) << key;
    EXPECT_DOUBLE_EQ(std::stod(e->fallback), value) << key;
  }
  const std::pair<const char*, double> species[] = {{"radius", sp.radius},
                                                    {"density", sp.density},
                                                    {"youngs_modulus", sp.youngs_modulus},
                                                    {"poisson_ratio", sp.poisson_ratio}};
  for (const auto& [key, value] : species) {
    const SchemaEntry* e = find_schema("species", key);
    ASSERT_NE(e, nullptr) << key;
    EXPECT_DOUBLE_EQ(std::stod(e->fallback), value) << key;
  }
  EXPECT_NE(find_schema("prepare", "fill_speed_at_base_radius")->fallback.find("medium 0.5"),
            std::string::npos);
}

// Long keys and units never run into the next column: every "default:" starts at the same column.
TEST(Config, SchemaColumnsAreAligned) {
  std::istringstream in(schema_text());
  std::string line;
  std::size_t col = std::string::npos;
  int rows = 0;
  while (std::getline(in, line)) {
    const std::size_t at = line.find("default: ");
    if (at == std::string::npos) continue;
    if (col == std::string::npos) col = at;
    EXPECT_EQ(at, col) << line;
    EXPECT_EQ(line[at - 1], ' ') << line;
    ++rows;
  }
  EXPECT_GT(rows, 50);
}
