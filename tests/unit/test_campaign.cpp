// Campaigns: sweep expansion (products, zips, blocks), bed sharing (pour / re-settle), the task state
// machine, the cost formulas, and the campaign file and generated configs (io/campaign_file.h).
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "campaign/campaign_cost.h"
#include "campaign/campaign_plan.h"
#include "campaign/sweep.h"
#include "campaign/task_state.h"
#include "io/campaign_file.h"
#include "io/config.h"

using namespace sid;

namespace {
std::string values(const RunPoint& p) {
  std::string s;
  for (const Assignment& a : p) s += a.key + "=" + a.value + ";";
  return s;
}
}  // namespace

TEST(CampaignSweep, ProductVariesTheLastKeyFastestThenTheZip) {
  SweepBlock b;
  b.product = {{"impact.v0", {"1", "2"}}, {"interaction.friction", {"0.1", "0.2", "0.3"}}};
  b.zip = {{"species.0.youngs_modulus", {"5e6", "5e7"}}, {"run.timestep", {"1e-6", "5e-7"}}};
  const std::vector<RunPoint> runs = expand_sweeps({b});
  ASSERT_EQ(runs.size(), 2u * 3u * 2u);
  EXPECT_EQ(values(runs[0]),
            "impact.v0=1;interaction.friction=0.1;species.0.youngs_modulus=5e6;run.timestep=1e-6;");
  EXPECT_EQ(values(runs[1]),
            "impact.v0=1;interaction.friction=0.1;species.0.youngs_modulus=5e7;run.timestep=5e-7;");
  EXPECT_EQ(values(runs[2]),
            "impact.v0=1;interaction.friction=0.2;species.0.youngs_modulus=5e6;run.timestep=1e-6;");
  EXPECT_EQ(values(runs[11]),
            "impact.v0=2;interaction.friction=0.3;species.0.youngs_modulus=5e7;run.timestep=5e-7;");
}

TEST(CampaignSweep, BlocksFollowEachOtherAndNoBlockIsTheBaseRun) {
  SweepBlock a, b;
  a.product = {{"impact.v0", {"4", "8"}}};
  b.zip = {{"interaction.friction", {"0.5"}}, {"impact.v0", {"6"}}};
  const std::vector<RunPoint> runs = expand_sweeps({a, b});
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(values(runs[2]), "interaction.friction=0.5;impact.v0=6;");
  const std::vector<RunPoint> base = expand_sweeps({});
  ASSERT_EQ(base.size(), 1u);
  EXPECT_TRUE(base[0].empty());
}

TEST(CampaignSweep, UnequalZipsAndEmptyListsAreErrors) {
  SweepBlock z;
  z.line = 7;
  z.zip = {{"impact.v0", {"1", "2"}}, {"interaction.friction", {"0.1"}}};
  EXPECT_THROW(expand_sweeps({z}), SweepError);
  SweepBlock e;
  e.product = {{"impact.v0", {}}};
  EXPECT_THROW(expand_sweeps({e}), SweepError);
}

TEST(CampaignSweep, KeyRoles) {
  EXPECT_EQ(key_role("impact.v0"), KeyRole::kRun);
  EXPECT_EQ(key_role("sensors.pitch"), KeyRole::kRun);
  EXPECT_EQ(key_role("interaction.friction"), KeyRole::kMaterial);
  EXPECT_EQ(key_role("species.0.youngs_modulus"), KeyRole::kMaterial);
  EXPECT_EQ(key_role("domain.gravity"), KeyRole::kMaterial);
  EXPECT_EQ(key_role("species.0.radius"), KeyRole::kPour);
  EXPECT_EQ(key_role("prepare.preset"), KeyRole::kPour);
}

