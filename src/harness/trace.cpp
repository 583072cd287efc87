#include "harness/trace.hpp"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/render.hpp"

namespace cb {
namespace {

constexpr std::size_t kChunk = 256;  // rays per task: small enough to balance, big enough to amortise

// Runs body(begin, end) over the chunks of [0, n) on `threads` threads (inline for one).
template <class Body>
void for_chunks(std::size_t n, int threads, const Body& body) {
  if (threads <= 1) {
    body(std::size_t(0), n);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); },
                      tbb::simple_partitioner());
  });
}

void size_buffers(const RaySet& rays, TraceBuffers& out) {
  if (rays.query == Query::closest) out.hits.resize(rays.rays.size());
  else if (rays.query == Query::any) out.blocked.resize(rays.rays.size());
  else out.fragments.resize(rays.cones.size());
}

// The cones of [b, e), each answer into its own buffer (kept between passes, so a timed pass
// reuses the last one's memory).
template <class... C>
void cone_chunk(const Strategy& s, const RaySet& rays, std::size_t b, std::size_t e,
                TraceBuffers& out, C&... counters) {
  for (std::size_t i = b; i < e; ++i) s.cone(rays.cones[i], out.fragments[i], counters...);
}

RenderResult render_pass(const Strategy& s, const RaySet& rays, int threads, bool count) {
  RenderSettings settings = *rays.render;
  settings.threads = threads;
  settings.count = count;
  settings.progress = false;
  return render(*rays.scene, s, settings);
}

// A float widened to double is exact, so the JSON numbers are the floats bit for bit.
nlohmann::json hit_json(const Hit& h) {
  if (!h.found()) return nullptr;
  return {{"prim", h.prim}, {"t", double(h.t)}};
}

nlohmann::json mismatch_detail(const Ray& r, std::size_t index, nlohmann::json got, nlohmann::json expected) {
  auto vec = [](const Vec3& v) { return nlohmann::json{double(v.x), double(v.y), double(v.z)}; };
  return {{"ray", index},         {"org", vec(r.org)},      {"dir", vec(r.dir)},
          {"tmin", double(r.tmin)}, {"tmax", double(r.tmax)}, {"got", std::move(got)},
          {"expected", std::move(expected)}};
}

nlohmann::json fragments_json(const std::vector<ConeFragment>& fragments) {
  nlohmann::json out = nlohmann::json::array();
  for (const ConeFragment& f : fragments)
    out.push_back({{"prim", f.prim}, {"fraction", f.fraction}, {"depth", f.depth}});
  return out;
}

nlohmann::json cone_mismatch_detail(const ConeQuery& q, std::size_t index,
                                    const std::vector<ConeFragment>& got,
                                    const std::vector<ConeFragment>& expected) {
  auto vec = [](const DVec3& v) { return nlohmann::json{v.x, v.y, v.z}; };
  return {{"cone", index},
          {"apex", vec(q.cone.apex)},
          {"axis", vec(q.cone.axis)},
          {"tan_half_angle", q.cone.tan_half_angle},
          {"start_radius", q.cone.start_radius},
          {"got", fragments_json(got)},
          {"expected", fragments_json(expected)}};
}

}  // namespace

void trace_timed(const Strategy& s, const RaySet& rays, int threads, TraceBuffers& out) {
  if (rays.render) {
    const RenderResult r = render_pass(s, rays, threads, false);
    out.render_counters = r.counters;
    out.render_by_query = r.by_query;
    return;
  }
  size_buffers(rays, out);
  if (rays.query == Query::cone) {
    for_chunks(rays.cones.size(), threads,
               [&](std::size_t b, std::size_t e) { cone_chunk(s, rays, b, e, out); });
    return;
  }
  const std::span<const Ray> all(rays.rays);
  for_chunks(all.size(), threads, [&](std::size_t b, std::size_t e) {
    if (rays.query == Query::closest)
      s.intersect(all.subspan(b, e - b), std::span<Hit>(out.hits).subspan(b, e - b));
    else
      s.occluded(all.subspan(b, e - b), std::span<uint8_t>(out.blocked).subspan(b, e - b));
  });
}

Counters trace_counted(const Strategy& s, const RaySet& rays, int threads, TraceBuffers& out) {
  if (rays.render) {
    const RenderResult r = render_pass(s, rays, threads, true);
    out.render_by_query = r.by_query;
    return out.render_counters = r.counters;
  }
  size_buffers(rays, out);
  tbb::enumerable_thread_specific<Counters> per_thread;
  if (rays.query == Query::cone) {
    for_chunks(rays.cones.size(), threads, [&](std::size_t b, std::size_t e) {
      cone_chunk(s, rays, b, e, out, per_thread.local());
    });
    Counters total;
    for (const Counters& c : per_thread) total += c;
    total[rays.ray_type] += rays.cones.size();
    return total;
  }
  const std::span<const Ray> all(rays.rays);
  for_chunks(all.size(), threads, [&](std::size_t b, std::size_t e) {
    Counters& c = per_thread.local();
    if (rays.query == Query::closest)
      s.intersect(all.subspan(b, e - b), std::span<Hit>(out.hits).subspan(b, e - b), c);
    else
      s.occluded(all.subspan(b, e - b), std::span<uint8_t>(out.blocked).subspan(b, e - b), c);
  });
  Counters total;
  for (const Counters& c : per_thread) total += c;
  total[rays.ray_type] += all.size();
  if (rays.ray_type == Counter::eye)
    for (const Hit& h : out.hits) total[Counter::eye_hit] += h.found() ? 1 : 0;
  return total;
}

Mismatches count_mismatches(const RaySet& rays, const TraceBuffers& out) {
  Mismatches m;
  if (rays.render) {
    for (std::size_t i = 0; i < kCounterCount; ++i)
      if (counter_name(Counter(i)).group == "rays") {
        const uint64_t a = out.render_counters.value[i], b = rays.expected_rays.value[i];
        m.prim += a > b ? a - b : b - a;
      }
  } else if (rays.query == Query::cone) {
    for (std::size_t i = 0; i < rays.cones.size(); ++i) {
      const auto& got = out.fragments[i];
      const auto& want = rays.expected_fragments[i];
      if (got == want) continue;
      const bool same_prims = std::equal(got.begin(), got.end(), want.begin(), want.end(),
                                         [](const auto& a, const auto& b) { return a.prim == b.prim; });
      ++(same_prims ? m.t : m.prim);
      if (m.first.is_null()) m.first = cone_mismatch_detail(rays.cones[i], i, got, want);
    }
  } else if (rays.query == Query::closest) {
    for (std::size_t i = 0; i < rays.rays.size(); ++i) {
      const Hit& h = out.hits[i];
      const Hit& e = rays.expected_hits[i];
      if (h.prim == e.prim && h.t == e.t) continue;
      ++(h.prim != e.prim ? m.prim : m.t);
      if (m.first.is_null()) m.first = mismatch_detail(rays.rays[i], i, hit_json(h), hit_json(e));
    }
  } else {
    for (std::size_t i = 0; i < rays.rays.size(); ++i) {
      if (out.blocked[i] == rays.expected_blocked[i]) continue;
      ++m.prim;
      if (m.first.is_null())
        m.first = mismatch_detail(rays.rays[i], i, bool(out.blocked[i]), bool(rays.expected_blocked[i]));
    }
  }
  return m;
}

}  // namespace cb
