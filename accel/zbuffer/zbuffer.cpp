// The zbuffer strategy: parameters (the secondary strategy, validated through the registry, and
// the coverage mode), the per-camera item buffer, and the eye-ray query with its fallback.
#include "accel/zbuffer/zbuffer.hpp"

#include "accel/common/memory_info.hpp"

#include <bit>
#include <chrono>
#include <memory>
#include <optional>

#include "accel/zbuffer/item_buffer.hpp"

namespace cb {
namespace {

// The eye ray the buffer was built for, bit for bit (0 and -0 differ for the kernels).
bool same_ray(const Ray& a, const Ray& b) {
  const float fa[8] = {a.org.x, a.org.y, a.org.z, a.tmin, a.dir.x, a.dir.y, a.dir.z, a.tmax};
  const float fb[8] = {b.org.x, b.org.y, b.org.z, b.tmin, b.dir.x, b.dir.y, b.dir.z, b.tmax};
  for (int i = 0; i < 8; ++i)
    if (std::bit_cast<uint32_t>(fa[i]) != std::bit_cast<uint32_t>(fb[i])) return false;
  return true;
}

class ZBufferStrategy final : public Strategy {
 public:
  ZBufferStrategy(const PrimitiveSet& prims, std::unique_ptr<Strategy> secondary,
                  Coverage coverage, nlohmann::json params)
      : prims_(prims), secondary_(std::move(secondary)), coverage_(coverage),
        params_(std::move(params)) {}

  bool intersect(const Ray& r, Hit& h) const override { return secondary_->intersect(r, h); }
  bool intersect(const Ray& r, Hit& h, Counters& c) const override {
    return secondary_->intersect(r, h, c);
  }
  bool occluded(const Ray& r) const override { return secondary_->occluded(r); }
  bool occluded(const Ray& r, Counters& c) const override { return secondary_->occluded(r, c); }
  void intersect(std::span<const Ray> r, std::span<Hit> h) const override {
    secondary_->intersect(r, h);
  }
  void intersect(std::span<const Ray> r, std::span<Hit> h, Counters& c) const override {
    secondary_->intersect(r, h, c);
  }
  void occluded(std::span<const Ray> r, std::span<uint8_t> b) const override {
    secondary_->occluded(r, b);
  }
  void occluded(std::span<const Ray> r, std::span<uint8_t> b, Counters& c) const override {
    secondary_->occluded(r, b, c);
  }

  void cone(const ConeQuery& q, std::vector<ConeFragment>& out) const override {
    secondary_->cone(q, out);
  }
  void cone(const ConeQuery& q, std::vector<ConeFragment>& out, Counters& c) const override {
    secondary_->cone(q, out, c);
  }

  void prepare_eye_rays(const CameraFrame& frame) const override {
    const auto t0 = std::chrono::steady_clock::now();
    buffer_.reset();  // never answer from a stale camera, even if the build throws
    buffer_.emplace(prims_, frame, coverage_);
    item_buffer_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  }

  bool intersect_eye(uint32_t sample, const Ray& ray, Hit& hit) const override {
    NoStats s;
    return eye(sample, ray, hit, s, nullptr);
  }
  bool intersect_eye(uint32_t sample, const Ray& ray, Hit& hit, Counters& c) const override {
    CountStats s{&c};
    return eye(sample, ray, hit, s, &c);
  }

  nlohmann::json info() const override {
    nlohmann::json j = secondary_->info();
    nlohmann::json out = {{"name", "zbuffer"}, {"params", params_}, {"secondary", j}};
    for (const char* k : {"nodes", "leaves", "depth", "build_ms"})
      if (j.contains(k)) out[k] = j[k];
    const std::size_t buffer_bytes = buffer_ ? buffer_->bytes() : 0;
    // The secondary strategy's structure plus the item buffer (counted with the nodes: it is
    // the spatial structure of the eye rays).
    StructureBytes bytes;
    if (j.contains("memory")) {
      bytes = {j["memory"]["nodes"].get<std::size_t>(), j["memory"]["references"].get<std::size_t>(),
               j["memory"]["primitive_copies"].get<std::size_t>()};
    }
    bytes.nodes += buffer_bytes;
    add_memory_info(out, bytes, prims_.size());
    out["item_buffer_ms"] = item_buffer_ms_;
    if (buffer_) {
      const ItemBufferFigures& f = buffer_->figures();
      out["item_buffer"] = {{"samples", buffer_->size()},
                            {"bytes", buffer_bytes},
                            {"fragments", f.fragments},
                            {"exact_tests", f.exact_tests},
                            {"depth_culled", f.depth_culled},
                            {"whole_grid_primitives", f.whole_grid},
                            {"exactly_tested_planar_primitives", f.kernel_prims}};
    }
    return out;
  }

