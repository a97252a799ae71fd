#pragma once
// One output step of every grain as the decks' dump pair holds it (MEASUREMENTS.md 7): the per-grain state
// with its LIGGGHTS stress/atom, and the particle-particle contacts with their overlaps. Plain data, no
// files: io/post_dump.h reads and writes it, `sid run` fills it from a Simulation, `sid measure` feeds the
// sensor grid from it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "physics/force_compute.h"

namespace sid {

struct GrainState {
  std::int64_t id = 0;
  int type = 1;
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), f = Vec3::Zero();
  double radius = 0, mass = 0;
  // LIGGGHTS compute stress/atom, pressure x volume (Pa m^3): -(m v_a v_b + W_ab), xx yy zz xy xz yz.
  std::array<double, 6> stress{};
};

struct GrainContact {
  std::int64_t id1 = 0, id2 = 0;  // id1 < id2
  double delta = 0;               // overlap (m)
};

struct GrainFrame {
  std::uint64_t timestep = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();
  std::array<std::string, 3> bounds = {"ff", "pp", "fm"};  // LIGGGHTS boundary codes per axis
  std::vector<GrainState> grains;                          // sorted by id
  std::vector<GrainContact> contacts;                      // sorted by (id1, id2), each pair once
  bool has_contacts = false;                               // the local dump was there
};

// sid's frame (x length, y width) <-> the authors' (x width, y length): x and y swapped in positions,
// velocities, forces and box bounds, and xx <-> yy, xz <-> yz in the stress. Its own inverse.
GrainFrame swap_xy(GrainFrame f);

// The particle-particle contacts from positions and radii alone (|x_i - x_j| < r_i + r_j, the nearest
// image along periodic axes), for dumps without the local one. Sorted, each pair once.
std::vector<GrainContact> contacts_from_positions(const GrainFrame& f);

class Simulation;
// What a force pass's contacts give this rank's owned grains: the pair part of stress/atom (LIGGGHTS'
// ev_tally_xyz: half of (x_i - x_j) (x) F_i to each side, xx yy zz xy xz yz) and every particle-particle
// contact with an owned side (one seen from two ranks or through two copies appears more than once:
// merge_frame dedupes after a gather). Wall contacts do not enter stress/atom, as in LIGGGHTS 3.8.0
// (fix wall/gran adds no per-atom virial; docs/measurements.md).
// A kinematic mover's contacts are recorded once, on the rank owning the free grain, where the mover may be
// a ghost: its half of the virial travels by id and is added on rank 0 (merge_frame), in a fixed order.
struct MoverVirial {
  std::int64_t id = 0, partner = 0;
  std::array<double, 6> w{};
};
struct StepContacts {
  std::vector<std::int64_t> ids;              // the owned grains then (a rebuild may reorder the store since)
  std::vector<std::array<double, 6>> virial;  // per owned grain, in the order of ids
  std::vector<GrainContact> contacts;
  std::vector<MoverVirial> movers;
};
StepContacts step_contacts(const Simulation& sim, const std::vector<ContactRecord>& records);
// This rank's part of a frame now (owned grains, store order): stress/atom -(m v (x) v + W) from the current
// velocities and the step's virial.
GrainFrame local_grain_frame(const Simulation& sim, const StepContacts& c);
// The gathered frame on rank 0: grains sorted by id, contacts by (id1, id2) each pair once, the movers'
// virial halves subtracted from their stress/atom.
void merge_frame(GrainFrame& f, std::vector<MoverVirial> movers);

}  // namespace sid
