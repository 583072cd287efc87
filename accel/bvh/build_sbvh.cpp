// Spatial-split BVH builder (Stich, Friedrich & Dietrich 2009): at every node the best binned
// object split competes with the best binned spatial split, which cuts primitives at a plane
// and refers to each side from its own child with the exactly clipped box of that side. The
// spatial split is only tried where the object split's children overlap by more than
// `split_alpha` times the root's surface area, and references grow to at most
// `max_duplication` times the primitive count. Straddling references may be "unsplit" (put
// whole into one child) when that is cheaper. Leaves may refer to one primitive more than once
// across leaves; traversal stays exact since every reference tests the whole primitive.
//
// Triangles and polygons are clipped exactly (the box of the part on one side of the plane,
// rounded outwards by one float ulp); spheres and cones clip their boxes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "bvh/top_down.hpp"

namespace cb {
namespace {

struct Ref {
  Box3 box;      // the primitive's part inside this reference, bounded conservatively
  uint32_t pos;  // position in the builder's input
};

float down(double x) { return std::nextafter(float(x), -kInf); }
float up(double x) { return std::nextafter(float(x), kInf); }

// Box of the part of triangle (a, b, c) with coordinate `axis` on side `left` (<=) or right
// (>=) of `plane`, rounded outwards; empty when no part is there.
Box3 clip_triangle(const Vec3& a, const Vec3& b, const Vec3& c, int axis, float plane, bool left) {
  const Vec3 v[3] = {a, b, c};
  Box3 out;
  auto inside = [&](const Vec3& p) { return left ? p[axis] <= plane : p[axis] >= plane; };
  for (int i = 0; i < 3; ++i) {
    const Vec3& p = v[i];
    const Vec3& q = v[(i + 1) % 3];
    if (inside(p)) out.extend(p);
    if ((p[axis] < plane && q[axis] > plane) || (p[axis] > plane && q[axis] < plane)) {
      const double t = (double(plane) - p[axis]) / (double(q[axis]) - p[axis]);
      Box3 x;
      for (int k = 0; k < 3; ++k) {
        const double xk = double(p[k]) + (double(q[k]) - p[k]) * t;
        x.lo[k] = down(xk);
        x.hi[k] = up(xk);
      }
      x.lo[axis] = x.hi[axis] = plane;  // exactly on the plane
      out.extend(x);
    }
  }
  return out;
}

Box3 intersect(const Box3& a, const Box3& b) {
  Box3 r;
  r.lo = glm::max(a.lo, b.lo);
  r.hi = glm::min(a.hi, b.hi);
  return r;
}

bool is_empty(const Box3& b) {
  return !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z);
}

float overlap_area(const Box3& a, const Box3& b) {
  const Box3 r = intersect(a, b);
  return is_empty(r) ? 0.0f : r.surface_area();
}

class SpatialSplitBuilder {
 public:
  SpatialSplitBuilder(const PrimitiveSet& set, const std::vector<BuildPrim>& prims,
                      const BuildSettings& s)
      : set_(set), prims_(prims), s_(s) {}

  BuildTree run() {
    std::vector<Ref> refs(prims_.size());
    Box3 root;
    for (uint32_t i = 0; i < prims_.size(); ++i) {
      refs[i] = {prims_[i].box, i};
      root.extend(prims_[i].box);
    }
    min_overlap_ = s_.split_alpha * root.surface_area();
    const double cap = s_.max_duplication * double(prims_.size());
    const uint32_t budget = uint32_t(std::max(0.0, cap - double(prims_.size())));
    tree_.nodes.reserve(2 * prims_.size());
    tree_.root = build(std::move(refs), budget, 0);
    return std::move(tree_);
  }

 private:
  struct Split {
    double cost = kInf;
    int axis = -1;
    bool spatial = false;
    float plane = 0.0f;           // spatial: the cut
    uint32_t bin = 0;             // object: last bin on the left ...
    float bin_lo = 0.0f, bin_ext = 0.0f;  // ... of the centroid binning with this frame
    Box3 left, right;             // children's boxes
    uint32_t nl = 0, nr = 0;      // and reference counts
  };

