// The geometry of one uniform grid: its box, resolution and cell planes. Plane k of axis a is
// computed one way everywhere (build, entry location, DDA), so cell boxes and the traversal's
// plane distances agree bit for bit; the last plane is the box's upper face exactly.
#pragma once

#include <array>
#include <cstdint>

#include "core/bounds.hpp"

namespace cb {

struct GridGeom {
  Box3 box;
  std::array<int, 3> res{1, 1, 1};
  Vec3 cell{0.0f}, inv_cell{0.0f};  // inv_cell is 0 on a flat axis (one cell)

  GridGeom() = default;
  GridGeom(const Box3& b, std::array<int, 3> r) : box(b), res(r) {
    for (int a = 0; a < 3; ++a) {
      cell[a] = (box.hi[a] - box.lo[a]) / float(res[a]);
      inv_cell[a] = cell[a] > 0.0f ? 1.0f / cell[a] : 0.0f;
    }
  }

  uint32_t cell_count() const { return uint32_t(res[0]) * uint32_t(res[1]) * uint32_t(res[2]); }
  float plane(int a, int k) const {
    return k >= res[a] ? box.hi[a] : box.lo[a] + float(k) * cell[a];
  }
  uint32_t index(int x, int y, int z) const {
    return (uint32_t(z) * uint32_t(res[1]) + uint32_t(y)) * uint32_t(res[0]) + uint32_t(x);
  }
  Box3 cell_box(int x, int y, int z) const {
    return Box3{{plane(0, x), plane(1, y), plane(2, z)},
                {plane(0, x + 1), plane(1, y + 1), plane(2, z + 1)}};
  }
  // The cell of coordinate v on axis a, clamped into the grid (rounding may put v outside).
  int locate(int a, float v) const {
    const float f = (v - box.lo[a]) * inv_cell[a];
    if (!(f > 0.0f)) return 0;
    return f >= float(res[a]) ? res[a] - 1 : int(f);
  }
  // Most cells a line can enter: each step moves one index one way on one axis.
  uint32_t max_cells_on_line() const { return uint32_t(res[0] + res[1] + res[2] - 2); }
};

}  // namespace cb
