// The SAH kd-tree builder in O(N log N) (Wald & Havran 2006): events sorted once per axis at the
// root, one sweep over a node's three sorted lists to find the cheapest plane, and the lists
// handed down to the children by a stable filter, only the primitives that straddle the plane
// being clipped again (perfect splits) and their few new events sorted and merged in.
//
// Membership: a primitive is in a child when it overlaps the child's padded box (exactly), as
// in the octree, except where all it has beyond the plane is within the padding of it: then it
// is on its own side only (one lying in the plane: below). A primitive touching the plane at a
// vertex or an edge, as a mesh's triangles do at every plane through their shared vertices, is
// so referenced once, not on both sides. That is exact because the walk (kdtree.hpp) visits
// both children wherever the ray passes within twice the padding of the plane, where such a
// sliver lies, and the cost estimate counts them so. The events are the primitives' parts
// inside the padded node box, which lets most primitives be placed from their events alone.
//
// Large nodes build their two subtrees in parallel (oneTBB), the above one into a tree of its
// own spliced in after the below one, so the arrays are those of the serial build, node for
// node, whatever the thread count.
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <limits>

#include "accel/kdtree/kd_build.hpp"
#include "accel/kdtree/kd_clip.hpp"
#include "accel/kdtree/kd_events.hpp"
#include "accel/common/overlap.hpp"
#include "core/error.hpp"

namespace cb {
namespace {

constexpr uint8_t kBelow = 1, kAbove = 2;

// A node holding at least this many references builds its children's subtrees as parallel
// tasks (enough work per task to pay for the splice).
constexpr std::size_t kParallelRefs = 512;

struct Split {
  int axis = -1;  // -1: no split beats the leaf
  float pos = 0.0f;
  double cost = 0.0;
};

// Surface area of a box as a function of its extent t on `axis`: 2 (t (eb + ec) + eb ec) in
// double, with eb, ec its other two extents.
struct AreaOnAxis {
  double sum, product;
  AreaOnAxis(const Box3& box, int axis) {
    const Vec3 e = box.extent();
    const double eb = e[(axis + 1) % 3], ec = e[(axis + 2) % 3];
    sum = eb + ec, product = eb * ec;
  }
  double operator()(double t) const { return 2.0 * (t * sum + product); }
};

// A node's primitives and their events; `with_events` counts the primitives that have events
// (the others are in the list through the padding of the overlap test only).
struct NodeLists {
  std::vector<uint32_t> ids;
  KdEventLists ev;
  std::size_t with_events = 0;
};

// One thread's scratch: per primitive id, valid for the node the thread is splitting (no task
// runs on the thread in between), and the straddlers' new events, reused from node to node.
struct Scratch {
  std::vector<uint8_t> side;
  std::vector<float> lo, hi;
  KdEventLists fresh[2];
  explicit Scratch(std::size_t count) : side(count, 0), lo(count, 0.0f), hi(count, 0.0f) {}
};

// Counts the primitives that have events: one start or planar event each on any axis.
std::size_t count_with_events(const std::vector<KdEvent>& list) {
  std::size_t n = 0;
  for (const KdEvent& e : list) n += e.type() != KdEvent::end;
  return n;
}

// Merges the sorted `extra` into the sorted `list` in place, from the back. The two share no
// event (no primitive), so the result is std::merge's.
void merge_from_back(std::vector<KdEvent>& list, const std::vector<KdEvent>& extra) {
  if (extra.empty()) return;
  std::size_t i = list.size(), j = extra.size();
  list.resize(i + j);
  for (std::size_t w = i + j; j > 0;) {
    if (i > 0 && extra[j - 1] < list[i - 1]) list[--w] = list[--i];
    else list[--w] = extra[--j];
  }
}

struct SahBuilder {
  const PrimitiveSet& prims;
  SahCosts costs;
  KdLimits limits;
  bool parallel;
  tbb::enumerable_thread_specific<Scratch> scratch;

