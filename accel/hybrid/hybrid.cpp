// `hybrid` construction: the top grid by λ or an explicit resolution, crowded cells refined
// recursively (per-level resolution or λ), under caps on total cells and references.
#include "accel/hybrid/hybrid.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "accel/common/cell_params.hpp"
#include "accel/common/memory_info.hpp"
#include "accel/common/param_checks.hpp"

namespace cb {
namespace {

// Most references a refinement may make per reference of the cell it refines.
constexpr uint64_t kMaxRefGrowth = 32;

struct HybridBuilder {
  const PrimitiveSet& prims;
  Assign mode;
  float pad;
  uint32_t threshold;
  uint32_t max_depth;
  double sub_lambda;
  std::vector<int> level_resolution;  // per level below the top; the last one repeats
  uint64_t max_cells, max_refs;
  std::vector<HybridGrid>& grids;
  std::vector<HybridCell>& cells;
  std::vector<uint32_t>& ids;
  uint64_t refs_in_lists = 0;  // references held by not yet finished cell lists

  std::array<int, 3> sub_resolution(const Box3& box, uint32_t n, uint32_t level) const {
    if (!level_resolution.empty()) {
      const int k = level_resolution[std::min<std::size_t>(level - 1, level_resolution.size() - 1)];
      return {k, k, k};
    }
    const uint64_t room = max_cells - std::min<uint64_t>(max_cells, cells.size());
    return resolution_for(box, n, sub_lambda, std::max<uint64_t>(room, 1)).res;
  }

  void check_cells(uint64_t more) const {
    if (cells.size() + more > max_cells)
      throw UsageError("strategy 'hybrid': more than max_cells=" + std::to_string(max_cells) +
                       " cells over all levels; lower lambda, sub_lambda or max_depth, or raise "
                       "max_cells");
  }

  uint32_t make_grid(const GridGeom& geom, const CellLists& lists, uint32_t level) {
    const uint32_t g = uint32_t(grids.size());
    const uint32_t first = uint32_t(cells.size());
    check_cells(geom.cell_count());
    grids.push_back({geom, first, level});
    cells.resize(cells.size() + geom.cell_count());
    for (int z = 0; z < geom.res[2]; ++z)
      for (int y = 0; y < geom.res[1]; ++y)
        for (int x = 0; x < geom.res[0]; ++x) {
          const uint32_t c = geom.index(x, y, z);
          const uint32_t b = lists.offsets[c], n = lists.offsets[c + 1] - b;
          const std::span<const uint32_t> list(lists.ids.data() + b, n);
          const Box3 box = geom.cell_box(x, y, z);  // exact: the planes must match
          // A cell smaller than the padding of its subcells' boxes cannot be separated: the
          // padded subcells nearly coincide (far from the origin the padding can exceed it).
          if (n > threshold && level < max_depth && max_component(box.extent()) >= 4.0f * pad) {
            const GridGeom sub(box, sub_resolution(box, n, level + 1));
            if (sub.cell_count() > 1) {
              check_cells(sub.cell_count());  // before assigning, not after
              CellLists sub_lists = assign_cells(sub, prims, list, mode, pad,
                                                 max_refs - std::min(max_refs, budget_used()),
                                                 "hybrid");
              // Nor when it multiplies the cell's references by more than kMaxRefGrowth
              // (primitives crossing in one spot would otherwise be listed in every sub-cell).
              if (separable(sub_lists, list) > threshold &&
                  sub_lists.ids.size() <= kMaxRefGrowth * uint64_t(n)) {
                refs_in_lists += sub_lists.ids.size();
                const uint32_t child = make_grid(sub, sub_lists, level + 1);
                refs_in_lists -= sub_lists.ids.size();
                cells[first + c] = {child, kHybridSub};
                continue;
              }
            }
          }
          cells[first + c] = {uint32_t(ids.size()), n};
          ids.insert(ids.end(), list.begin(), list.end());
        }
    return g;
  }

  uint64_t budget_used() const { return ids.size() + refs_in_lists; }

