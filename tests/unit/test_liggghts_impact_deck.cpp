// in.impact's commands from an [impact] table: the raft, strip, density ratio per type, spins, sampling and
// end step as the config states them (the full run against sid is the liggghts.impact regression test).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/material_table.h"
#include "io/config.h"
#include "io/liggghts_impact_deck.h"

using namespace sid;

namespace {

RunConfig config_of(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "sid_impact_deck_tests";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bed.data")
      << "LIGGGHTS data\n\n1 atoms\n2 atom types\n\n0.1 0.3 xlo xhi\n0 0.01 ylo yhi\n"
         "-0.01 0.015 zlo zhi\n\nAtoms\n\n1 1 0.002 2500 0.15 0.005 0\n";
  const auto p = dir / "impact.toml";
  std::ofstream(p) << text;
  return load_config(p.string());
}

const char* kTwoSpecies = R"([domain]
length = 0.2
width = 0.01
height = 0.025
origin = [0.1, 0, -0.01]
[[species]]
name = "base"
radius = 1e-3
density = 2500
[[species]]
name = "heavy"
radius = 1.5e-3
density = 4000
[run]
initial = "bed.data"
steps = 500
[impact]
v0 = 7.5
density_ratio = 3
keep_spins = false
[sensors]
every = 7
)";

bool has_line(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos;
}

}  // namespace

TEST(LiggghtsImpactDeck, TheConfigsRaftStripDensitiesAndSampling) {
  const RunConfig cfg = config_of(kTwoSpecies);
  const Simulation sim(cfg.sim, MaterialTable(cfg.species, cfg.interaction));
  const LiggghtsImpactDeck deck = liggghts_impact_deck(cfg, sim);
  EXPECT_DOUBLE_EQ(deck.v0, 7.5);
  EXPECT_DOUBLE_EQ(deck.strip_x, 0.1 + 2e-3);     // x_lo + 2 R of the first species
  EXPECT_DOUBLE_EQ(deck.raft_z, -0.01 + 1.6e-3);  // z_lo + 1.6 R
  ASSERT_EQ(deck.strip_density.size(), 2u);
  EXPECT_DOUBLE_EQ(deck.strip_density[0], 7500);
  EXPECT_DOUBLE_EQ(deck.strip_density[1], 12000);
  EXPECT_FALSE(deck.keep_spins);
  EXPECT_EQ(deck.dump_every, 7u);
  EXPECT_EQ(deck.end_step, 500u);  // [run] steps comes before the 3 L / v0 time limit
}

TEST(LiggghtsImpactDeck, CommandsInSidsOrder) {
  LiggghtsImpactDeck d;
  d.v0 = 7.5, d.strip_x = 0.0025, d.raft_z = 0.002, d.strip_density = {7500, 12000};
  d.keep_spins = false, d.frozen_group_exists = false, d.start_step = 40, d.dump_every = 7, d.end_step = 500;
  const std::string t = liggghts_impact_commands(d);
  for (const char* line :
       {"reset_timestep 40", "group frozen region sid_raft", "fix freezer frozen freeze",
        "velocity pistons set 7.5 0 0 units box", "set group sid_strip1 density 7500",
        "set group sid_strip2 density 12000", "dump_modify dmp first yes", "dump_modify dmp_local first yes",
        "variable end_step index 500", "run ${end_step} upto"})
    EXPECT_TRUE(has_line(t, line)) << line << "\n" << t;
  // The start step comes first; the raft and strip are chosen on the positions after it, velocities last.
  EXPECT_LT(t.find("\nrun 1\n"), t.find("group frozen region"));
  EXPECT_LT(t.find("group frozen region"), t.find("velocity frozen set 0 0 0"));
  EXPECT_LT(t.find("velocity frozen set 0 0 0"), t.find("velocity pistons set"));
  EXPECT_LT(t.find("velocity pistons set"), t.find("dump dmp all custom 7 post/dump*.post"));
  // With the state's frozen group already fixed, only one fix freeze (LIGGGHTS allows one).
  d.frozen_group_exists = true, d.keep_spins = true, d.strip_density.clear();
  const std::string u = liggghts_impact_commands(d);
  EXPECT_EQ(u.find("fix freezer"), std::string::npos);
  EXPECT_EQ(u.find("spins zeroed"), std::string::npos);
  EXPECT_EQ(u.find("density"), std::string::npos);
}