  SahBuilder(const PrimitiveSet& p, const SahCosts& c, const KdLimits& l, bool par)
      : prims(p), costs(c), limits(l), parallel(par), scratch([n = p.size()] { return Scratch(n); }) {}

  // The SAH cost of splitting `box` at x[axis] = pos with these many primitives on each side.
  double split_cost(const Box3& box, const AreaOnAxis& area_of, double area, int axis, float pos,
                    double below, double above) const {
    const double pb = area_of(double(pos) - double(box.lo[axis])) / area;
    const double pa = area_of(double(box.hi[axis]) - double(pos)) / area;
    const double c = costs.traversal + costs.intersection * (pb * below + pa * above);
    return below == 0.0 || above == 0.0 ? c * (1.0 - costs.empty_bonus) : c;
  }

  static double area_of_box(const Box3& box) { return AreaOnAxis(box, 0)(box.extent()[0]); }

  // The cheapest plane strictly inside the node, if it beats a leaf. At each event position p
  // three planes are candidates: p itself, where what ends or lies at p is below and what
  // starts there above (assign_sides), and p -/+ 2 pad when no other event is that close: the
  // empty-space cuts at a primitive's bounds. Primitives without events (in the list through
  // the padding of the overlap test, nothing of them inside the padded box) count on both
  // sides.
  Split best_split(const Box3& box, const NodeLists& node) const {
    const std::size_t count = node.ids.size(), with_events = node.with_events;
    const double others = double(count - with_events);
    Split best{-1, 0.0f, costs.intersection * double(count)};
    const double area = area_of_box(box);
    if (!(area > 0.0)) return best;
    const float delta = 2.0f * limits.pad;
    for (int a = 0; a < 3; ++a) {
      const AreaOnAxis area_of(box, a);
      const auto consider = [&](float q, double below, double above) {
        // A plane within reach of the node's faces (twice the padding) separates nothing the
        // walk does not visit on both sides.
        if (!(q > box.lo[a] + delta && q < box.hi[a] - delta)) return;
        const double c = split_cost(box, area_of, area, a, q, below + others, above + others);
        if (c < best.cost) best = {a, q, c};
      };
      const std::vector<KdEvent>& list = node.ev[a];
      const std::size_t size = list.size();
      // Before the events at p: nl starts before p, nr does not end before p.
      double nl = 0.0, nr = double(with_events);
      float prev = -kInf;
      for (std::size_t i = 0; i < size;) {
        const float p = list[i].pos;
        // The events at p, sorted ends, planars, starts.
        std::size_t count_at[3] = {0, 0, 0};
        for (; i < size && list[i].pos == p; ++i) ++count_at[list[i].type()];
        const double ends = double(count_at[KdEvent::end]);
        const double planars = double(count_at[KdEvent::planar]);
        const double starts = double(count_at[KdEvent::start]);
        const float next = i < size ? list[i].pos : kInf;
        const double nl_after = nl + starts + planars, nr_after = nr - ends - planars;
        if (prev < p - 2.0f * delta) consider(p - delta, nl, nr);
        consider(p, nl + planars, nr_after);
        if (next > p + 2.0f * delta) consider(p + delta, nl_after, nr_after);
        nl = nl_after, nr = nr_after, prev = p;
      }
    }
    return best;
  }