TEST(CampaignPlan, ImpactKeysShareOneBedMaterialsResettleFromIt) {
  SweepBlock v, mu;
  v.product = {{"impact.v0", {"4", "8", "16"}}};
  mu.product = {{"interaction.friction", {"0.5", "1.5"}}, {"impact.v0", {"4", "8"}}};
  const CampaignPlan p = plan_campaign(expand_sweeps({v, mu}), Preparation::kResettle);
  ASSERT_EQ(p.beds.size(), 3u);  // the poured bed and one re-settled bed per friction
  EXPECT_EQ(p.beds[0].parent, -1);
  EXPECT_TRUE(p.beds[0].assignments.empty());
  EXPECT_EQ(p.beds[1].parent, 0);
  EXPECT_EQ(p.beds[2].parent, 0);
  ASSERT_EQ(p.runs.size(), 7u);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(p.runs[r].bed, 0);
  EXPECT_EQ(p.runs[3].bed, p.runs[4].bed);  // same friction, other v0: the same bed
  EXPECT_NE(p.runs[4].bed, p.runs[5].bed);
  EXPECT_EQ(p.runs[0].id, "run000");
  EXPECT_EQ(p.beds[2].id, "bed02");
  EXPECT_EQ(values(p.beds[p.runs[5].bed].assignments), "interaction.friction=1.5;");
}

TEST(CampaignPlan, RepourAndNewRadiiPourTheirOwnBeds) {
  SweepBlock mu;
  mu.product = {{"interaction.friction", {"0.5", "1.5"}}};
  const CampaignPlan rp = plan_campaign(expand_sweeps({mu}), Preparation::kRepour);
  ASSERT_EQ(rp.beds.size(), 2u);  // no run uses the base bed: it is not made
  EXPECT_EQ(rp.beds[0].parent, -1);
  EXPECT_EQ(rp.beds[1].parent, -1);
  SweepBlock r;
  r.product = {{"species.0.radius", {"0.5e-3", "2e-3"}}};
  const CampaignPlan rr = plan_campaign(expand_sweeps({r}), Preparation::kResettle);
  ASSERT_EQ(rr.beds.size(), 2u);
  EXPECT_EQ(rr.beds[0].parent, -1);
  // The radius reaches the run too (the piston strip is 2 R wide); [prepare] keys only the bed.
  EXPECT_EQ(values(run_assignments(rr.runs[0].point)), "species.0.radius=0.5e-3;");
  EXPECT_TRUE(run_assignments({{"prepare.preset", "\"loose\""}}).empty());
}

TEST(CampaignPlan, AMaterialOnANewChannelResettlesThatChannelsPour) {
  // The paper's density sweep at each phi0: every preset poured once with the base material, each density
  // re-settled from its preset's pour; the lunar-like grain: the R = 125 um pour re-settled with E and rho.
  SweepBlock rho, lunar;
  rho.product = {{"prepare.preset", {"\"loose\"", "\"compact\""}}, {"species.0.density", {"800", "25000"}}};
  lunar.zip = {{"species.0.radius", {"1.25e-4"}}, {"species.0.youngs_modulus", {"5e8"}}};
  const CampaignPlan p = plan_campaign(expand_sweeps({rho, lunar}), Preparation::kResettle);
  ASSERT_EQ(p.runs.size(), 5u);
  ASSERT_EQ(p.beds.size(), 8u);  // 2 pours + 4 re-settled, the R pour + its re-settle
  EXPECT_EQ(values(p.beds[0].assignments), "prepare.preset=\"loose\";");
  EXPECT_EQ(p.beds[0].parent, -1);
  EXPECT_EQ(p.beds[p.runs[0].bed].parent, 0);
  EXPECT_EQ(p.beds[p.runs[1].bed].parent, 0);
  EXPECT_EQ(values(p.beds[p.runs[1].bed].assignments), "prepare.preset=\"loose\";species.0.density=25000;");
  const int compact = p.beds[p.runs[2].bed].parent;
  EXPECT_EQ(values(p.beds[compact].assignments), "prepare.preset=\"compact\";");
  EXPECT_EQ(p.beds[p.runs[3].bed].parent, compact);
  const BedPlan& moon = p.beds[p.runs[4].bed];
  ASSERT_GE(moon.parent, 0);
  EXPECT_EQ(values(p.beds[moon.parent].assignments), "species.0.radius=1.25e-4;");
  EXPECT_EQ(p.beds[moon.parent].parent, -1);
  for (const BedPlan& b : p.beds) EXPECT_TRUE(b.parent < 0 || p.beds[b.parent].parent < 0);  // one level
  // Repour: every material its own pour.
  const CampaignPlan r = plan_campaign(expand_sweeps({rho}), Preparation::kRepour);
  EXPECT_EQ(r.beds.size(), 4u);
  for (const BedPlan& b : r.beds) EXPECT_EQ(b.parent, -1);
}

