// JSON scene reader and writer. The reader maps each member onto the Scene field of the same
// name (defaults are the struct defaults), validating with scene_checks like the NFF reader.
#include "io/json_scene.hpp"

#include <algorithm>
#include <charconv>
#include <set>

#include "core/error.hpp"
#include "io/json_fields.hpp"
#include "io/scene_checks.hpp"

namespace cb {
namespace {

using nlohmann::json;

constexpr const char* kFormat = "cullbench-scene";
constexpr int kVersion = 1;

const char* side_name(Side s) {
  switch (s) {
    case Side::front: return "front";
    case Side::back: return "back";
    case Side::both: return "both";
  }
  return "front";
}

const char* shape_name(AreaShape s) {
  switch (s) {
    case AreaShape::rectangle: return "rectangle";
    case AreaShape::disk: return "disk";
    case AreaShape::sphere: return "sphere";
  }
  return "rectangle";
}

// ---- reading ----

class JsonSceneReader {
 public:
  explicit JsonSceneReader(const std::string& file) : file_(file) {}

  Scene run(const json& doc) {
    JsonObject top(doc, {&file_, ""});
    if (const json* f = top.find("format"))
      if (json_string(*f, top.place("format")) != kFormat)
        top.place("format").fail(std::string("expected \"") + kFormat + "\"");
    if (const json* v = top.find("version"))
      if (json_integer(*v, top.place("version")) != kVersion)
        top.place("version").fail("unsupported version (this build reads version 1)");
    if (const json* c = top.find("camera")) camera(*c, top.place("camera"));
    s_.background = top.vec3("background", s_.background);
    s_.ambient = top.vec3("ambient", s_.ambient);
    s_.environment_map = top.string("environment_map", s_.environment_map);
    each(top, "materials", [&](const json& j, const JsonPlace& at) { material(j, at); });
    each(top, "lights", [&](const json& j, const JsonPlace& at) { light(j, at); });
    each(top, "area_lights", [&](const json& j, const JsonPlace& at) { area_light(j, at); });
    each(top, "primitives", [&](const json& j, const JsonPlace& at) { primitive(j, at); });
    each(top, "motions", [&](const json& j, const JsonPlace& at) { motion(j, at); });
    top.finish();
    if (s_.prims.empty()) top.place("primitives").fail("scene has no primitives");
    return std::move(s_);
  }

 private:
  template <class F>
  void each(JsonObject& obj, std::string_view key, F&& f) {
    const json* a = obj.find(key);
    if (!a) return;
    const JsonPlace at = obj.place(key);
    json_array(*a, at);
    for (std::size_t i = 0; i < a->size(); ++i) f((*a)[i], at.child(i));
  }

  void camera(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    Camera& c = s_.camera;
    c.from = o.vec3("from", c.from);
    c.at = o.vec3("at", c.at);
    c.up = o.vec3("up", c.up);
    c.fov_deg = o.number("fov_deg", c.fov_deg);
    c.hither = o.number("hither", c.hither);
    const int64_t w = o.integer("width", c.width), h = o.integer("height", c.height);
    if (w <= 0 || h <= 0 || w > (1 << 20) || h > (1 << 20))
      o.place(w <= 0 || w > (1 << 20) ? "width" : "height").fail("must be in 1..2^20");
    c.width = int(w);
    c.height = int(h);
    c.aperture = o.number("aperture", c.aperture);
    c.focal_distance = o.number("focal_distance", c.focal_distance);
    o.finish();
    if (const char* problem = camera_problem(c)) at.fail(problem);
  }

  void material(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    Material m;
    m.name = o.string("name", m.name);
    m.color = o.vec3("color", m.color);
    m.ka = o.number("ka", m.ka);
    m.kd = o.number("kd", m.kd);
    m.ks = o.number("ks", m.ks);
    m.shine = o.number("shine", m.shine);
    m.kt = o.number("kt", m.kt);
    m.ior = o.number("ior", m.ior);
    m.glossy_exponent = o.number("glossy_exponent", m.glossy_exponent);
    m.translucency_exponent = o.number("translucency_exponent", m.translucency_exponent);
    m.emission = o.vec3("emission", m.emission);
    m.reflection_map = o.string("reflection_map", m.reflection_map);
    m.raytrace = o.boolean("raytrace", m.raytrace);
    o.finish();
    if (const char* problem = material_problem(m)) at.fail(problem);
    s_.materials.push_back(m);
  }