  // side[id] for every primitive of the list: from its events on the split axis when it ends
  // (or starts) within the padding beyond the plane or anywhere before it, by the exact test
  // otherwise; how many primitives each child gets, and how many of those only on its side
  // have events.
  void assign_sides(const Box3& box, const Split& s, const NodeLists& node, Scratch& sc,
                    std::size_t (&in_child_count)[2], std::size_t (&only_with_events)[2]) const {
    for (const uint32_t id : node.ids) sc.lo[id] = kInf, sc.hi[id] = -kInf;
    for (const KdEvent& e : node.ev[s.axis]) {
      if (e.type() != KdEvent::end) sc.lo[e.prim()] = e.pos;
      if (e.type() != KdEvent::start) sc.hi[e.prim()] = e.pos;
    }
    const Box3 b = below_box(box, s.axis, s.pos), a = above_box(box, s.axis, s.pos);
    for (const uint32_t id : node.ids) {
      const float lo = sc.lo[id], hi = sc.hi[id];
      const bool has_events = lo <= hi;
      if (has_events && hi <= s.pos + limits.pad) sc.side[id] = kBelow;
      else if (has_events && lo >= s.pos - limits.pad) sc.side[id] = kAbove;
      else
        sc.side[id] = uint8_t((in_child(prims, id, b, limits.pad) ? kBelow : 0) |
                              (in_child(prims, id, a, limits.pad) ? kAbove : 0));
      in_child_count[0] += (sc.side[id] & kBelow) != 0;
      in_child_count[1] += (sc.side[id] & kAbove) != 0;
      only_with_events[0] += has_events && sc.side[id] == kBelow;
      only_with_events[1] += has_events && sc.side[id] == kAbove;
    }
  }

  // The lists of both children, made from `node`'s, which the below child's take over: a
  // stable filter writes its entries in place, behind the ones still to be read. A primitive
  // only on one side keeps its events as they are (its part inside the padded node box is
  // inside the padded child box); one on both sides is clipped again to each padded child box,
  // and its new events are sorted and merged in.
  void child_lists(NodeLists& node, const Box3 (&child)[2], std::size_t above_size,
                   const std::size_t (&only_with_events)[2], Scratch& sc,
                   NodeLists (&out)[2]) const {
    std::size_t above_only = 0;
    for (int c = 0; c < 2; ++c) {
      KdEventLists& fresh = sc.fresh[c];
      for (auto& l : fresh) l.clear();
      const Box3 clip = padded(child[c], limits.pad);
      out[c].with_events = only_with_events[c];
      for (const uint32_t id : node.ids)
        if (sc.side[id] == (kBelow | kAbove))
          out[c].with_events += append_events(prims, id, clip, fresh);
      sort_events(fresh);
    }
    std::vector<uint32_t>& ids = node.ids;
    out[1].ids.reserve(above_size);
    std::size_t kept = 0;
    for (const uint32_t id : ids) {
      const uint8_t s = sc.side[id];
      if (s & kAbove) out[1].ids.push_back(id);
      if (s & kBelow) ids[kept++] = id;
      above_only += s == kAbove;
    }
    ids.resize(kept);
    out[0].ids = std::move(ids);
    for (int a = 0; a < 3; ++a) {
      std::vector<KdEvent>& list = node.ev[a];
      // At most two events per primitive and axis.
      out[1].ev[a].reserve(2 * above_only + sc.fresh[1][a].size());
      std::size_t below = 0;
      for (const KdEvent& e : list) {
        const uint8_t s = sc.side[e.prim()];
        if (s == kBelow) list[below++] = e;
        else if (s == kAbove) out[1].ev[a].push_back(e);
      }
      list.resize(below);
      merge_from_back(list, sc.fresh[0][a]);
      merge_from_back(out[1].ev[a], sc.fresh[1][a]);
      out[0].ev[a] = std::move(list);
    }
  }

