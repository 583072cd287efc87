// A ray with the per-ray constants the exact kernels need, computed once per query: the
// reciprocal direction and its signs (slab test) and the shear of the watertight triangle test
// (Woop, Benthin & Wald 2013).
#pragma once

#include <cmath>

#include "core/ray.hpp"

namespace cb {

struct PreparedRay {
  Vec3 org, dir, inv_dir;
  float tmin, tmax;
  int sign[3];          // 1 where the direction component is negative (or -0)
  int kx, ky, kz;       // kz: dominant axis; kx, ky chosen to keep the winding
  float sx, sy, sz;     // shear constants

  explicit PreparedRay(const Ray& r) : org(r.org), dir(r.dir), tmin(r.tmin), tmax(r.tmax) {
    for (int i = 0; i < 3; ++i) {
      inv_dir[i] = 1.0f / dir[i];  // ±inf for a zero component; the slab test copes
      sign[i] = std::signbit(dir[i]) ? 1 : 0;
    }
    kz = max_dimension(glm::abs(dir));
    kx = kz + 1 == 3 ? 0 : kz + 1;
    ky = kx + 1 == 3 ? 0 : kx + 1;
    if (dir[kz] < 0.0f) std::swap(kx, ky);
    sx = dir[kx] / dir[kz];
    sy = dir[ky] / dir[kz];
    sz = inv_dir[kz];  // 1 / dir[kz], already divided out above
  }
};

}  // namespace cb
