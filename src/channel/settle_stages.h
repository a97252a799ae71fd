#pragma once
// The two stages of `sid prepare`: the fill (the column lands) and the settle (velocities zeroed every
// interval until the bed is still and in static balance). docs/preparation.md gives the criteria.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

#include "channel/prepare_plan.h"
#include "decomposition/communicator.h"
#include "engine/stage.h"

namespace sid {

// Global settling indicators (every rank gets them).
struct GlobalSettle {
  double max_speed = 0, mean_kinetic = 0, top = 0, mean_vz = 0, unbalanced = 0;
  std::int64_t free = 0, moving = 0;  // moving: faster than the settling speed limit
};
GlobalSettle global_settle(const Simulation& sim, Communicator& comm, double v_tol);

// Called with the stage name and the indicators after every block (the preparation log).
using SettleLog = std::function<void(const char* stage, const GlobalSettle&)>;

// The column falls until fewer than 1 in 100 grains move faster than a tenth of the arrival speed; then the
// bed is shaved to 3 R_max above the target height and comes to rest with the settle damping on until its
// contacts balance its weight to plan.fill_unbalanced_tol, is shaved to the target height, and comes to
// rest again; then the final material applies.
class FillStage : public Stage {
 public:
  FillStage(const PreparePlan& plan, double column_top, double floor_z, MaterialTable final_mt, bool shave,
            Communicator& comm, SettleLog log, bool quiet);
  std::string name() const override { return "fill"; }
  std::uint64_t block_steps(const Simulation&) const override { return plan_.fill_block; }
  bool done(Simulation& sim) override;
  void leave(Simulation& sim) override;
  double steps_left(std::uint64_t in_block) const override;
  void resume(Simulation& sim) override;
  nlohmann::json state() const override { return {{"fill_steps", steps_}, {"phase", phase_}}; }
  void restore(const nlohmann::json& j) override {
    steps_ = j.at("fill_steps").get<std::uint64_t>();
    phase_ = j.value("phase", 0);
  }
  std::uint64_t steps() const { return steps_; }

 private:
  void shave(Simulation& sim, double z);  // grains above z go (the decks' delete_atoms)
  PreparePlan plan_;
  double v_arrive_ = 0, expected_ = 0;
  MaterialTable final_mt_;
  bool shave_;
  Communicator& comm_;
  SettleLog log_;
  bool quiet_;
  std::uint64_t steps_ = 0;
  // Falling; landed and coming to rest (damped, at the fill friction); shaved and coming to rest again.
  enum Phase : int { kFalling = 0, kResting = 1, kShaved = 2 };
  int phase_ = kFalling;
};

// A resettle's first stage, the last step of a pour repeated with the new grain: the swapped bed comes to
// rest in static balance at its fill recipe's friction (damped), so that the final material locks the state a
// fresh pour of the new grain locks (docs/preparation.md, issue 15); then the final material applies.
class RelaxStage : public Stage {
 public:
  RelaxStage(const PreparePlan& plan, MaterialTable relax_mt, MaterialTable final_mt, Communicator& comm,
             SettleLog log, bool quiet)
      : plan_(plan),
        relax_mt_(std::move(relax_mt)),
        final_mt_(std::move(final_mt)),
        comm_(comm),
        log_(std::move(log)),
        quiet_(quiet) {}
  std::string name() const override { return "relax"; }
  void enter(Simulation& sim) override;
  void resume(Simulation& sim) override;
  std::uint64_t block_steps(const Simulation&) const override { return plan_.fill_block; }
  bool done(Simulation& sim) override;
  void leave(Simulation& sim) override;
  double steps_left(std::uint64_t in_block) const override;
  nlohmann::json state() const override { return {{"relax_steps", steps_}}; }
  void restore(const nlohmann::json& j) override { steps_ = j.at("relax_steps").get<std::uint64_t>(); }
  std::uint64_t steps() const { return steps_; }

 private:
  PreparePlan plan_;
  MaterialTable relax_mt_, final_mt_;
  Communicator& comm_;
  SettleLog log_;
  bool quiet_;
  std::uint64_t steps_ = 0;
};

// Velocities zeroed every plan.zero_every steps until few grains move, the mean kinetic energy is small and
// the net forces balance the weight (at least three intervals), with the settle damping on.
class SettleStage : public Stage {
 public:
  SettleStage(const PreparePlan& plan, Communicator& comm, SettleLog log, bool quiet)
      : plan_(plan), comm_(comm), log_(std::move(log)), quiet_(quiet) {}
  std::string name() const override { return "settle"; }
  void enter(Simulation& sim) override;
  void resume(Simulation& sim) override;
  std::uint64_t block_steps(const Simulation&) const override { return plan_.zero_every; }
  bool done(Simulation& sim) override;
  void leave(Simulation& sim) override;
  double steps_left(std::uint64_t in_block) const override;
  nlohmann::json state() const override { return {{"settle_steps", steps_}, {"intervals", intervals_}}; }
  void restore(const nlohmann::json& j) override;
  std::uint64_t steps() const { return steps_; }
  int intervals() const { return intervals_; }
  const GlobalSettle& last() const { return last_; }

 private:
  PreparePlan plan_;
  Communicator& comm_;
  SettleLog log_;
  bool quiet_;
  std::uint64_t steps_ = 0;
  int intervals_ = 0;
  GlobalSettle last_;
};

// The rough floor: free grains below floor_z + plan.raft are frozen at rest (the piston runs' floor raft);
// then lists, ghosts and forces of the final state.
void freeze_floor_raft(Simulation& sim, double floor_z, double raft);

}  // namespace sid
