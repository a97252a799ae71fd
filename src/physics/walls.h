#pragma once
// Primitive plane walls (LIGGGHTS fix wall/gran primitive): infinite planes of a grain material.
#include <string>
#include <vector>

#include "core/domain.h"
#include "core/vec3.h"

namespace sid {

struct PlaneWall {
  std::string name;  // e.g. "xlo"
  Vec3 point;        // a point on the plane
  Vec3 normal;       // unit normal pointing into the domain
  int species = 0;   // wall material = this species (LIGGGHTS `type 1`)
};

// Builds walls named xlo, xhi, ylo, yhi, zlo, zhi on the faces of the domain box.
inline PlaneWall box_wall(const std::string& name, const Domain& d, int species) {
  const int axis = name[0] - 'x';
  const bool low = name.substr(1) == "lo";
  PlaneWall w;
  w.name = name;
  w.species = species;
  w.point = low ? d.lo : d.hi;
  w.normal = Vec3::Zero();
  w.normal[axis] = low ? 1.0 : -1.0;
  return w;
}

}  // namespace sid