  void light(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    PointLight l;
    l.position = o.vec3("position");
    l.color = o.vec3("color", l.color);
    l.attenuation = o.vec3("attenuation", l.attenuation);
    o.finish();
    if (const char* problem = point_light_problem(l)) at.fail(problem);
    s_.lights.push_back(l);
  }

  void area_light(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    AreaLight l;
    const std::string shape = o.string("shape");
    l.position = o.vec3("position");
    if (shape == "rectangle") {
      l.shape = AreaShape::rectangle;
      l.u = o.vec3("u");
      l.v = o.vec3("v");
    } else if (shape == "disk") {
      l.shape = AreaShape::disk;
      l.normal = o.vec3("normal");
      l.radius = o.number("radius");
    } else if (shape == "sphere") {
      l.shape = AreaShape::sphere;
      l.radius = o.number("radius");
    } else {
      o.place("shape").fail("expected \"rectangle\", \"disk\" or \"sphere\"");
    }
    l.color = o.vec3("color", l.color);
    const int64_t samples = o.integer("samples", l.samples);
    if (samples < 1 || samples > (1 << 20)) o.place("samples").fail("must be in 1..2^20");
    l.samples = int(samples);
    o.finish();
    if (const char* problem = area_light_problem(l)) at.fail(problem);
    s_.area_lights.push_back(l);
  }

  uint32_t material_index(JsonObject& o) {
    const int64_t m = o.integer("material", 0);
    if (m < 0 || uint64_t(m) >= s_.materials.size())
      o.place("material").fail("material index " + std::to_string(m) + " out of range (" +
                               std::to_string(s_.materials.size()) + " materials)");
    return uint32_t(m);
  }

  Side side(JsonObject& o) {
    const std::string s = o.string("side", "front");
    if (s == "front") return Side::front;
    if (s == "back") return Side::back;
    if (s == "both") return Side::both;
    o.place("side").fail("expected \"front\", \"back\" or \"both\"");
  }

  void vertex_list(JsonObject& o, const char* key, std::vector<Vec3>& out) {
    const JsonPlace at = o.place(key);
    const json& a = json_array(o.get(key), at);
    if (a.size() > kMaxPolygonVertices) at.fail("more than 2^24 vertices");
    out.clear();
    for (std::size_t i = 0; i < a.size(); ++i) out.push_back(json_vec3(a[i], at.child(i)));
  }

  void primitive(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    const std::string type = o.string("type");
    const uint32_t material = material_index(o);
    const Side sd = side(o);
    if (type == "sphere") {
      Sphere s;
      s.center = o.vec3("center");
      s.radius = o.number("radius");
      if (const char* problem = sphere_problem(s.center, s.radius)) at.fail(problem);
      s.material = material;
      s.side = sd;
      o.finish();
      s_.add(s);
    } else if (type == "cone") {
      Cone c;
      c.base = o.vec3("base");
      c.base_radius = o.number("base_radius");
      c.apex = o.vec3("apex");
      c.apex_radius = o.number("apex_radius");
      if (const char* problem = cone_problem(c.base, c.base_radius, c.apex, c.apex_radius))
        at.fail(problem);
      c.material = material;
      c.side = sd;
      o.finish();
      s_.add(c);
    } else if (type == "polygon") {
      vertex_list(o, "vertices", verts_);
      if (const char* problem = polygon_problem(verts_)) o.place("vertices").fail(problem);
      o.finish();
      s_.add_polygon(verts_.data(), uint32_t(verts_.size()), material, sd);
    } else if (type == "triangle") {
      Triangle t;
      vertex_list(o, "vertices", verts_);
      if (verts_.size() != 3) o.place("vertices").fail("a triangle needs exactly 3 vertices");
      if (o.has("normals")) {
        vertex_list(o, "normals", normals_);
        if (normals_.size() != 3) o.place("normals").fail("a triangle needs exactly 3 normals");
        t.has_normals = true;
        for (int k = 0; k < 3; ++k) t.n[k] = normals_[k];
      } else if (const char* problem = polygon_problem(verts_)) {
        // As in NFF: a flat triangle ('p 3') must have area, a patch ('pp 3') need not.
        o.place("vertices").fail(problem);
      }
      for (int k = 0; k < 3; ++k) t.v[k] = verts_[k];
      t.material = material;
      t.side = sd;
      o.finish();
      s_.add(t);
    } else {
      o.place("type").fail("expected \"sphere\", \"polygon\", \"triangle\" or \"cone\"");
    }
  }

