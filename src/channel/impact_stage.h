#pragma once
// The impact run (the paper's experiment): the decks' start sequence, then stepping until the physics says
// the run is over: the wave front has reached the far end and the lofted grains have landed (or a limit).
// Piston movers leaving through the far end are removed and counted by the engine, as LIGGGHTS does.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "channel/impact_spec.h"
#include "core/species.h"
#include "decomposition/communicator.h"
#include "engine/stage.h"
#include "sensors/dilation.h"
#include "sensors/sensor_reducer.h"

namespace sid {

// The start sequence on a settled bed (PHYSICS.md 3.3): every velocity zeroed (spins kept unless
// keep_spins is off), one step, the floor raft frozen (centre below floor + raft), the piston strip (centre
// within strip of the xlo face, at every height, raft grains included) given v0 along x and density
// density_ratio x rho; the next step runs the setup pass. Returns the global number of strip grains.
struct ImpactStart {
  std::int64_t strip = 0, strip_movers = 0, raft = 0;
};
ImpactStart start_impact(Simulation& sim, Communicator& comm, const ImpactSpec& spec, double base_radius,
                         const std::vector<double>& species_density);

// Kinetic energy (translation + rotation) of the free grains, summed in whole `quantum`s per grain so that
// every rank count gets the same bits.
double free_kinetic_energy(const Simulation& sim, Communicator& comm, double quantum);

// The wave front, as the farthest free grain (from the piston face) moving faster than v_front.
double wave_front_x(const Simulation& sim, Communicator& comm, double v_front);

// The speed that sets the sensors' sampling interval: the faster of v0 and the bed's sound speed c0 (paper
// eq. 5 at the floor depth); the front moves at about v0 in a DSW, at c0 when v0 < c0.
double impact_wave_speed(const ImpactSpec& spec, const std::vector<Species>& species,
                         const SimulationSettings& settings);

// The impact's time limit: max_time, or 3 L / v0 + 10 sqrt(2 H / g) (s, from the start of the impact).
double impact_time_limit(const ImpactSpec& spec, const SimulationSettings& settings);

// Steps between the impact's checks of its end (0.2 ms of simulated time, at least 10).
std::uint64_t impact_check_steps(double dt);

// The sensors' fixed-point quanta of an impact run: 2^-40 of a wave-scale force (Hertz of the base species
// at 1 % R overlap) and of max(v0, 1 m/s). `sid measure` uses the same ones offline.
SensorQuanta impact_sensor_quanta(const Species& base, double v0);

class ImpactStage : public Stage {
 public:
  // `sensors`: the sensor grid measuring the wave (none without).
  ImpactStage(const ImpactSpec& spec, const Simulation& sim, Communicator& comm,
              const std::vector<Species>& species, std::uint64_t step_limit,
              std::optional<SensorSettings> sensors);
  std::string name() const override { return "impact"; }
  void enter(Simulation& sim) override;
  void resume(Simulation& sim) override;
  void leave(Simulation& sim) override;
  std::uint64_t block_steps(const Simulation& sim) const override;
  bool done(Simulation& sim) override;
  double steps_left(std::uint64_t in_block) const override;
  std::string status() const override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& j) override;

  // Results.
  const std::string& end_reason() const { return reason_; }
  // Front samples (time since the start s, farthest x reached m) whenever it advanced, and the fitted front
  // speed over the middle half of the channel.
  const std::vector<std::pair<double, double>>& front() const { return front_; }
  double front_speed(double* stderr_out = nullptr) const;
  const ImpactStart& started() const { return start_; }
  double peak_kinetic() const { return peak_ke_; }
  // The dilation probe (Voronoi packing per depth, collective; the app provides it: MPI and Voro++ live
  // there). With one, the bed is measured at the start and at the end (dilation()).
  using PackingProbe = std::function<DepthPacking(const Simulation&)>;
  void set_packing_probe(PackingProbe probe) { probe_ = std::move(probe); }
  // %drho(z), z_SD, dz and both packing profiles (rank 0; null without a probe or before the end).
  const nlohmann::json& dilation() const { return dilation_; }
  SensorReducer* sensors() { return sensors_.get(); }
  // The sensors' sampling interval in steps ([sensors] every, or from the physics as the reducer picks it).
  std::uint64_t sensor_every() const;
  // Called at the end of the start sequence (the time origin of the wave), on every rank: outputs that
  // want the start state (the post dumps' origin frame). Not called when a run resumes.
  void on_start(std::function<void(Simulation&)> hook) { on_start_ = std::move(hook); }
  const SensorReducer* sensors() const { return sensors_.get(); }

 private:
  ImpactSpec spec_;
  Communicator& comm_;
  double base_r_, x_lo_, x_hi_, v_front_, max_time_, dt_ = 0, t0_ = 0;
  std::uint64_t block_, step_limit_;
  std::vector<double> density_;
  std::optional<SensorSettings> sensor_settings_;
  std::unique_ptr<SensorReducer> sensors_;
  double wave_speed_ = 0;  // for the sampling interval: the faster of v0 and the bed's sound speed
  SensorQuanta quanta_;
  nlohmann::json saved_sensors_;
  PackingProbe probe_;
  nlohmann::json start_packing_;  // DepthPacking at the start (every rank)
  SurfaceMarkers markers_;        // rank 0 (every rank after a restore)
  nlohmann::json dilation_;       // restored state, applied when resume() rebuilds the grid
  ImpactStart start_;
  std::vector<std::pair<double, double>> front_;
  double peak_ke_ = 0, last_ke_ = 0, t_now_ = 0, ke_quantum_ = 0;
  std::string reason_;
  std::function<void(Simulation&)> on_start_;
};

}  // namespace sid