TEST(CampaignTaskState, ExitCodesAndWhatSubmitDoesNext) {
  EXPECT_EQ(state_after_exit(0), TaskState::kDone);
  EXPECT_EQ(state_after_exit(75), TaskState::kCut);
  EXPECT_EQ(state_after_exit(2), TaskState::kFailed);
  EXPECT_EQ(state_after_exit(137), TaskState::kFailed);
  EXPECT_EQ(next_action(TaskState::kDone, true), TaskAction::kSkip);
  EXPECT_EQ(next_action(TaskState::kRunning, false), TaskAction::kSkip);
  EXPECT_EQ(next_action(TaskState::kQueued, false), TaskAction::kSkip);
  EXPECT_EQ(next_action(TaskState::kRequeued, true), TaskAction::kSkip);
  EXPECT_EQ(next_action(TaskState::kCut, true), TaskAction::kResume);
  EXPECT_EQ(next_action(TaskState::kFailed, false), TaskAction::kStart);
  EXPECT_EQ(next_action(TaskState::kPending, false), TaskAction::kStart);
  for (TaskState s : {TaskState::kPending, TaskState::kQueued, TaskState::kRunning, TaskState::kRequeued,
                      TaskState::kCut, TaskState::kDone, TaskState::kFailed})
    EXPECT_EQ(task_state_from_string(to_string(s)), s);
}

TEST(CampaignTaskState, TheRecordCheckedAgainstFilesAndClaimant) {
  TaskFacts f;
  f.recorded = TaskState::kRunning;
  f.claimant = Liveness::kAlive;
  EXPECT_EQ(observe(f).state, TaskState::kRunning);
  f.claimant = Liveness::kQueued;  // Slurm requeued it (preemption) before it could record anything
  EXPECT_EQ(observe(f).state, TaskState::kRequeued);
  f.claimant = Liveness::kGone;  // killed hard: the files decide
  f.checkpoint = true;
  EXPECT_EQ(observe(f).state, TaskState::kCut);
  f.checkpoint = false;
  EXPECT_EQ(observe(f).state, TaskState::kFailed);
  EXPECT_FALSE(observe(f).note.empty());
  f = {};
  f.recorded = TaskState::kDone;
  EXPECT_EQ(observe(f).state, TaskState::kFailed);  // recorded done, outputs gone
  f.complete = true;
  EXPECT_EQ(observe(f).state, TaskState::kDone);
  f = {};
  f.recorded = TaskState::kCut;
  f.claimant = Liveness::kQueued;
  EXPECT_EQ(observe(f).state, TaskState::kRequeued);
  f.claimant = Liveness::kGone;
  EXPECT_EQ(observe(f).state, TaskState::kCut);
  f = {};
  f.recorded = TaskState::kQueued;
  f.claimant = Liveness::kGone;  // cancelled while waiting
  EXPECT_EQ(observe(f).state, TaskState::kPending);
}