  void motion(const json& j, const JsonPlace& at) {
    JsonObject o(j, at);
    Motion m;
    const int64_t prim = o.integer("prim", -1);
    if (prim < 0 || uint64_t(prim) >= s_.prims.size())
      o.place("prim").fail("primitive id out of range (" + std::to_string(s_.prims.size()) +
                           " primitives)");
    m.prim = uint32_t(prim);
    m.velocity = o.vec3("velocity");
    o.finish();
    s_.motions.push_back(m);
  }

  const std::string& file_;
  Scene s_;
  std::vector<Vec3> verts_, normals_;
};

// Rejects duplicate keys, which nlohmann would silently collapse to the last one.
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(const std::string& file) : file_(file) {}
  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start: keys_.emplace_back(); break;
      case json::parse_event_t::object_end: keys_.pop_back(); break;
      case json::parse_event_t::key:
        if (!keys_.back().insert(parsed.get<std::string>()).second)
          throw InputError(file_ + ": duplicate key \"" + parsed.get<std::string>() + "\"");
        break;
      default: break;
    }
    return true;
  }

 private:
  const std::string& file_;
  std::vector<std::set<std::string>> keys_;
};

// ---- writing ----

// The double that prints as the float's shortest decimal form, as long as it converts back to
// the same float (so files show 0.1, not 0.10000000149011612, and still reload exactly).
double pretty(float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, f);
  double d = 0.0;
  std::from_chars(buf, r.ptr, d);
  return float(d) == f && std::signbit(d) == std::signbit(f) ? d : double(f);
}

json vec(Vec3 v) { return json::array({pretty(v.x), pretty(v.y), pretty(v.z)}); }

json primitive_json(const Scene& s, uint32_t id) {
  const PrimRef r = s.prims[id];
  json p;
  switch (r.type) {
    case PrimType::sphere: {
      const Sphere& x = s.spheres[r.index];
      p = {{"type", "sphere"}, {"center", vec(x.center)}, {"radius", pretty(x.radius)}};
      break;
    }
    case PrimType::cone: {
      const Cone& x = s.cones[r.index];
      p = {{"type", "cone"}, {"base", vec(x.base)}, {"base_radius", pretty(x.base_radius)},
           {"apex", vec(x.apex)}, {"apex_radius", pretty(x.apex_radius)}};
      break;
    }
    case PrimType::polygon: {
      const Polygon& x = s.polygons[r.index];
      json v = json::array();
      for (uint32_t i = 0; i < x.vertex_count; ++i) v.push_back(vec(s.polygon_vertices[x.first_vertex + i]));
      p = {{"type", "polygon"}, {"vertices", std::move(v)}};
      break;
    }
    case PrimType::triangle: {
      const Triangle& x = s.triangles[r.index];
      p = {{"type", "triangle"}, {"vertices", {vec(x.v[0]), vec(x.v[1]), vec(x.v[2])}}};
      if (x.has_normals) p["normals"] = {vec(x.n[0]), vec(x.n[1]), vec(x.n[2])};
      break;
    }
  }
  p["material"] = s.material_of(id);
  p["side"] = side_name(s.side_of(id));
  return p;
}

}  // namespace

Scene json_to_scene(const nlohmann::json& document, const std::string& filename) {
  return JsonSceneReader(filename).run(document);
}

namespace {

std::size_t line_of(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + std::size_t(std::count(text.begin(), text.begin() + long(offset), '\n'));
}

}  // namespace

