#pragma once
// The memory of one contact, stored per pair, wall contact and mover contact (physics/contact_law.h uses it).
#include "core/vec3.h"

namespace sid {

// Per-contact memory: tangential spring displacement xi and rolling spring torque M_h, global frame.
struct ContactHistory {
  Vec3 xi = Vec3::Zero();
  Vec3 Mh = Vec3::Zero();
  void clear() {
    xi.setZero();
    Mh.setZero();
  }
  bool empty() const { return xi.isZero(0) && Mh.isZero(0); }
};

}  // namespace sid