  // Whole references bin by the primitive's centroid, as the binned builder does; cut ones by
  // the centre of their part's box.
  Vec3 centre(const Ref& r) const {
    const BuildPrim& p = prims_[r.pos];
    return r.box.lo == p.box.lo && r.box.hi == p.box.hi ? p.centroid : r.box.center();
  }

  // Clipped box of reference `r` on one side of `plane`.
  Box3 clip(const Ref& r, int axis, float plane, bool left) const {
    const uint32_t id = prims_[r.pos].id;
    Box3 part;
    switch (set_.type(id)) {
      case PrimType::triangle: {
        const auto& t = set_.triangle(id);
        part = clip_triangle(t.v0, t.v1, t.v2, axis, plane, left);
        break;
      }
      case PrimType::polygon:
        for (const auto& t : set_.polygon_triangles(id))
          part.extend(clip_triangle(t.v0, t.v1, t.v2, axis, plane, left));
        break;
      default:  // spheres and cones: their box is clipped
        part = r.box;
        if (left) part.hi[axis] = std::min(part.hi[axis], plane);
        else part.lo[axis] = std::max(part.lo[axis], plane);
        break;
    }
    Box3 out = intersect(part, r.box);
    if (left) out.hi[axis] = std::min(out.hi[axis], plane);
    else out.lo[axis] = std::max(out.lo[axis], plane);
    return out;
  }

  double sah(double inv_area, float al, uint32_t nl, float ar, uint32_t nr) const {
    return s_.traversal_cost +
           s_.intersection_cost * inv_area * (double(al) * nl + double(ar) * nr);
  }

  Split object_split(const std::vector<Ref>& refs, const Box3& box) const {
    Box3 cb;
    for (const Ref& r : refs) cb.extend(centre(r));
    const uint32_t nb = s_.bins, n = uint32_t(refs.size());
    const double inv_area = 1.0 / std::max(box.surface_area(), 1e-30f);
    Split best;
    std::vector<Box3>& bin_box = bin_box_;
    std::vector<uint32_t>& bin_count = bin_count_;
    std::vector<Box3>& right_box = right_box_;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = cb.lo[axis], ext = cb.hi[axis] - cb.lo[axis];
      if (!(ext > 0.0f)) continue;
      bin_box.assign(nb, Box3{});
      bin_count.assign(nb, 0);
      for (const Ref& r : refs) {
        const uint32_t b = bin_of(centre(r)[axis], lo, ext);
        bin_box[b].extend(r.box);
        bin_count[b]++;
      }
      right_box.assign(nb, Box3{});
      Box3 acc;
      for (uint32_t i = nb - 1; i > 0; --i) right_box[i] = acc = merge(acc, bin_box[i]);
      acc = Box3{};
      uint32_t count = 0;
      for (uint32_t i = 0; i + 1 < nb; ++i) {
        acc.extend(bin_box[i]);
        count += bin_count[i];
        if (count == 0 || count == n) continue;
        const double cost =
            sah(inv_area, acc.surface_area(), count, right_box[i + 1].surface_area(), n - count);
        if (cost < best.cost) {
          best = {cost, axis, false, 0.0f, i, lo, ext, acc, right_box[i + 1], count, n - count};
        }
      }
    }
    return best;
  }