Scene parse_json_scene(std::string_view text, const std::string& filename) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end(), DuplicateKeyCheck(filename));
  } catch (const json::exception& e) {
    // Report a line like the NFF reader: where parsing stopped, or where the overflowing
    // number stands (nlohmann gives no position for that one).
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    std::size_t offset = 0;
    if (const auto* pe = dynamic_cast<const json::parse_error*>(&e)) {
      offset = pe->byte == 0 ? 0 : pe->byte - 1;
      if (const auto at = what.find(": "); at != std::string::npos) what = what.substr(at + 2);
    } else if (const auto q = what.find("parsing '"); q != std::string::npos) {
      const std::string token = what.substr(q + 9, what.find('\'', q + 9) - q - 9);
      offset = std::min(text.find(token), text.size());
    }
    throw InputError(filename + ":" + std::to_string(line_of(text, offset)) + ": invalid JSON: " + what);
  }
  return json_to_scene(doc, filename);
}

nlohmann::json scene_to_json(const Scene& s) {
  json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  const Camera& c = s.camera;
  j["camera"] = {{"from", vec(c.from)}, {"at", vec(c.at)}, {"up", vec(c.up)},
                 {"fov_deg", pretty(c.fov_deg)}, {"hither", pretty(c.hither)},
                 {"width", c.width}, {"height", c.height}, {"aperture", pretty(c.aperture)},
                 {"focal_distance", pretty(c.focal_distance)}};
  j["background"] = vec(s.background);
  j["ambient"] = vec(s.ambient);
  j["environment_map"] = s.environment_map;
  json& mats = j["materials"] = json::array();
  for (const Material& m : s.materials)
    mats.push_back({{"name", m.name}, {"color", vec(m.color)}, {"ka", pretty(m.ka)},
                    {"kd", pretty(m.kd)}, {"ks", pretty(m.ks)}, {"shine", pretty(m.shine)},
                    {"kt", pretty(m.kt)}, {"ior", pretty(m.ior)},
                    {"glossy_exponent", pretty(m.glossy_exponent)},
                    {"translucency_exponent", pretty(m.translucency_exponent)},
                    {"emission", vec(m.emission)}, {"reflection_map", m.reflection_map},
                    {"raytrace", m.raytrace}});
  json& lights = j["lights"] = json::array();
  for (const PointLight& l : s.lights)
    lights.push_back({{"position", vec(l.position)}, {"color", vec(l.color)},
                      {"attenuation", vec(l.attenuation)}});
  json& areas = j["area_lights"] = json::array();
  for (const AreaLight& l : s.area_lights) {
    json a = {{"shape", shape_name(l.shape)}, {"position", vec(l.position)}};
    if (l.shape == AreaShape::rectangle) {
      a["u"] = vec(l.u);
      a["v"] = vec(l.v);
    } else {
      if (l.shape == AreaShape::disk) a["normal"] = vec(l.normal);
      a["radius"] = pretty(l.radius);
    }
    a["color"] = vec(l.color);
    a["samples"] = l.samples;
    areas.push_back(std::move(a));
  }
  json& prims = j["primitives"] = json::array();
  for (uint32_t id = 0; id < s.prims.size(); ++id) prims.push_back(primitive_json(s, id));
  json& motions = j["motions"] = json::array();
  for (const Motion& m : s.motions)
    motions.push_back({{"prim", m.prim}, {"velocity", vec(m.velocity)}});
  return j;
}

std::string write_json_scene(const Scene& scene) {
  const json j = scene_to_json(scene);
  std::string out = "{\n";
  bool first = true;
  // nlohmann::json sorts keys; print them in the documented order instead.
  for (const char* key : {"format", "version", "camera", "background", "ambient",
                          "environment_map", "materials", "lights", "area_lights", "primitives",
                          "motions"}) {
    const json& value = j.at(key);
    out += first ? "  \"" : ",\n  \"";
    first = false;
    out += key;
    out += "\": ";
    if (value.is_array() && !value.empty() && value[0].is_object()) {
      out += "[\n";
      for (std::size_t i = 0; i < value.size(); ++i)
        out += "    " + value[i].dump() + (i + 1 < value.size() ? ",\n" : "\n");
      out += "  ]";
    } else {
      out += value.dump();
    }
  }
  return out + "\n}\n";
}

}  // namespace cb
