// The cells of a uniform grid that a cone may meet (accel/common/cone_walk.hpp): every cell in
// the index range of the cone's bounding box, widened by one cell each way against rounding in
// the location, whose box passes the cone's test (each test counted as a bound_box test).
#pragma once

#include <algorithm>

#include "accel/common/cone_walk.hpp"
#include "accel/common/grid_geom.hpp"
#include "core/stats.hpp"

namespace cb {

// cell(index) for each cell of `geom` whose box the cone may meet, in index order.
template <class Stats, class Cell>
void for_cone_cells(const GridGeom& geom, const PreparedCone& cone, Stats& stats, Cell&& cell) {
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, geom.locate(a, cone.bounds().lo[a]) - 1);
    hi[a] = std::min(geom.res[a] - 1, geom.locate(a, cone.bounds().hi[a]) + 1);
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        if constexpr (Stats::counting) stats.add(Counter::bound_box);
        if (cone.overlaps(geom.cell_box(x, y, z))) cell(geom.index(x, y, z));
      }
}

}  // namespace cb