TEST(CampaignCost, GrainsStepsCoreHoursDisk) {
  // 1600 x 16 x 160 R at phi 0.59: 0.59 * 4 096 000 / 4.18879 = 576 930 grains (the paper's "600k").
  EXPECT_NEAR(grains_in_channel(1600, 16, 160, 0.59), 0.59 * 1600 * 16 * 160 / (4 * std::numbers::pi / 3),
              1e-6);
  EXPECT_NEAR(grains_in_channel(1600, 16, 160, 0.59), 576930, 1);
  EXPECT_EQ(impact_steps(5000, 0.1, 1e-6, 1, 1, 10, 9.81), 5000);
  EXPECT_EQ(impact_steps(0, 0.03, 1e-6, 1, 1, 10, 9.81), 30000);
  EXPECT_EQ(impact_steps(0, 0.004, 1e-6, 1, 1, 10, 9.81), 4000);  // not 4001 from 4000.0000000000005
  EXPECT_EQ(impact_steps(0, 0.45, 1e-8, 1, 1, 10, 9.81), 45000000);
  // The default limit 3 L / v0 + 10 sqrt(2 H / g): L = 2 m, H = 0.2 m, v0 = 10, g = 1.625 -> 0.6 + 4.961 s.
  EXPECT_NEAR(impact_steps(0, 0, 1e-6, 2, 0.2, 10, 1.625),
              std::ceil((0.6 + 10 * std::sqrt(0.4 / 1.625)) / 1e-6), 1);
  EXPECT_DOUBLE_EQ(core_hours(3.6e10, 1e7), 1.0);
  EXPECT_DOUBLE_EQ(run_disk_bytes(1000, 2, 0), 1000 * (2 * 480.0 + 240.0));
  EXPECT_DOUBLE_EQ(run_disk_bytes(1000, 1, 9), 1000 * (480.0 + 10 * 240.0));
  // sensors.h5 of a 72 x 41 grid measured 320 104 B (13 arrays of 8 B per sensor + its layout).
  EXPECT_NEAR(results_disk_bytes(72, 41) - 30e3, 320104, 0.01 * 320104);
}

TEST(CampaignCost, CadenceKeepsItsNumberOfWaveCrossings) {
  // 5 mm pitch, front at 10 m/s, dt 1e-6: 500 steps per crossing.
  EXPECT_DOUBLE_EQ(crossing_steps(5e-3, 10, 1e-6), 500);
  EXPECT_EQ(scaled_cadence(250, 500, 500), 250u);
  EXPECT_EQ(scaled_cadence(250, 500, 5000), 2500u);  // dt / 10: ten times the steps, the same time
  EXPECT_EQ(scaled_cadence(250, 500, 200), 100u);    // a 2.5x faster wave
  EXPECT_EQ(scaled_cadence(250, 500, 1), 1u);        // never 0 (0 would switch the output off)
}

TEST(CampaignCost, RanksFromTheSlabModel) {
  // docs/scaling.md: the paper's channel, ~600k grains, a face of ~900 grains, messages ~190 grain-steps.
  const double n = grains_in_channel(1600, 16, 160, 0.62);
  const double face = halo_face_grains(n, 1600, 2.5);
  EXPECT_NEAR(face, n * 2.5 / 1600, 1e-9);
  EXPECT_DOUBLE_EQ(slab_efficiency(n, 1, face, 190), 1.0);
  const double e128 = (n / 128) / (n / 128 + face + 190);
  EXPECT_DOUBLE_EQ(slab_efficiency(n, 128, face, 190), e128);
  EXPECT_GT(e128, 0.8);                                // 128 ranks: ~81 %, the paper's `processors 1 128 1`
  EXPECT_LT(slab_efficiency(n, 256, face, 190), 0.8);  // 256: ~68 %
  EXPECT_EQ(ranks_for_run(n, face, 190, 0.8, 400), 128);
  EXPECT_EQ(ranks_for_run(n, face, 190, 0.8, 100), 64);  // a short channel caps the slabs
  // The example's 1 400 grains: at 2 ranks the messages (190 grain-steps) cost more than 20 % of 700.
  EXPECT_EQ(ranks_for_run(1400, 2.2, 190, 0.8, 16), 1);
}

namespace {
std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("sid_campaign_unit_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}
void write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}
}  // namespace

