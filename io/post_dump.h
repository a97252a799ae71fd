#pragma once
// The decks' dump pair (MEASUREMENTS.md 7), one pair per output step, as LIGGGHTS 3.8.0 writes it:
//   post/dump<N>.post                   `dump custom`: id type x y z vx vy vz radius fx fy fz mass
//                                       c_stressed[1] .. c_stressed[6] (9 header lines, then a grain a line)
//   post_computes/dump_computes<N>.post `dump local` of `compute pair/gran/local id delta`: the columns
//                                       c_deltas[1] c_deltas[2] c_deltas[4] = id1 id2 delta, a contact a line
// sid writes full precision, grains sorted by id, contacts by (id1, id2) with id1 < id2. Readers locate the
// columns by name, so LIGGGHTS/LAMMPS dumps with other columns or order work.
#include <cstdint>
#include <string>
#include <vector>

#include "sensors/grain_frame.h"

namespace sid {

// The axes of a dump pair: sid's (x length, y width) or the authors' (x width, y length).
enum class PostAxes { kSid, kAuthors };
PostAxes post_axes_from(const std::string& name);  // "sid" | "authors"; throws otherwise

// What a [post] table sets.
struct PostSettings {
  std::uint64_t every = 0;  // steps between pairs; 0 = the sensors' sampling interval
  PostAxes axes = PostAxes::kSid;
};

std::string post_atoms_path(const std::string& dir, std::uint64_t step);
std::string post_contacts_path(const std::string& dir, std::uint64_t step);

// Writes both files of a frame given in sid's axes (directories created; each file replaced atomically).
void write_post_pair(const std::string& dir, const GrainFrame& f, PostAxes axes);

// The steps N with a DIR/post/dump<N>.post, ascending.
std::vector<std::uint64_t> list_post_steps(const std::string& dir);

// Reads one step's pair into sid's axes: the atoms file, and the contacts file when present (has_contacts).
GrainFrame read_post_pair(const std::string& dir, std::uint64_t step, PostAxes axes);

// The single files, in the file's own axes (for tests and other tools).
void write_post_atoms(const std::string& path, const GrainFrame& f);
void write_post_contacts(const std::string& path, const GrainFrame& f);
GrainFrame read_post_atoms(const std::string& path);
std::vector<GrainContact> read_post_contacts(const std::string& path, std::uint64_t* timestep = nullptr);

}  // namespace sid