  // `sc` is the calling thread's scratch (a task looks its own up).
  void build(KdWriter& writer, Scratch& sc, uint32_t n, const Box3& box, int depth,
             NodeLists node) {
    if (node.ids.empty() || depth >= limits.max_depth ||
        max_component(box.extent()) < 4.0f * limits.pad)
      return writer.leaf(n, node.ids, depth);
    const Split s = best_split(box, node);
    if (s.axis < 0) return writer.leaf(n, node.ids, depth);
    const Box3 child[2] = {below_box(box, s.axis, s.pos), above_box(box, s.axis, s.pos)};
    NodeLists lists[2];
    const std::size_t refs = node.ids.size();
    {
      std::size_t in_side[2] = {0, 0}, only_with_events[2] = {0, 0};
      assign_sides(box, s, node, sc, in_side, only_with_events);
      // The estimate misses what the padding adds near the plane (many primitives bunched
      // within it, as in a pile of coincident spheres): the split is made only if it still
      // beats the leaf with the children's real counts.
      if (!(split_cost(box, AreaOnAxis(box, s.axis), area_of_box(box), s.axis, s.pos,
                       double(in_side[0]), double(in_side[1])) <
            costs.intersection * double(node.ids.size())))
        return writer.leaf(n, node.ids, depth);
      child_lists(node, child, in_side[1], only_with_events, sc, lists);
    }
    const uint32_t first =
        writer.split(n, s.axis, s.pos, refs, lists[0].ids.size(), lists[1].ids.size());
    node = {};
    if (parallel && refs >= kParallelRefs) {
      KdTreeData above;
      tbb::parallel_invoke(
          [&] { build(writer, scratch.local(), first, child[0], depth + 1, std::move(lists[0])); },
          [&] {
            KdWriter above_writer(above, limits, writer.totals());
            build(above_writer, scratch.local(), 0, child[1], depth + 1, std::move(lists[1]));
          });
      writer.splice_above(n, above);
      return;
    }
    build(writer, sc, first, child[0], depth + 1, std::move(lists[0]));
    build(writer, sc, writer.above(n), child[1], depth + 1, std::move(lists[1]));
  }
};

// Every primitive with its events clipped to the padded root box, sorted: the clipping and the
// sorting in parallel (the order is total, so the sorted lists are the same however made).
NodeLists root_lists(const PrimitiveSet& prims, const Box3& root, float pad) {
  const uint32_t count = prims.size();
  std::vector<Box3> clipped(count);
  std::vector<uint8_t> inside(count);
  const Box3 clip = padded(root, pad);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, count, 1024),
                    [&](const tbb::blocked_range<uint32_t>& r) {
                      for (uint32_t i = r.begin(); i < r.end(); ++i)
                        inside[i] = clipped_bounds(prims, i, clip, clipped[i]);
                    });
  NodeLists node;
  node.ids.resize(count);
  for (auto& l : node.ev) l.reserve(2 * std::size_t(count));
  for (uint32_t i = 0; i < count; ++i) {
    node.ids[i] = i;
    if (inside[i]) append_bounds_events(clipped[i], i, node.ev);
  }
  tbb::parallel_for(0, 3, [&](int a) { tbb::parallel_sort(node.ev[a].begin(), node.ev[a].end()); });
  node.with_events = count_with_events(node.ev[0]);
  return node;
}

void build_from_root(const PrimitiveSet& prims, const Box3& root, const SahCosts& costs,
                     const KdLimits& limits, bool parallel, KdWriter& writer) {
  SahBuilder b(prims, costs, limits, parallel);
  b.build(writer, b.scratch.local(), 0, root, 0, root_lists(prims, root, limits.pad));
}

}  // namespace

void build_kd_sah(const PrimitiveSet& prims, const Box3& root, const SahCosts& costs,
                  const KdLimits& limits, KdTreeData& out) {
  const uint32_t count = prims.size();
  if (count >= KdEvent::kMaxPrims)
    throw UsageError("strategy 'kdtree': the SAH builder takes fewer than 2^30 primitives, got " +
                     std::to_string(count));
  KdWriter writer(out, limits, count);  // refuses a reference cap below the count at once
  if (count >= kParallelRefs) {
    try {
      KdTotals totals;
      totals.refs = int64_t(count);
      {
        KdWriter shared(out, limits, totals);
        build_from_root(prims, root, costs, limits, true, shared);
      }
      // The serial order appends every split node and its children before the last node, and
      // its reference total exceeds the final one by at most the drops.
      if (out.nodes.size() <= limits.max_nodes &&
          out.ids.size() + totals.refs_dropped <= limits.max_refs)
        return;
    } catch (const KdOverCap&) {
    }
    out = KdTreeData{};
    KdWriter again(out, limits, count);
    build_from_root(prims, root, costs, limits, false, again);
    return;
  }
  build_from_root(prims, root, costs, limits, false, writer);
}

}  // namespace cb
