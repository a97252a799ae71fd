#pragma once
// LIGGGHTS `read_data` / `write_data` files, atom_style granular:
//   Atoms: id type diameter density x y z [ix iy iz]      Velocities: id vx vy vz wx wy wz
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace sid {

struct DataAtom {
  std::int64_t id = 0;
  int type = 1;  // 1-based LIGGGHTS type
  double diameter = 0, density = 0;
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
};

struct DataFile {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  int atom_types = 1;
  std::vector<DataAtom> atoms;  // in file order
};

// Throws std::runtime_error naming the file and line on any malformed content.
DataFile read_liggghts_data(const std::string& path);
// A LIGGGHTS/LAMMPS text dump (first frame) as a bed: needs columns id type x y z radius (velocities and
// omegas when present); density per type from `density_of_type` (dumps do not carry it).
DataFile read_liggghts_dump_as_bed(const std::string& path, const std::vector<double>& density_of_type);
// Whether `path` starts like a text dump ("ITEM: TIMESTEP").
bool is_liggghts_dump(const std::string& path);
void write_liggghts_data(const std::string& path, const DataFile& data, const std::string& title);

}  // namespace sid