TEST(CampaignFile, ReadsTheCampaignAndPutsValuesIntoTheBaseConfig) {
  const auto d = scratch("read");
  write(d / "bed.toml", "[[species]]\nname = \"base\"\n[prepare]\nsize_in_radii = [32, 8, 16]\n");
  write(d / "run.toml", "[[species]]\nname = \"base\"\n[run]\ninitial = \"beds/x.h5\"\n[impact]\nv0 = 5\n");
  write(d / "c.toml",
        "[campaign]\nname = \"c\"\nrun = \"run.toml\"\nbed = \"bed.toml\"\nranks = 2\n"
        "preparation = \"repour\"\n[slurm]\ntime = \"01:00:00\"\noptions = [\"--qos=low\"]\n"
        "[[sweep]]\nproduct = { \"impact.v0\" = [4, 8.5] }\n"
        "zip = { \"species.0.youngs_modulus\" = [5e7, 5e8] }\n");
  const CampaignSpec c = load_campaign((d / "c.toml").string());
  EXPECT_EQ(c.name, "c");
  EXPECT_EQ(c.ranks, 2);
  EXPECT_EQ(c.preparation, Preparation::kRepour);
  EXPECT_EQ(c.slurm.time, "01:00:00");
  EXPECT_EQ(c.slurm.options, std::vector<std::string>{"--qos=low"});
  ASSERT_EQ(c.sweeps.size(), 1u);
  const std::vector<RunPoint> runs = expand_sweeps(c.sweeps);
  ASSERT_EQ(runs.size(), 4u);
  const toml::table t = toml::parse(configured_toml(c.run, runs[3], {{"run.initial", "\"../b/bed.h5\""}}));
  EXPECT_EQ(t["impact"]["v0"].value<double>(), 8.5);
  EXPECT_EQ(t["species"][0]["youngs_modulus"].value<double>(), 5e8);
  EXPECT_EQ(t["species"][0]["name"].value<std::string>(), "base");
  EXPECT_EQ(t["run"]["initial"].value<std::string>(), "../b/bed.h5");
  // A path the campaign does not set is made absolute: the generated file lives in another directory.
  const toml::table u = toml::parse(configured_toml(c.run, {}, {}));
  EXPECT_EQ(u["run"]["initial"].value<std::string>(), (d / "beds/x.h5").lexically_normal().string());
  const ConfigFigures f = config_figures(configured_toml(c.bed, {}, {}));
  EXPECT_EQ(f.size_R[0], 32);
  EXPECT_EQ(f.size_R[2], 16);
  EXPECT_DOUBLE_EQ(f.channel(2), 16 * 1.25e-3);
  EXPECT_TRUE(c.cadence.empty());
  write(d / "c2.toml",
        "[campaign]\nname = \"c\"\nrun = \"run.toml\"\nbed = \"bed.toml\"\n"
        "[cadence]\n\"run.dump_every\" = 250\n\"post.every\" = 50\n");
  const CampaignSpec c2 = load_campaign((d / "c2.toml").string());
  ASSERT_EQ(c2.cadence.size(), 2u);  // in key order
  EXPECT_EQ(c2.cadence[1].first, "run.dump_every");
  EXPECT_EQ(c2.cadence[1].second, 250u);
  EXPECT_EQ(c2.cadence[0].second, 50u);
  // The figures plan needs from a run config: material, pitch, domain sizes in metres.
  const ConfigFigures g = config_figures(
      "[domain]\nheight = 0.2\n[[species]]\nname = \"a\"\nyoungs_modulus = 5e8\ndensity = 3000\nradius = "
      "6e-4\n"
      "[[species]]\nname = \"b\"\nradius = 1.2e-3\n[sensors]\npitch = 5e-3\n[prepare]\nfractions = [0.9, "
      "0.1]\n");
  EXPECT_EQ(g.youngs_modulus, 5e8);
  EXPECT_EQ(g.density, 3000);
  EXPECT_EQ(g.pitch, 5e-3);
  EXPECT_EQ(g.radii, (std::vector<double>{6e-4, 1.2e-3}));
  EXPECT_EQ(g.fractions, (std::vector<double>{0.9, 0.1}));
  EXPECT_DOUBLE_EQ(g.channel(2), 0.2);
  EXPECT_DOUBLE_EQ(g.channel(0), 1600 * 6e-4);
}