  Split spatial_split(const std::vector<Ref>& refs, const Box3& box) const {
    const uint32_t nb = s_.bins, n = uint32_t(refs.size());
    const double inv_area = 1.0 / std::max(box.surface_area(), 1e-30f);
    Split best;
    std::vector<Box3>& bin_box = bin_box_;
    std::vector<uint32_t>& enter = bin_count_;
    std::vector<uint32_t>& exit = exit_;
    std::vector<Box3>& right_box = right_box_;
    for (int axis = 0; axis < 3; ++axis) {
      const float lo = box.lo[axis], ext = box.hi[axis] - box.lo[axis];
      if (!(ext > 0.0f)) continue;
      auto plane_of = [&](uint32_t i) { return lo + ext * float(i) / float(nb); };  // bin i's lower face
      auto bin_at = [&](float x) {
        uint32_t b = std::min(uint32_t(std::max((x - lo) / ext * float(nb), 0.0f)), nb - 1);
        // Keep the binning consistent with the planes: x lies in [plane_of(b), plane_of(b+1)).
        while (b > 0 && x < plane_of(b)) --b;
        while (b + 1 < nb && x >= plane_of(b + 1)) ++b;
        return b;
      };
      bin_box.assign(nb, Box3{});
      enter.assign(nb, 0);
      exit.assign(nb, 0);
      for (const Ref& r : refs) {
        const uint32_t b0 = bin_at(r.box.lo[axis]), b1 = bin_at(r.box.hi[axis]);
        enter[b0]++;
        exit[b1]++;
        Ref rest = r;
        for (uint32_t b = b0; b < b1; ++b) {  // cut off the part left of each inner plane
          const float cut = plane_of(b + 1);
          bin_box[b].extend(clip(rest, axis, cut, true));
          rest.box = clip(rest, axis, cut, false);
        }
        bin_box[b1].extend(rest.box);
      }
      right_box.assign(nb, Box3{});
      std::vector<uint32_t>& right_count = right_count_;
      right_count.assign(nb, 0);
      Box3 acc;
      uint32_t count = 0;
      for (uint32_t i = nb - 1; i > 0; --i) {
        acc.extend(bin_box[i]);
        count += exit[i];
        right_box[i] = acc;
        right_count[i] = count;
      }
      acc = Box3{};
      count = 0;
      for (uint32_t i = 0; i + 1 < nb; ++i) {
        acc.extend(bin_box[i]);
        count += enter[i];
        const uint32_t nr = right_count[i + 1];
        if (count == 0 || nr == 0 || (count == n && nr == n)) continue;
        const Box3 l = intersect(acc, box), r = intersect(right_box[i + 1], box);
        const double cost = sah(inv_area, l.surface_area(), count, r.surface_area(), nr);
        if (cost < best.cost) best = {cost, axis, true, plane_of(i + 1), 0, 0.0f, 0.0f, l, r, count, nr};
      }
    }
    return best;
  }

  uint32_t bin_of(float c, float lo, float ext) const {
    const float f = (c - lo) / ext * float(s_.bins);
    return std::min(uint32_t(std::max(f, 0.0f)), s_.bins - 1);
  }

  uint32_t make_leaf(uint32_t index, const std::vector<Ref>& refs) {
    tree_.nodes[index].first = uint32_t(tree_.prim_order.size());
    tree_.nodes[index].count = uint32_t(refs.size());
    for (const Ref& r : refs) tree_.prim_order.push_back(prims_[r.pos].id);
    return index;
  }

