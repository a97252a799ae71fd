// The runner and its stages (issue 10): stages run in order with their blocks and done criteria, output
// schedules fire at global step multiples, and a run stopped by a signal inside any stage, captured and
// resumed from its state, ends bit for bit where the uninterrupted run ends.
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <random>

#include "decomposition/communicator.h"
#include "engine/runner.h"
#include "engine/stop_signal.h"
#include "engine/timed_stage.h"
#include "support/base_case.h"

using namespace sid;

namespace {

constexpr double kR = 1.25e-3;

// The box and material alone (what a resumed process builds before it restores the state).
Simulation empty_bed() {
  SimulationSettings st = test::open_box(0.03, 1e-6, {"xlo", "xhi", "zlo"});
  st.domain.hi = Vec3(0.024, 0.008, 0.03);
  st.domain.periodic = {false, true, false};
  st.gravity = Vec3(0, 0, -9.81);
  st.skin = 0.5 * kR;
  return Simulation(st, MaterialTable({test::base_species()}, InteractionParams{}));
}

Simulation make_bed() {
  Simulation sim = empty_bed();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-5e-5, 5e-5), vel(-0.4, 0.4);
  std::int64_t id = 1;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 8; ++i) {
        const Vec3 x((i + 0.5) * 0.003 + jitter(rng), (j + 0.5) * 0.0027, 0.0013 + k * 0.0026 + jitter(rng));
        sim.add_particle(id++, 0, kR, 2500, x, Vec3(vel(rng), vel(rng), vel(rng)));
      }
  return sim;
}

// A stage that zeroes velocities after each block until `blocks` blocks are done (like the settle stage),
// with a counter that must survive a stop.
class ZeroingStage : public Stage {
 public:
  ZeroingStage(std::string name, std::uint64_t block, int blocks)
      : name_(std::move(name)), block_(block), blocks_(blocks) {}
  std::string name() const override { return name_; }
  void enter(Simulation& sim) override {
    ++entered;
    sim.set_viscous(1e-4);
  }
  void resume(Simulation& sim) override { sim.set_viscous(1e-4); }
  std::uint64_t block_steps(const Simulation&) const override { return block_; }
  bool done(Simulation& sim) override {
    ++done_blocks;
    if (done_blocks >= blocks_) return true;
    sim.zero_velocities();
    return false;
  }
  void leave(Simulation& sim) override { sim.set_viscous(0); }
  double steps_left(std::uint64_t in_block) const override {
    return static_cast<double>(block_ * (blocks_ - done_blocks) - in_block);
  }
  nlohmann::json state() const override { return {{"done_blocks", done_blocks}}; }
  void restore(const nlohmann::json& j) override { done_blocks = j.at("done_blocks").get<int>(); }
  int entered = 0, done_blocks = 0;

 private:
  std::string name_;
  std::uint64_t block_;
  int blocks_;
};

std::map<std::int64_t, Vec3> positions(const Simulation& sim) {
  std::map<std::int64_t, Vec3> x;
  for (std::size_t i = 0; i < sim.store().n_owned(); ++i) x[sim.store().id[i]] = sim.store().x[i];
  return x;
}

}  // namespace

TEST(RunnerStages, StagesInOrderWithSchedules) {
  Simulation sim = make_bed();
  sim.setup();
  SerialCommunicator comm;
  Runner runner(sim, comm, RunnerOptions{true, 10});
  ZeroingStage settle("settle", 40, 3);
  TimedStage run("run", sim, 300);
  runner.add_stage(settle);
  runner.add_stage(run);
  std::vector<std::uint64_t> thermo;
  runner.every(50, [&](Simulation& s) { thermo.push_back(s.counters().step); });
  EXPECT_EQ(runner.run(), Runner::Outcome::kFinished);
  EXPECT_EQ(settle.entered, 1);
  EXPECT_EQ(settle.done_blocks, 3);
  EXPECT_EQ(sim.counters().step, 300u);  // 120 settle steps, then the timed stage to step 300
  EXPECT_EQ(sim.settings().viscous, 0.0) << "the settle stage's leave() ran";
  EXPECT_EQ(thermo, (std::vector<std::uint64_t>{50, 100, 150, 200, 250, 300}));
  EXPECT_EQ(runner.steps_taken(), 300u);
}

// Stops at several places (inside a block, at a block's last step, in the second stage), then resumes a
// fresh Simulation and Runner from the captured state: the same end state, bit for bit.
TEST(RunnerStages, StopAndResumeIsBitwise) {
  Simulation straight = make_bed();
  straight.setup();
  SerialCommunicator comm;
  {
    Runner r(straight, comm, RunnerOptions{true, 10});
    ZeroingStage settle("settle", 48, 4);
    TimedStage run("run", straight, 400);
    r.add_stage(settle);
    r.add_stage(run);
    ASSERT_EQ(r.run(), Runner::Outcome::kFinished);
  }
  for (std::uint64_t stop_at : {32u, 96u, 144u, 320u}) {  // polls come every kStopPollSteps = 16 steps
    Simulation first = make_bed();
    first.setup();
    Runner r1(first, comm, RunnerOptions{true, 10});
    ZeroingStage s1("settle", 48, 4);
    TimedStage t1("run", first, 400);
    r1.add_stage(s1);
    r1.add_stage(t1);
    r1.every(1, [&](Simulation& s) {
      if (s.counters().step == stop_at) g_stop_signal = SIGTERM;
    });
    ASSERT_EQ(r1.run(), Runner::Outcome::kStopped) << stop_at;
    g_stop_signal = 0;
    EXPECT_EQ(first.counters().step, stop_at);
    const RestartState saved = first.capture();
    const nlohmann::json state = nlohmann::json::parse(r1.state().dump());  // through text, as a checkpoint

    Simulation second = empty_bed();  // a fresh process: the same settings, the state restored
    second.restore(saved);
    Runner r2(second, comm, RunnerOptions{true, 10});
    ZeroingStage s2("settle", 48, 4);
    TimedStage t2("run", second, 400);
    r2.add_stage(s2);
    r2.add_stage(t2);
    r2.restore(state);
    ASSERT_EQ(r2.run(), Runner::Outcome::kFinished);
    EXPECT_EQ(s2.entered, 0) << "a resumed stage is not entered again";
    EXPECT_EQ(s2.done_blocks, 4);
    EXPECT_EQ(positions(second), positions(straight)) << "stopped at step " << stop_at;
  }
}

TEST(RunnerStages, RestoreRefusesAnotherStageList) {
  Simulation sim = make_bed();
  SerialCommunicator comm;
  Runner r(sim, comm, RunnerOptions{true, 10});
  ZeroingStage settle("settle", 48, 4);
  r.add_stage(settle);
  nlohmann::json j = r.state();
  j["stage"] = "fill";
  EXPECT_THROW(r.restore(j), std::invalid_argument);
  EXPECT_THROW(r.restore(nlohmann::json::object()), std::invalid_argument);
}