TEST(CampaignFile, KeysSetToTheBaseValueShareTheBaseBed) {
  const auto d = scratch("base_value");
  write(d / "bed.toml",
        "[[species]]\nname = \"base\"\n[interaction]\nrestitution = 0.55\n[prepare]\npreset = \"compact\"\n");
  const auto same = base_value_test((d / "bed.toml").string());
  EXPECT_TRUE(same({"interaction.restitution", "0.55"}));  // the file's own value
  EXPECT_FALSE(same({"interaction.restitution", "0.5"}));
  EXPECT_TRUE(same({"species.0.density", "2500"}));  // absent: the schema default 2500
  EXPECT_TRUE(same({"species.0.density", "2.5e3"}));
  EXPECT_FALSE(same({"species.0.density", "800"}));
  EXPECT_TRUE(same({"domain.gravity", "1.625"}));  // default [0, 0, -1.625]
  EXPECT_TRUE(same({"domain.gravity", "[0, 0, -1.625]"}));
  EXPECT_FALSE(same({"domain.gravity", "3.721"}));
  EXPECT_TRUE(same({"prepare.preset", "\"compact\""}));
  EXPECT_FALSE(same({"prepare.preset", "\"loose\""}));
  EXPECT_FALSE(same({"prepare.fractions", "[1.0, 0.0]"}));  // a described default: never "the same"
  SweepBlock rho;
  rho.product = {{"prepare.preset", {"\"loose\"", "\"compact\""}}, {"species.0.density", {"800", "2500"}}};
  const CampaignPlan p = plan_campaign(expand_sweeps({rho}), Preparation::kResettle, same);
  ASSERT_EQ(p.beds.size(), 4u);  // loose pour + its 800 re-settle, the base (compact) pour + its 800
  EXPECT_EQ(p.beds[p.runs[1].bed].parent, -1);  // loose at 2500: the loose pour itself
  EXPECT_EQ(values(p.beds[p.runs[1].bed].assignments), "prepare.preset=\"loose\";");
  EXPECT_TRUE(p.beds[p.runs[3].bed].assignments.empty());  // compact at 2500: the base bed
}

TEST(CampaignFile, ErrorsNameTheLine) {
  const auto d = scratch("errors");
  write(d / "bed.toml", "[prepare]\n");
  write(d / "run.toml", "[impact]\n");
  auto message = [&](const std::string& body) -> std::string {
    write(d / "c.toml", "[campaign]\nname = \"c\"\nrun = \"run.toml\"\nbed = \"bed.toml\"\n" + body);
    try {
      load_campaign((d / "c.toml").string());
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("colour = 3\n").find("c.toml:5: [campaign] colour: unknown key"), std::string::npos);
  EXPECT_NE(message("[[sweep]]\nproduct = { \"impact.speed\" = [1] }\n").find("c.toml:6"), std::string::npos);
  EXPECT_NE(message("[[sweep]]\nzip = { \"impact.v0\" = [1, 2], \"interaction.friction\" = [1] }\n")
                .find("zip lists differ in length"),
            std::string::npos);
  EXPECT_NE(message("[[sweep]]\nproduct = { \"impact.v0\" = [] }\n").find("non-empty list"),
            std::string::npos);
  EXPECT_NE(message("preparation = \"later\"\n").find("resettle or repour"), std::string::npos);
  EXPECT_NE(message("[[sweep]]\nproduct = { \"youngs_modulus\" = [1] }\n").find("not a configuration key"),
            std::string::npos);
  EXPECT_NE(
      message("[cadence]\n\"run.steps\" = 5\n").find("c.toml:6: [cadence] run.steps: not an output interval"),
      std::string::npos);
  EXPECT_NE(message("[cadence]\n\"run.dump_every\" = 0\n").find("whole number of steps >= 1"),
            std::string::npos);
  EXPECT_NE(
      message("[cadence]\n\"run.dump_every\" = 250\n[[sweep]]\nproduct = { \"run.dump_every\" = [1] }\n")
          .find("both swept and in [cadence]"),
      std::string::npos);
  // A [[species]] entry the base file does not have.
  write(d / "c.toml", "[campaign]\nname = \"c\"\nrun = \"run.toml\"\nbed = \"bed.toml\"\n");
  EXPECT_THROW(configured_toml((d / "run.toml").string(), {{"species.1.density", "3000"}}, {}), ConfigError);
}