  // Builds the subtree of `refs`, which may add at most `budget` references by splitting.
  uint32_t build(std::vector<Ref> refs, uint32_t budget, uint32_t depth) {
    const uint32_t index = uint32_t(tree_.nodes.size());
    tree_.nodes.emplace_back();
    Box3 box;
    for (const Ref& r : refs) box.extend(r.box);
    tree_.nodes[index].box = box;
    const uint32_t n = uint32_t(refs.size());
    if (n <= 1) return make_leaf(index, refs);

    std::vector<Ref> left, right;
    const Split object = depth < kMaxBuildDepth ? object_split(refs, box) : Split{};
    Split best = object;
    if (object.axis >= 0 && budget > 0 && overlap_area(object.left, object.right) > min_overlap_) {
      const Split spatial = spatial_split(refs, box);
      if (spatial.cost < best.cost) best = spatial;
    }
    if (best.axis >= 0 && n <= s_.leaf_size && best.cost >= double(s_.intersection_cost) * n)
      return make_leaf(index, refs);
    if (best.spatial) {
      partition_spatial(refs, best, left, right);
      if (left.size() + right.size() > n + budget || left.empty() || right.empty()) {
        left.clear();  // over the duplication budget, or no real split: the object split
        right.clear();
        best = object;
      }
    }
    if (best.axis >= 0 && !best.spatial)
      for (const Ref& r : refs)
        (bin_of(centre(r)[best.axis], best.bin_lo, best.bin_ext) <= best.bin ? left : right)
            .push_back(r);
    if (best.axis < 0) {  // no split found: a leaf if it fits, else the object median
      if (n <= s_.leaf_size) return make_leaf(index, refs);
      Box3 cb;
      for (const Ref& r : refs) cb.extend(centre(r));
      const int axis = max_dimension(cb.extent());
      std::nth_element(refs.begin(), refs.begin() + n / 2, refs.end(), [&](const Ref& a, const Ref& b) {
        const float ca = centre(a)[axis], cbb = centre(b)[axis];
        return ca < cbb || (ca == cbb && a.pos < b.pos);  // a node holds a primitive once
      });
      left.assign(refs.begin(), refs.begin() + n / 2);
      right.assign(refs.begin() + n / 2, refs.end());
    }
    // The budget left after this split goes to the children in proportion to their size.
    const uint32_t added = uint32_t(left.size() + right.size() - n);
    const uint64_t rest = budget - std::min(budget, added);
    const uint32_t left_budget = uint32_t(rest * left.size() / (left.size() + right.size()));
    const uint32_t right_budget = uint32_t(rest - left_budget);
    refs.clear();
    refs.shrink_to_fit();
    const uint32_t c0 = build(std::move(left), left_budget, depth + 1);
    const uint32_t c1 = build(std::move(right), right_budget, depth + 1);
    tree_.nodes[index].child[0] = c0;
    tree_.nodes[index].child[1] = c1;
    return index;
  }

  // Distributes the references over the spatial split's plane: wholly left or right ones go
  // there; a straddling one is cut in two, unless putting it whole into one child costs less
  // against the split's children (reference unsplitting, Stich et al. section 4.3, decided in
  // reference order with the children updated as it goes).
  void partition_spatial(const std::vector<Ref>& refs, const Split& sp, std::vector<Ref>& left,
                         std::vector<Ref>& right) const {
    const int axis = sp.axis;
    Box3 lb = sp.left, rb = sp.right;
    double nl = sp.nl, nr = sp.nr;
    for (const Ref& r : refs) {
      if (r.box.hi[axis] <= sp.plane) {
        left.push_back(r);
        continue;
      }
      if (r.box.lo[axis] >= sp.plane) {
        right.push_back(r);
        continue;
      }
      const double split_cost = double(lb.surface_area()) * nl + double(rb.surface_area()) * nr;
      const Box3 l_whole = merge(lb, r.box), r_whole = merge(rb, r.box);
      const double to_left = double(l_whole.surface_area()) * nl + double(rb.surface_area()) * (nr - 1);
      const double to_right = double(lb.surface_area()) * (nl - 1) + double(r_whole.surface_area()) * nr;
      if (to_left < split_cost && to_left <= to_right) {
        left.push_back(r);
        lb = l_whole;
        nr -= 1;
      } else if (to_right < split_cost) {
        right.push_back(r);
        rb = r_whole;
        nl -= 1;
      } else {
        const Box3 lpart = clip(r, axis, sp.plane, true), rpart = clip(r, axis, sp.plane, false);
        if (!is_empty(lpart)) left.push_back({lpart, r.pos});
        if (!is_empty(rpart)) right.push_back({rpart, r.pos});
      }
    }
  }

  const PrimitiveSet& set_;
  const std::vector<BuildPrim>& prims_;
  const BuildSettings& s_;
  float min_overlap_ = 0.0f;
  // Scratch reused by every node (the build is serial).
  mutable std::vector<Box3> bin_box_, right_box_;
  mutable std::vector<uint32_t> bin_count_, exit_, right_count_;
  BuildTree tree_;
};

}  // namespace

BuildTree build_sbvh(const PrimitiveSet& set, std::vector<BuildPrim> prims, const BuildSettings& s) {
  return SpatialSplitBuilder(set, prims, s).run();
}

}  // namespace cb
