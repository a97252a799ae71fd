#pragma once
// The time-stepping engine on one rank: velocity Verlet as LIGGGHTS nve/sphere, Verlet-list rebuilds with
// history carry-over, periodic images, walls, gravity, freeze, kinematic movers.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/material_table.h"
#include "core/particle_store.h"
#include "decomposition/domain_exchange.h"
#include "engine/restart_state.h"
#include "neighbor/neighbor_list.h"
#include "neighbor/periodic_images.h"
#include "physics/force_compute.h"
#include "physics/walls.h"

namespace sid {

enum class LostPolicy { kError, kDelete };

struct SimulationSettings {
  Domain domain;
  std::vector<std::string> walls = {"xlo", "xhi", "zlo"};  // primitive planes on box faces
  int wall_species = 0;                                    // walls are made of this species
  Vec3 gravity = Vec3(0, 0, -1.625);
  double dt = 1e-6;
  double skin = 6.25e-4;
  LostPolicy lost = LostPolicy::kError;
  bool open_top = true;  // the box top is a free surface: particles may rise above hi.z
  // LIGGGHTS-compatible rebuild schedule: kinematic movers count in the skin/2 criterion (they force a
  // rebuild every skin/(2 v0 dt) steps). Off by default; only for bit-level comparisons with LIGGGHTS.
  bool movers_trigger_rebuild = false;
  double viscous = 0;  // LIGGGHTS fix viscous gamma (N s/m): F -= gamma v on free particles; settling only
};

// Raised when a particle leaves the domain under LostPolicy::kError.
struct LostParticleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct StepCounters {
  std::uint64_t step = 0;
  double time = 0;
  // time = dt_time0 + (step - dt_step0) dt: the time and step of the last time-step change (0, 0 if none),
  // so a stage that changes dt keeps its clock and a run that never does keeps time = step dt exactly.
  double dt_time0 = 0;
  std::uint64_t dt_step0 = 0;
  std::uint64_t rebuilds = 0;
  std::uint64_t lost = 0;            // free/frozen particles removed (policy delete)
  std::uint64_t movers_removed = 0;  // kinematic movers that left through a bounded face
  std::uint64_t stale_springs = 0;   // sum of ForcePassStats::stale_springs over the stepping passes
  ForcePassStats last;               // of the latest force pass
};

class Simulation;

// The phases of one step, in order (docs/design.md "One time step"). Each has a wall-clock timer.
enum class Phase : int {
  kKickDrift,    // first half kick, drift, skin and mover-box checks
  kNeighbor,     // rebuild (save histories, wrap, migrate, halo, images, lists) when the skin says so
  kHalo,         // otherwise: halo forward and periodic image refresh
  kBeforeForce,  // drivers' hooks
  kPairForces,   // the Verlet-list pair pass
  kMoverForces,  // contacts of kinematic movers
  kWallForces,   // plane walls
  kBodyForces,   // gravity, viscous damping, freeze
  kObservers,    // contact observers of this step
  kKick,         // second half kick
  kAfterStep,    // end-of-step hooks
  kCount
};
const char* phase_name(Phase p);
struct PhaseTimers {
  std::array<double, static_cast<int>(Phase::kCount)> seconds{};
  double total() const;
  // The n largest phases as "pair_forces 61 %, neighbor 14 %" (for progress lines).
  std::string top(int n) const;
};

// A contact observer sees every contact of the force pass of each step that is a multiple of `every`
// (after the pass, in pass order: pairs, then movers, then walls), without a second evaluation.
using ContactObserver = std::function<void(const Simulation&, const std::vector<ContactRecord>&)>;

class Simulation {
 public:
  Simulation(SimulationSettings settings, MaterialTable materials);

  ParticleStore& store() { return store_; }
  const ParticleStore& store() const { return store_; }
  const SimulationSettings& settings() const { return settings_; }
  const MaterialTable& materials() const { return materials_; }
  const std::vector<PlaneWall>& walls() const { return walls_; }
  const NeighborList& neighbors() const { return nl_; }
  const MoverContacts& mover_contacts() const { return movers_; }
  const StepCounters& counters() const { return c_; }

  // Runs this rank's part of a decomposed domain: global decisions, migration and halo go through `ex`
  // (not owned; nullptr = the whole domain on one rank, the built-in SerialExchange).
  void set_exchange(DomainExchange* ex) { ex_ = ex ? ex : serial_.get(); }
  DomainExchange& exchange() const { return *ex_; }

  // Adds an owned particle; mass from density. Valid before setup().
  void add_particle(std::int64_t id, int species, double radius, double density, const Vec3& x,
                    const Vec3& v = Vec3::Zero(), const Vec3& w = Vec3::Zero(), bool frozen = false);
  // Classifies movers, builds ghosts and lists, and computes the t = 0 forces (LIGGGHTS setup).
  void setup();
  // One velocity-Verlet step.
  void step();
  // Runs n steps, calling `each` after every step when set.
  void run(std::uint64_t n, const std::function<void(const Simulation&)>& each = {});

