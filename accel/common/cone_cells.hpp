// The cells of a uniform grid that a cone may meet (accel/common/cone_walk.hpp), layer by layer
// along the axis the cone runs most along: in each layer of cells, those in the index range of
// the box of the cone's part that can reach the layer, widened by one cell each way against
// rounding in the location, whose box passes the cone's test (each test counted as a bound_box
// test). The cells tested grow with the cone's volume, not with its bounding box's.
#pragma once

#include <algorithm>
#include <cmath>

#include "accel/common/cone_walk.hpp"
#include "accel/common/grid_geom.hpp"
#include "core/stats.hpp"

namespace cb {

// cell(index) for each cell of `geom` whose box the cone may meet, layer by layer.
template <class Stats, class Cell>
void for_cone_cells(const GridGeom& geom, const PreparedCone& cone, Stats& stats, Cell&& cell) {
  const ConeSpec& c = cone.query().cone;
  int a = 0;  // the layers' axis: the one the cone's axis runs most along
  for (int k = 1; k < 3; ++k)
    if (std::fabs(c.axis[k]) > std::fabs(c.axis[a])) a = k;
  const int b = (a + 1) % 3, d = (a + 2) % 3;
  // A point of the solid at axial distance t lies within reach of the axis' point along a.
  const double reach = cone.max_radius() * std::sqrt(std::max(0.0, 1.0 - c.axis[a] * c.axis[a]));
  const int first = std::max(0, geom.locate(a, cone.bounds().lo[a]) - 1);
  const int last = std::min(geom.res[a] - 1, geom.locate(a, cone.bounds().hi[a]) + 1);
  for (int layer = first; layer <= last; ++layer) {
    // The axial distances at which the solid can reach the layer's slab on axis a.
    const double p0 = double(geom.plane(a, layer)) - c.apex[a] - reach;
    const double p1 = double(geom.plane(a, layer + 1)) - c.apex[a] + reach;
    const double t0 = std::min(p0 / c.axis[a], p1 / c.axis[a]);
    const double t1 = std::max(p0 / c.axis[a], p1 / c.axis[a]);
    const Box3 part = cone.bounds_between(t0 - 1e-9 * std::fabs(t0), t1 + 1e-9 * std::fabs(t1));
    if (part.empty()) continue;
    const int lo_b = std::max(0, geom.locate(b, part.lo[b]) - 1);
    const int hi_b = std::min(geom.res[b] - 1, geom.locate(b, part.hi[b]) + 1);
    const int lo_d = std::max(0, geom.locate(d, part.lo[d]) - 1);
    const int hi_d = std::min(geom.res[d] - 1, geom.locate(d, part.hi[d]) + 1);
    for (int j = lo_d; j <= hi_d; ++j)
      for (int i = lo_b; i <= hi_b; ++i) {
        int at[3];
        at[a] = layer, at[b] = i, at[d] = j;
        if constexpr (Stats::counting) stats.add(Counter::bound_box);
        if (cone.overlaps(geom.cell_box(at[0], at[1], at[2])))
          cell(geom.index(at[0], at[1], at[2]));
      }
  }
}

}  // namespace cb