  // The primitives of a cell (`list`, ascending) that its refinement separates: those missing
  // from some subcell. The ones in every subcell would be in every leaf below, so when no more
  // than `threshold` remain, refining only multiplies references (with bounding boxes, a few
  // large primitives over a small scene filled max_refs); the octree uses the same rule.
  static std::size_t separable(const CellLists& l, std::span<const uint32_t> list) {
    std::vector<uint32_t> in_cells(list.size(), 0);
    for (const uint32_t id : l.ids)
      ++in_cells[std::size_t(std::lower_bound(list.begin(), list.end(), id) - list.begin())];
    const uint32_t all = uint32_t(l.offsets.size() - 1);
    return std::size_t(std::count_if(in_cells.begin(), in_cells.end(),
                                     [&](uint32_t k) { return k < all; }));
  }
};

}  // namespace

HybridGrids::HybridGrids(const PrimitiveSet& prims, const Params& params)
    : MailboxedStrategy(params.get<bool>("mailbox")), prims_(prims), params_(params.json()) {
  const auto start = std::chrono::steady_clock::now();
  const uint64_t max_cells = max_cells_param("hybrid", params);
  const uint64_t max_refs = max_refs_param("hybrid", params);
  const double lambda = positive_param("hybrid", params, "lambda");
  std::vector<int> level_res;
  for (const auto& v : params_["level_resolution"]) {
    if (!v.is_number_integer() || v.get<int64_t>() < 1 || v.get<int64_t>() > 1024)
      throw UsageError("strategy 'hybrid': parameter 'level_resolution' needs integers in "
                       "[1, 1024], got " + params_["level_resolution"].dump());
    level_res.push_back(v.get<int>());
  }
  HybridBuilder b{prims,
                  parse_assign(params.get<std::string>("assign")),
                  0.0f,
                  uint32_t(int_param("hybrid", params, "threshold", 0, 1 << 30)),
                  uint32_t(int_param("hybrid", params, "max_depth", 0, 8)),
                  positive_param("hybrid", params, "sub_lambda"),
                  level_res,
                  max_cells,
                  max_refs,
                  grids_,
                  cells_,
                  ids_};
  pad_ = b.pad = overlap_pad(prims.scene_bounds());
  if (prims.size() > 0) {
    const Box3 box = padded(prims.scene_bounds(), pad_);
    const Resolution res = top_resolution("hybrid", params, box, prims.size(), lambda, max_cells);
    clamped_ = res.clamped;
    const GridGeom top(box, res.res);
    std::vector<uint32_t> all(prims.size());
    std::iota(all.begin(), all.end(), 0u);
    CellLists lists = assign_cells(top, prims, all, b.mode, pad_, max_refs, "hybrid");
    b.refs_in_lists = lists.ids.size();
    b.make_grid(top, lists, 0);
  }
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                  .count();
}

uint64_t HybridGrids::max_cells_on_line() const {
  // A line enters at most max_cells_on_line() cells of a grid, each of which may be a subgrid.
  std::vector<uint64_t> most(grids_.size(), 0);
  for (std::size_t g = grids_.size(); g-- > 0;) {
    uint64_t worst_cell = 1;
    for (uint32_t c = 0; c < grids_[g].geom.cell_count(); ++c) {
      const HybridCell& cell = cells_[grids_[g].first_cell + c];
      if (cell.count == kHybridSub) worst_cell = std::max(worst_cell, most[cell.begin]);
    }
    most[g] = uint64_t(grids_[g].geom.max_cells_on_line()) * worst_cell;
  }
  return most.empty() ? 0 : most[0];
}

nlohmann::json HybridGrids::info() const {
  uint32_t depth = 0;
  for (const HybridGrid& g : grids_) depth = std::max(depth, g.level);
  nlohmann::json levels = nlohmann::json::array();
  for (uint32_t level = 0; level <= depth && !grids_.empty(); ++level) {
    uint64_t grids = 0, cells = 0, empty = 0, sub = 0, refs = 0, most = 0;
    for (const HybridGrid& g : grids_) {
      if (g.level != level) continue;
      ++grids;
      for (uint32_t c = 0; c < g.geom.cell_count(); ++c) {
        const HybridCell& cell = cells_[g.first_cell + c];
        ++cells;
        if (cell.count == kHybridSub) {
          ++sub;
          continue;
        }
        empty += cell.count == 0;
        refs += cell.count;
        most = std::max<uint64_t>(most, cell.count);
      }
    }
    levels.push_back({{"level", level},
                      {"grids", grids},
                      {"cells", cells},
                      {"subgrid_cells", sub},
                      {"empty_cells", empty},
                      {"leaf_references", refs},
                      {"max_prims_per_leaf_cell", most}});
  }
  const uint64_t bytes = grids_.size() * sizeof(HybridGrid) + cells_.size() * sizeof(HybridCell) +
                         ids_.size() * sizeof(uint32_t);
  nlohmann::json info = cell_info({"hybrid", params_, cells_.size(), bytes, depth, build_ms_,
                                   ids_.size(), prims_.size(), pad_});
  add_memory_info(info,
                  {grids_.size() * sizeof(HybridGrid) + cells_.size() * sizeof(HybridCell),
                   ids_.size() * sizeof(uint32_t), 0},
                  prims_.size());
  info.update(
      {{"grids", grids_.size()},
       {"top_resolution", grids_.empty() ? std::array<int, 3>{0, 0, 0} : grids_[0].geom.res},
       {"clamped_to_max_cells", clamped_},
       {"levels", levels},
       {"max_cells_on_line", max_cells_on_line()}});
  return info;
}

StrategyEntry hybrid_entry() {
  return {"hybrid",
          "nested uniform grids: crowded cells become grids of their own, every level walked "
          "by 3D-DDA",
          {{"lambda", 2.0,
            "top-level cell density: about lambda*N cells (Cleary-Wyvill rule); coarser than "
            "grid's, the refinement does the rest"},
           resolution_spec("top-level "),
           {"sub_lambda", 4.0,
            "density of a refined cell's grid: about sub_lambda*n cells for its n primitives"},
           {"level_resolution", nlohmann::json::array({3}),
            "explicit k (k*k*k cells) per level below the top, the last repeating, e.g. [4, 2] "
            "([] = use sub_lambda)"},
           {"threshold", 8, "a cell holding more than this many primitives is refined"},
           {"max_depth", 3, "levels below the top grid (0: a plain uniform grid)"},
           assign_spec("cell"),
           mailbox_spec(true),
           {"max_cells", kDefaultMaxCells,
            "cap on cells over all levels (8 B each): the top lambda rule is clamped to it, a "
            "build exceeding it stops with an error"},
           max_refs_spec("cell")},
          [](const PrimitiveSet& prims, const Params& params) {
            return std::make_unique<HybridGrids>(prims, params);
          }};
}

}  // namespace cb