  // Hook points. Drivers (a piston, a floor drive) act before the force pass of every step; end-of-step hooks
  // see the finished step. Contact observers see the contacts of the force pass on steps that are multiples
  // of `every` (counted by the step number being completed).
  void add_before_force(std::function<void(Simulation&)> hook) { before_force_.push_back(std::move(hook)); }
  void add_after_step(std::function<void(const Simulation&)> hook) { after_step_.push_back(std::move(hook)); }
  void add_contact_observer(std::uint64_t every, ContactObserver observer) {
    observers_.push_back({every == 0 ? 1 : every, 0, std::move(observer)});
  }
  // The same for the force pass of one step only (the step number being completed).
  void add_contact_observer_at(std::uint64_t step, ContactObserver observer) {
    observers_.push_back({0, step, std::move(observer)});
  }
  const PhaseTimers& timers() const { return timers_; }
  // The contacts of the current state as the next force pass would record them (pairs, movers, walls, in pass
  // order), evaluated once on scratch copies: no history, force, counter or pass number of the run changes.
  std::vector<ContactRecord> contacts_now() const;
  // Re-run setup after particles or flags were changed between stages.
  void mark_dirty() { ready_ = false; }

  // Stage changes between runs (channel preparation, material swaps). Contact histories are kept, as
  // LIGGGHTS keeps them when fix property/global is replaced; forces are recomputed at the next step.
  void set_materials(MaterialTable mt);
  // The material a resumed stage ran with: the restored forces already follow it, so nothing is recomputed
  // (a resumed run stays bit for bit the uninterrupted one).
  void resume_materials(MaterialTable mt);
  void set_gravity(const Vec3& g) { settings_.gravity = g; }
  void set_timestep(double dt);
  void set_viscous(double gamma) { settings_.viscous = gamma; }
  // LIGGGHTS `velocity all set 0 0 0`: translational and angular velocities of free particles zeroed.
  void zero_velocities();
  // Removes owned particles whose centre lies above z (LIGGGHTS delete_atoms of a region); returns the count.
  std::size_t remove_above(double z);

  double max_radius() const;

  // Restart support (io/checkpoint). capture() returns this rank's owned particles and every history it is
  // responsible for (pairs by the owner of the lower id, mover contacts by the free grain's owner).
  RestartState capture() const;
  // The same without the particles (they stay in store(), owned first), and without the pair histories
  // unless asked (visit_pair_histories() gives them one by one): what a checkpoint writer needs beside the
  // store, without a copy of it.
  RestartState capture_contacts(bool with_pairs = true) const;
  // This rank's share of the pair histories capture() records (pairs whose lower-id grain it owns), in order.
  void visit_pair_histories(const PairVisitor& visit) const;
  // Rebuilds the state of `all` (every particle of the run): keeps the particles this rank owns, replays the
  // last neighbor build at the stored build positions (so lists, ghosts and summation order are those of the
  // uninterrupted run), then puts back the current positions, velocities, forces and histories. No force
  // pass: the next step() continues exactly where the checkpointed run stopped.
  void restore(const RestartState& all);

 private:
  void rebuild();
  // Marks kinematic movers (frozen with a velocity), sets the interaction range, checks periodic lengths.
  void classify_and_size();
  // Saves the pair histories by id before the store changes under the list (ghosts cleared, grains removed).
  void save_histories_once();
  // The force pass; `record` collects every contact for the observers.
  void compute_forces(bool update, bool record = false);
  bool needs_rebuild() const;
  void check_lost();

  SimulationSettings settings_;
  MaterialTable materials_;
  std::vector<PlaneWall> walls_;
  ParticleStore store_;
  PeriodicImages images_;
  NeighborList nl_;
  MoverContacts movers_;
  WallCandidates wall_cand_;
  double max_drift2_ = 0;  // largest squared displacement since the last build, from the drift loop
  bool mover_left_box_ =
      false;  // a kinematic mover crossed a bounded face, or a state became NaN, in the last drift
  StepCounters c_;
  PhaseTimers timers_;
  std::vector<std::function<void(Simulation&)>> before_force_;
  std::vector<std::function<void(const Simulation&)>> after_step_;
  struct Observer {
    std::uint64_t every;  // 0: only at step `at`
    std::uint64_t at;
    ContactObserver fn;
    bool due(std::uint64_t step) const { return every ? step % every == 0 : step == at; }
  };
  std::vector<Observer> observers_;
  ContactBuffer contacts_;                  // the recorded contacts of the current step
  std::unique_ptr<SerialExchange> serial_;  // the one-rank exchange used unless set_exchange() gave another
  DomainExchange* ex_ = nullptr;
  double range_ = 0;  // pair cutoff + skin
  bool ready_ = false;
  bool histories_saved_ = false;  // pair histories already saved by id (particles were removed since)
};

}  // namespace sid
