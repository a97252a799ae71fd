#include "channel/settle_stages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/collective_error.h"
#include "sensors/bed_measurements.h"

namespace sid {

namespace {
// Every stage after the landing runs damped at the longer time step (docs/preparation.md).
void rest_settings(Simulation& sim, const PreparePlan& plan) {
  sim.set_viscous(plan.gamma);
  sim.set_timestep(plan.dt_rest);
}
}  // namespace

GlobalSettle global_settle(const Simulation& sim, Communicator& cm, double v_tol) {
  const SettleState st = settle_state(sim);
  GlobalSettle gs;
  double top = -1e300;
  for (std::size_t i = 0; i < sim.store().n_owned(); ++i) top = std::max(top, sim.store().x[i][2]);
  gs.max_speed = cm.max_all(st.max_speed);
  gs.top = cm.max_all(top);
  const double ke = cm.sum_all_double(st.kinetic_sum);
  gs.free = cm.sum_all(static_cast<std::int64_t>(st.free_count));
  gs.mean_kinetic = gs.free > 0 ? ke / static_cast<double>(gs.free) : 0.0;
  const double vz = cm.sum_all_double(st.vz_sum);
  gs.mean_vz = gs.free > 0 ? vz / static_cast<double>(gs.free) : 0.0;
  const double fn = cm.sum_all_double(st.net_force_sum);
  const double wt = cm.sum_all_double(st.weight_sum);
  gs.unbalanced = wt > 0 ? fn / wt : 0.0;
  gs.moving = cm.sum_all(count_faster(sim, v_tol));
  return gs;
}

FillStage::FillStage(const PreparePlan& plan, double column_top, double floor_z, MaterialTable final_mt,
                     bool shave, Communicator& comm, SettleLog log, bool quiet)
    : plan_(plan),
      final_mt_(std::move(final_mt)),
      shave_(shave),
      comm_(comm),
      log_(std::move(log)),
      quiet_(quiet) {
  // The column lands when its top has fallen to the bed: speed of the last grains reaching the pile.
  const double fall = std::max(0.0, column_top - (floor_z + plan.height));
  v_arrive_ = std::sqrt(plan.speed * plan.speed + 2.0 * plan.gravity * fall);
  expected_ = 1.5 * (v_arrive_ - plan.speed) / std::max(plan.gravity, 1e-12) / plan.dt;
}

double FillStage::steps_left(std::uint64_t in_block) const {
  return expected_ - static_cast<double>(steps_ + in_block);
}

bool FillStage::done(Simulation& sim) {
  steps_ += plan_.fill_block;
  const GlobalSettle gs = global_settle(sim, comm_, plan_.v_tol);
  if (log_) log_(phase_ == kFalling ? "fill" : "fill_rest", gs);
  // Landed: fewer than 1 in 100 grains still move faster than a tenth of the arrival speed (a few splashed
  // grains may still fly; those above the bed are shaved, the rest land while settling).
  const std::int64_t n_fast = comm_.sum_all(count_faster(sim, 0.1 * v_arrive_));
  // Not before the top of the column can have arrived (a column released at rest has nothing fast yet).
  const double g = std::max(plan_.gravity, 1e-12);
  const bool arrived = static_cast<double>(steps_) * plan_.dt >= (v_arrive_ - plan_.speed) / g;
  const bool at_rest = gs.unbalanced < plan_.fill_unbalanced_tol;
  if (phase_ == kFalling && arrived && n_fast * 100 <= gs.free) {
    // Landed: the bed still rings from the impact (a stiff bed over-compressed by up to 2x its weight while
    // its grains are already slow). The final material would lock that state in (docs/preparation.md), so
    // the bed first comes to rest in static balance at the fill's friction, damped. Most of the excess goes
    // now, 3 R_max above the target: the bed still sinks as it comes to rest (measured up to 2 R), and what
    // a shave at rest takes off the top unloads the layers below it, locking lateral stress near the surface.
    phase_ = kResting;
    rest_settings(sim, plan_);
    shave(sim, plan_.shave_z + 3.0 * plan_.r_max);
  } else if (phase_ == kResting && at_rest) {
    // At rest: shaved to the target height, then at rest again.
    if (!shave_) return true;
    phase_ = kShaved;
    shave(sim, plan_.shave_z);
  } else if (phase_ == kShaved && at_rest) {
    return true;
  }
  if (steps_ >= plan_.max_steps)
    throw CollectiveError(phase_ != kFalling
                              ? "the landed fill did not come to rest within [prepare] max_steps = " +
                                    std::to_string(plan_.max_steps) + " steps (unbalanced force " +
                                    std::to_string(gs.unbalanced) + ", fill_unbalanced " +
                                    std::to_string(plan_.fill_unbalanced_tol) + ")"
                              : "the fill did not land within [prepare] max_steps = " +
                                    std::to_string(plan_.max_steps) + " steps");
  return false;
}

void FillStage::resume(Simulation& sim) {
  if (phase_ == kFalling) return;
  rest_settings(sim, plan_);
}

void FillStage::shave(Simulation& sim, double z) {
  if (!shave_) return;
  const std::int64_t gone = comm_.sum_all(static_cast<std::int64_t>(sim.remove_above(z)));
  if (!quiet_)
    std::printf("sid prepare: %s after %llu steps; shaved %lld grains above %.4g m\n",
                phase_ == kShaved ? "at rest" : "landed", static_cast<unsigned long long>(steps_),
                static_cast<long long>(gone), z);
}

void FillStage::leave(Simulation& sim) {
  sim.set_materials(final_mt_);  // as the decks reset e and eta_r after the pour
  if (!quiet_)
    std::printf("sid prepare: at rest at the fill friction after %llu steps\n",
                static_cast<unsigned long long>(steps_));
}

void RelaxStage::enter(Simulation& sim) {
  sim.set_materials(relax_mt_);
  rest_settings(sim, plan_);
}

void RelaxStage::resume(Simulation& sim) {
  sim.resume_materials(relax_mt_);  // the checkpoint's forces are of this material
  rest_settings(sim, plan_);
}

double RelaxStage::steps_left(std::uint64_t in_block) const {
  return static_cast<double>(plan_.fill_block) * 3.0 - static_cast<double>(steps_ + in_block);
}

bool RelaxStage::done(Simulation& sim) {
  steps_ += plan_.fill_block;
  const GlobalSettle gs = global_settle(sim, comm_, plan_.v_tol);
  if (log_) log_("relax", gs);
  if (steps_ >= 3 * plan_.fill_block && gs.unbalanced < plan_.relax_unbalanced_tol) return true;
  if (steps_ >= plan_.max_steps)
    throw CollectiveError(
        "the swapped bed did not come to rest at its fill friction within [prepare] "
        "max_steps = " +
        std::to_string(plan_.max_steps) + " steps (unbalanced force " + std::to_string(gs.unbalanced) + ")");
  return false;
}

void RelaxStage::leave(Simulation& sim) {
  sim.set_materials(final_mt_);
  if (!quiet_)
    std::printf("sid prepare: at rest at the fill friction after %llu steps\n",
                static_cast<unsigned long long>(steps_));
}

void SettleStage::enter(Simulation& sim) {
  rest_settings(sim, plan_);
}

void SettleStage::resume(Simulation& sim) {
  rest_settings(sim, plan_);
}

void SettleStage::leave(Simulation& sim) {
  sim.set_viscous(0.0);
}

double SettleStage::steps_left(std::uint64_t in_block) const {
  const double expected = static_cast<double>(plan_.zero_every) * std::max(3, intervals_ + 1);
  return expected - static_cast<double>(steps_ + in_block);
}

void SettleStage::restore(const nlohmann::json& j) {
  steps_ = j.at("settle_steps").get<std::uint64_t>();
  intervals_ = j.at("intervals").get<int>();
}

bool SettleStage::done(Simulation& sim) {
  steps_ += plan_.zero_every;
  ++intervals_;
  const GlobalSettle gs = last_ = global_settle(sim, comm_, plan_.v_tol);
  if (log_) log_("settle", gs);
  // A grain or two may be in flight (splashed during the fill, zeroed every interval): the criterion counts
  // grains above the speed limit instead of taking the single fastest.
  const bool settled = gs.moving * 50 <= gs.free && gs.mean_kinetic < plan_.ke_tol &&
                       gs.unbalanced < plan_.unbalanced_tol && intervals_ >= 3;
  if (!quiet_)
    std::printf(
        "sid prepare: settle interval %d: max |v| %.3g m/s, %lld grains above %.3g m/s, mean vz %.3g m/s, "
        "mean KE %.3g J (limit %.3g), unbalanced force %.3g (limit %.3g)%s\n",
        intervals_, gs.max_speed, static_cast<long long>(gs.moving), plan_.v_tol, gs.mean_vz, gs.mean_kinetic,
        plan_.ke_tol, gs.unbalanced, plan_.unbalanced_tol, settled ? "  settled" : "");
  if (settled) return true;
  if (steps_ >= plan_.max_steps)
    throw CollectiveError(
        "the bed did not settle within [prepare] max_steps = " + std::to_string(plan_.max_steps) +
        " steps (last max |v| " + std::to_string(gs.max_speed) + " m/s)");
  // Zeroing while the bed still sinks as a whole would freeze it in mid-compaction: wait for it.
  if (std::abs(gs.mean_vz) < plan_.v_tol) sim.zero_velocities();
  return false;
}

void freeze_floor_raft(Simulation& sim, double floor_z, double raft) {
  ParticleStore& s = sim.store();
  for (std::size_t i = 0; i < s.n_owned(); ++i)
    if (s.x[i][2] < floor_z + raft) {
      s.flags[i] |= kFrozen;
      s.v[i].setZero();
      s.w[i].setZero();
    }
  sim.mark_dirty();
  sim.setup();  // lists, ghosts and forces of the final state, for the overlap measurement
}

}  // namespace sid