 private:
  template <class Stats>
  bool eye(uint32_t sample, const Ray& ray, Hit& hit, Stats& stats, Counters* c) const {
    const auto secondary = [&] {
      return c ? secondary_->intersect(ray, hit, *c) : secondary_->intersect(ray, hit);
    };
    if (!buffer_ || sample >= buffer_->size()) return secondary();
    const CameraFrame& f = buffer_->frame();
    if (!same_ray(ray, f.eye_ray(float(sample % uint32_t(f.nx)), float(sample / uint32_t(f.nx)))))
      return secondary();
    const ItemSample& s = buffer_->at(sample);
    if constexpr (Stats::counting) (*c)[Counter::fragment] += s.fragments;
    if (s.best == kNoPrim) {  // no primitive can be hit by this ray
      hit = Hit{};
      return false;
    }
    Hit h;
    h.t = ray.tmax;
    if (prims_.intersect(s.best, PreparedRay(ray), h, stats) && h.t < s.other_lo) {
      hit = h;
      return true;
    }
    if constexpr (Stats::counting) ++(*c)[Counter::fallback];
    return secondary();
  }

  const PrimitiveSet& prims_;
  std::unique_ptr<Strategy> secondary_;
  Coverage coverage_;
  nlohmann::json params_;
  // The per-camera cache behind the const interface (see Strategy::prepare_eye_rays).
  mutable std::optional<ItemBuffer> buffer_;
  mutable double item_buffer_ms_ = 0.0;
};

// `secondary`: null (bvh with its defaults), a strategy name, or {"name": ..., "params": {...}}.
std::pair<std::string, nlohmann::json> secondary_spec(const nlohmann::json& v) {
  if (v.is_null()) return {"bvh", nlohmann::json::object()};
  if (v.is_string()) return {v.get<std::string>(), nlohmann::json::object()};
  if (!v.is_object() || !v.contains("name") || !v["name"].is_string())
    throw UsageError("strategy 'zbuffer': parameter 'secondary' must be a strategy name or "
                     "{\"name\": ..., \"params\": {...}}, got " + v.dump());
  for (const auto& [key, value] : v.items())
    if (key != "name" && key != "params")
      throw UsageError("strategy 'zbuffer': parameter 'secondary': unknown key '" + key +
                       "' (known: name, params)");
  return {v["name"].get<std::string>(), v.value("params", nlohmann::json::object())};
}

std::unique_ptr<Strategy> make_zbuffer(const PrimitiveSet& prims, const Params& p) {
  const Coverage coverage = coverage_from(p.get<std::string>("coverage"));
  auto [name, params] = secondary_spec(p.json().at("secondary"));
  if (name == "zbuffer")
    throw UsageError("strategy 'zbuffer': the secondary must be another strategy");
  std::unique_ptr<Strategy> secondary;
  try {
    secondary = make_strategy(name, params, prims);
  } catch (const UsageError& e) {
    throw UsageError(std::string("strategy 'zbuffer': secondary: ") + e.what());
  }
  nlohmann::json resolved = p.json();
  resolved["secondary"] = {{"name", name}, {"params", secondary->info().value("params", params)}};
  return std::make_unique<ZBufferStrategy>(prims, std::move(secondary), coverage, resolved);
}

}  // namespace

StrategyEntry zbuffer_entry() {
  return {"zbuffer",
          "z-buffer first hit: eye rays from an item buffer built by scan conversion, every other "
          "ray (and every eye ray the buffer cannot prove) by the secondary strategy",
          {{"secondary", nullptr,
            "strategy for non-eye rays and fallbacks: a name or {\"name\": ..., \"params\": "
            "{...}}; null = bvh with its defaults"},
           {"coverage", "exact",
            "exact = triangles/polygons by edge functions and the top-left fill rule; "
            "conservative = exact test at every sample of each primitive's projected bounds",
            {"exact", "conservative"}}},
          make_zbuffer};
}

}  // namespace cb
