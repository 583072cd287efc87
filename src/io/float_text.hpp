// Shortest round-trip text for floats (std::to_chars): what the writers print, so that reading
// a written file back gives the same bits.
#pragma once

#include <charconv>
#include <string>

#include "core/math.hpp"

namespace cb {

inline void append_float(std::string& out, float x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

// " x y z" (each with a leading space).
inline void append_vec3(std::string& out, Vec3 v) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_float(out, v[i]);
  }
}

}  // namespace cb
