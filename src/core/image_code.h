#pragma once
// Periodic image code of a particle copy: which periodic image of its source it is, per axis.
#include <array>
#include <cstdint>
#include <cstring>

namespace sid {

// Periodic image code per axis (-1, 0, +1), padded to 4 bytes so equality is one integer compare.
struct ImageCode {
  std::array<std::int8_t, 4> c{0, 0, 0, 0};
  std::int8_t operator[](int a) const { return c[a]; }
  std::int8_t& operator[](int a) { return c[a]; }
  std::uint32_t packed() const {
    std::uint32_t v;
    std::memcpy(&v, c.data(), 4);
    return v;
  }
  friend bool operator==(const ImageCode& a, const ImageCode& b) { return a.packed() == b.packed(); }
  friend bool operator<(const ImageCode& a, const ImageCode& b) { return a.c < b.c; }
};

}  // namespace sid
