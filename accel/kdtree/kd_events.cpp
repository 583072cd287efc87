// Making, sorting and merging the SAH build's event lists.
#include "accel/kdtree/kd_events.hpp"

#include <algorithm>
#include <iterator>

#include "accel/kdtree/kd_clip.hpp"

namespace cb {

bool append_events(const PrimitiveSet& prims, uint32_t id, const Box3& box, KdEventLists& out) {
  Box3 b;
  if (!clipped_bounds(prims, id, box, b)) return false;
  append_bounds_events(b, id, out);
  return true;
}

void append_bounds_events(const Box3& b, uint32_t id, KdEventLists& out) {
  for (int a = 0; a < 3; ++a) {
    if (b.lo[a] == b.hi[a]) {
      out[a].push_back({b.lo[a], id, KdEvent::planar});
    } else {
      out[a].push_back({b.lo[a], id, KdEvent::start});
      out[a].push_back({b.hi[a], id, KdEvent::end});
    }
  }
}

void sort_events(KdEventLists& lists) {
  for (auto& l : lists) std::sort(l.begin(), l.end());
}

void merge_events(KdEventLists& lists, KdEventLists&& extra) {
  for (int a = 0; a < 3; ++a) {
    if (extra[a].empty()) continue;
    std::vector<KdEvent> merged;
    merged.reserve(lists[a].size() + extra[a].size());
    std::merge(lists[a].begin(), lists[a].end(), extra[a].begin(), extra[a].end(),
               std::back_inserter(merged));
    lists[a] = std::move(merged);
    extra[a] = {};
  }
}

}  // namespace cb
