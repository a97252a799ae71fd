#pragma once
// LIGGGHTS/LAMMPS text dumps: `id type x y z vx vy vz fx fy fz omegax omegay omegaz radius`, full precision,
// sorted by id. Readable by OVITO, LIGGGHTS' own tools and MATLAB scripts.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/simulation.h"

namespace sid {

struct DumpAtom {
  std::int64_t id = 0;
  int type = 1;
  Vec3 x, v, f, w;
  double radius = 0;
};

struct DumpFrame {
  std::uint64_t timestep = 0;
  Vec3 lo, hi;
  std::string bounds = "ff pp ff";
  std::vector<DumpAtom> atoms;  // sorted by id
};

DumpFrame dump_frame(const Simulation& sim);
// The frame of `sim` without its atoms (step, box, boundaries).
DumpFrame dump_header(const Simulation& sim);
DumpAtom dump_atom(const ParticleStore& s, std::size_t i);
void write_dump(const std::string& path, const DumpFrame& frame);
// Appends one frame to an open trajectory file (multi-frame LIGGGHTS dump).
void append_dump(std::FILE* f, const DumpFrame& frame);
// The same in parts: the header of a frame of n atoms, then its atoms (in id order) in any number of calls.
void append_dump_header(std::FILE* f, const DumpFrame& header, std::size_t n);
void append_dump_atoms(std::FILE* f, const std::vector<DumpAtom>& atoms);
// Reads the first frame; columns are located by name, so LIGGGHTS dumps with any column order work.
DumpFrame read_dump(const std::string& path);

}  // namespace sid
