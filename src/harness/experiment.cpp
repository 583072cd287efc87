#include "harness/experiment.hpp"

#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>

#include "core/error.hpp"
#include "core/printable.hpp"
#include "core/json/json_at.hpp"
#include "core/json/json_nlohmann.hpp"
#include "gen/generators.hpp"
#include "harness/cells.hpp"
#include "io/scene_io.hpp"
#include "accel/registry.hpp"

namespace cb {
namespace {

constexpr const char* kSpdPrefix = "$SPD/";
constexpr const char* kSourcePrefix = "$SRC/";

// Parameter values are checked against the registry one by one so that the error names the
// exact grid element, then each grid point as a whole through Params (which fills defaults).
// Returns the value as Params takes it (4.0 is accepted as the integer 4).
nlohmann::json check_param_value(const JsonAt& v, const ParamSpec& spec) {
  const nlohmann::json& d = spec.default_value;
  if (d.is_number_integer()) v.as_integer();
  else if (d.is_number()) v.as_number();
  else if (d.is_boolean()) v.as_bool();
  else if (d.is_string()) v.as_string();
  const nlohmann::json value =
      d.is_number_integer() ? nlohmann::json(v.as_integer()) : to_nlohmann(v);
  if (spec.choices.empty()) return value;
  for (const auto& c : spec.choices)
    if (c == value) return value;
  std::string list;
  for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c.dump();
  v.fail("expected one of " + list + ", got " + value.dump());
}

void cartesian(const std::vector<std::pair<std::string, std::vector<nlohmann::json>>>& axes,
               std::size_t k, nlohmann::json& current, std::vector<nlohmann::json>& out) {
  if (k == axes.size()) {
    out.push_back(current);
    return;
  }
  for (const auto& v : axes[k].second) {
    current[axes[k].first] = v;
    cartesian(axes, k + 1, current, out);
  }
  current.erase(axes[k].first);
}

// A value of a choice with parameters, {"name": "sbvh", "max_duplication": [1.2, 2]}, is a
// sweep too: one value per combination of its members' lists. {"name": x} alone is x.
std::vector<nlohmann::json> expand_option(const nlohmann::json& v) {
  if (!v.is_object()) return {v};
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> axes;
  for (const auto& [key, value] : v.items())
    axes.emplace_back(key, value.is_array()
                               ? std::vector<nlohmann::json>(value.begin(), value.end())
                               : std::vector<nlohmann::json>{value});
  std::vector<nlohmann::json> out;
  nlohmann::json current = nlohmann::json::object();
  cartesian(axes, 0, current, out);
  for (nlohmann::json& o : out)
    if (o.size() == 1 && o.contains("name")) o = nlohmann::json(o["name"]);
  return out;
}

std::vector<StrategySpec> parse_strategy(const JsonAt& s) {
  s.expect_keys({"name", "params", "exclude", "optional"}, {"name"});
  const std::string name = s["name"].as_string();
  if (name == "*") {
    // Every registered strategy with its defaults: new strategies join without an edit here.
    if (s.has("params")) s["params"].fail("'*' takes no parameters");
    std::set<std::string> exclude;
    if (s.has("exclude"))
      for (const JsonAt& e : s["exclude"].as_array()) exclude.insert(e.as_string());
    std::vector<StrategySpec> out;
    for (const StrategyEntry& e : strategy_registry())
      if (!exclude.count(e.name)) out.push_back({e.name, {nlohmann::json::object()}});
    return out;
  }
  if (s.has("exclude")) s["exclude"].fail("'exclude' is only for name '*'");
  const bool optional = s.has("optional") && s["optional"].as_bool();
  const StrategyEntry* entry = nullptr;
  for (const StrategyEntry& e : strategy_registry())
    if (e.name == name) entry = &e;
  if (!entry) {
    if (optional) return {};
    try {
      find_strategy(name);
    } catch (const UsageError& e) {
      s["name"].fail(e.what());
    }
  }
  std::vector<std::pair<std::string, std::vector<nlohmann::json>>> axes;
  if (s.has("params")) {
    for (const auto& [key, values] : s["params"].members()) {
      const ParamSpec* spec = nullptr;
      try {
        spec = &find_param(name, entry->params, entry->retired, std::string(key));
      } catch (const UsageError& e) {
        values.fail(e.what());
      }
      std::vector<nlohmann::json> list;
      for (const JsonAt& v : values.one_or_many()) {
        if (spec->options.empty()) {
          list.push_back(check_param_value(v, *spec));
          continue;
        }
        for (nlohmann::json& option : expand_option(to_nlohmann(v))) {
          try {
            checked_param_value(name, *spec, option);
          } catch (const UsageError& e) {
            v.fail(e.what());
          }
          list.push_back(std::move(option));
        }
      }
      if (list.empty()) values.fail("empty list of values");
      axes.emplace_back(std::string(key), std::move(list));
    }
  }
  StrategySpec spec{name, {}};
  nlohmann::json current = nlohmann::json::object();
  cartesian(axes, 0, current, spec.variants);
  for (const auto& v : spec.variants) {
    try {
      params_of(*entry, v);
    } catch (const UsageError& e) {
      (s.has("params") ? s["params"] : s).fail(e.what());
    }
  }
  return {spec};
}

SceneTransform parse_transform(const JsonAt& t) {
  t.expect_keys({"type", "factor"}, {"type", "factor"});
  SceneTransform out{t["type"].as_string(), t["factor"].as_number()};
  if (out.type != "scale_largest_polygon")
    t["type"].fail("unknown transform '" + printable(out.type) + "' (known: scale_largest_polygon)");
  if (!(out.factor > 0) || !std::isfinite(out.factor)) t["factor"].fail("expected a positive number");
  return out;
}

std::vector<SceneSpec> parse_scene(const JsonAt& s, const std::filesystem::path& base_dir,
                                   const std::filesystem::path& source_dir) {
  s.expect_keys({"file", "generator", "sizes", "seed", "primitive", "label", "family", "transforms"});
  if (s.has("file") == s.has("generator")) s.fail("a scene needs exactly one of 'file' or 'generator'");
  SceneSpec base;
  if (s.has("transforms"))
    for (const JsonAt& t : s["transforms"].as_array()) base.transforms.push_back(parse_transform(t));
  if (s.has("generator")) {
    base.generator = s["generator"].as_string();
    bool known = false;
    std::string names;
    for (const GeneratorInfo& g : generator_list()) {
      known = known || g.name == base.generator;
      names += (names.empty() ? "" : ", ") + g.name;
    }
    if (!known) s["generator"].fail("unknown generator '" + printable(base.generator) + "' (known: " + names + ")");
    if (s.has("seed")) {
      const int64_t seed = s["seed"].as_integer();
      if (seed < 0) s["seed"].fail("expected a non-negative integer");
      base.seed = uint64_t(seed);
    }
    if (s.has("primitive")) {
      base.primitive = s["primitive"].as_string();
      for (const GeneratorInfo& g : generator_list()) {
        if (g.name != base.generator) continue;
        std::string kinds;
        bool ok = false;
        for (const std::string& k : g.primitives) {
          ok = ok || k == base.primitive;
          kinds += (kinds.empty() ? "" : ", ") + k;
        }
        if (!ok) s["primitive"].fail("'" + printable(base.generator) + "' offers primitives " + kinds);
      }
    }
    base.label = s.has("label") ? s["label"].as_string() : base.generator;
    base.family = s.has("family") ? s["family"].as_string() : base.generator;
    if (!s.has("sizes")) s.fail("missing key 'sizes'");
    for (const JsonAt& z : s["sizes"].one_or_many()) {
      const double size = z.as_number();
      // Integrality and the primitive kind are checked now; each generator checks its own
      // range when the scene is built (generating here would cost the sweep's time twice).
      if (size != std::floor(size) || size < 0) z.fail("expected a non-negative whole number");
      base.sizes.push_back(size);
    }
    if (base.sizes.empty()) s["sizes"].fail("empty list of sizes");
    return {base};
  }
  if (s.has("seed") || s.has("primitive") || s.has("sizes"))
    s.fail("'seed', 'primitive' and 'sizes' are for generators only");
  std::vector<SceneSpec> out;
  const std::vector<JsonAt> files = s["file"].one_or_many();
  if (s.has("label") && files.size() > 1) s["label"].fail("'label' needs a single file");
  for (const JsonAt& f : files) {
    SceneSpec spec = base;
    const std::string text = f.as_string();
    if (text.rfind(kSpdPrefix, 0) == 0) {
      const std::filesystem::path dir = spd_dir(source_dir);
      spec.file = dir / text.substr(std::string(kSpdPrefix).size());
      if (!std::filesystem::is_directory(dir))
        spec.skip_reason = "shared SPD scenes not found (" + dir.string() + ")";
      else if (!std::filesystem::exists(spec.file))
        f.fail("no such SPD scene: " + spec.file.string());
    } else {
      // "$SRC/": a file of the source tree, wherever the experiment file itself was copied.
      spec.file = text.rfind(kSourcePrefix, 0) == 0
                      ? source_dir / text.substr(std::string(kSourcePrefix).size())
                      : base_dir / text;
      if (!std::filesystem::exists(spec.file)) f.fail("no such file: " + spec.file.string());
    }
    const std::string ext = spec.file.extension().string();
    if (ext != ".nff" && ext != ".json" && ext != ".obj")
      f.fail("unsupported scene format '" + printable(ext) + "' (expected .nff, .json or .obj)");
    spec.label = s.has("label") ? s["label"].as_string() : spec.file.stem().string();
    // SPD names carry their size: "balls-s3" is family "balls" at size 3.
    static const std::regex sized(R"((.*)-s(\d+))");
    std::smatch m;
    const std::string stem = spec.file.stem().string();
    if (std::regex_match(stem, m, sized)) {
      spec.family = m[1].str();
      spec.sizes = {std::stod(m[2].str())};
    } else {
      spec.family = stem;
      spec.sizes = {0};
    }
    if (s.has("family")) spec.family = s["family"].as_string();
    out.push_back(std::move(spec));
  }
  return out;
}

WorkloadSpec parse_workload(const JsonAt& w) {
  w.expect_keys({"type", "resolution", "samples", "seed", "max_depth", "cutoff", "patches", "shots",
                 "spread"},
                {"type"});
  WorkloadSpec out;
  const std::string type = w["type"].as_string();
  if (type == "eye") out.type = WorkloadType::eye;
  else if (type == "shadow") out.type = WorkloadType::shadow;
  else if (type == "diffuse") out.type = WorkloadType::diffuse;
  else if (type == "reflection") out.type = WorkloadType::reflection;
  else if (type == "whitted") out.type = WorkloadType::whitted;
  else if (type == "spd") out.type = WorkloadType::spd;
  else if (type == "formfactor") out.type = WorkloadType::formfactor;
  else if (type == "cone") out.type = WorkloadType::cone;
  else if (type == "cone-render") out.type = WorkloadType::cone_render;
  else
    w["type"].fail("unknown workload '" + printable(type) +
                   "' (known: eye, shadow, diffuse, reflection, whitted, spd, formfactor, cone, "
                   "cone-render)");
  if (w.has("spread")) {
    if (out.type != WorkloadType::cone) w.fail("'spread' is for cone workloads");
    out.spread = w["spread"].as_number();
    if (!(out.spread > 0 && out.spread <= 1000)) w["spread"].fail("expected a number in (0, 1000]");
  }
  if (out.type == WorkloadType::formfactor) {
    if (w.has("resolution") || w.has("seed") || w.has("max_depth") || w.has("cutoff"))
      w.fail("a formfactor workload takes 'patches', 'shots' and 'samples' only");
    if (w.has("patches")) out.patches = int(w["patches"].as_integer_in(1, 1 << 20));
    if (w.has("shots")) out.shots = int(w["shots"].as_integer_in(1, 4096));
    if (w.has("samples")) out.samples = int(w["samples"].as_integer_in(1, 1024));
    out.name = "formfactor-p" + std::to_string(out.patches) + "-x" + std::to_string(out.shots) +
               "-s" + std::to_string(out.samples);
    return out;
  }
  if (w.has("patches") || w.has("shots")) w.fail("'patches' and 'shots' are for formfactor workloads");
  if (!w.has("resolution")) w.fail("missing 'resolution'");
  const JsonAt res = w["resolution"];
  const std::vector<JsonAt> wh = res.as_array();
  if (wh.size() != 2) res.fail("expected [width, height]");
  out.width = int(wh[0].as_integer_in(1, 16384));
  out.height = int(wh[1].as_integer_in(1, 16384));
  if (w.has("samples") || w.has("seed")) {
    if (out.type != WorkloadType::diffuse) w.fail("'samples' and 'seed' are for diffuse workloads");
    if (w.has("samples")) out.samples = int(w["samples"].as_integer_in(1, 1024));
    if (w.has("seed")) out.seed = uint64_t(w["seed"].as_integer());
  }
  // A ray set holds width x height rays (times samples for diffuse): bounded as an image is.
  const uint64_t per_pixel = out.type == WorkloadType::diffuse ? uint64_t(out.samples) : 1;
  const uint64_t rays = uint64_t(out.width) * uint64_t(out.height) * per_pixel;
  if (const uint64_t cap = SceneLimits{}.max_pixels; rays > cap)
    w.fail(std::to_string(rays) + " rays per set (width x height" +
           (per_pixel > 1 ? " x samples" : "") + "), more than the limit of " +
           std::to_string(cap));
  const bool tree = out.type == WorkloadType::whitted || out.type == WorkloadType::cone_render;
  if (w.has("max_depth") || w.has("cutoff")) {
    if (!tree) w.fail("'max_depth' and 'cutoff' are for whitted and cone-render workloads");
    if (w.has("max_depth")) out.max_depth = int(w["max_depth"].as_integer_in(1, 64));
    if (w.has("cutoff")) {
      out.cutoff = w["cutoff"].as_number();
      if (!(out.cutoff >= 0 && out.cutoff < 1)) w["cutoff"].fail("expected a number in [0, 1)");
    }
  }
  out.name = type + "-" + std::to_string(out.width) + "x" + std::to_string(out.height);
  if (out.type == WorkloadType::diffuse) out.name += "-s" + std::to_string(out.samples);
  if (out.type == WorkloadType::cone && out.spread != 1.0) out.name += "-k" + size_text(out.spread);
  if (tree) {
    out.name += "-d" + std::to_string(out.max_depth);
    if (out.cutoff > 0) out.name += "-c" + size_text(out.cutoff);
  }
  return out;
}

}  // namespace

std::filesystem::path spd_dir(const std::filesystem::path& source_dir) {
  if (const char* shared = std::getenv("CB_SHARED_DIR")) return std::filesystem::path(shared) / "scenes/spd";
  return (source_dir / ".." / "shared" / "scenes" / "spd").lexically_normal();
}

std::string fnv1a_hex(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const char* mode_name(Mode m) {
  return m == Mode::count ? "count" : m == Mode::time ? "time" : "both";
}

Experiment parse_experiment(std::string_view text, const std::string& file_label,
                            const std::filesystem::path& base_dir,
                            const std::filesystem::path& source_dir) {
  const JsonDocument doc = JsonDocument::parse(text, {file_label});
  const JsonAt root = doc.root();
  root.expect_keys({"name", "description", "scenes", "strategies", "workloads", "repetitions",
                    "build_repetitions", "build_warmup_ms", "threads", "mode", "baseline",
                    "reference", "budget", "min_time", "interleave", "quality"},
                   {"scenes", "strategies", "workloads"});
  Experiment e;
  e.name = root.has("name") ? root["name"].as_string()
                            : std::filesystem::path(file_label).stem().string();
  if (!std::regex_match(e.name, std::regex("[A-Za-z0-9_.-]+")))
    root["name"].fail("expected letters, digits, '_', '.' or '-' (it names a folder)");
  if (root.has("description")) e.description = root["description"].as_string();
  for (const JsonAt& s : root["scenes"].as_array())
    for (SceneSpec& spec : parse_scene(s, base_dir, source_dir)) e.scenes.push_back(std::move(spec));
  for (const JsonAt& s : root["strategies"].as_array())
    for (StrategySpec& spec : parse_strategy(s)) e.strategies.push_back(std::move(spec));
  for (const JsonAt& w : root["workloads"].as_array()) e.workloads.push_back(parse_workload(w));
  if (e.scenes.empty()) root["scenes"].fail("no scenes");
  if (e.strategies.empty()) root["strategies"].fail("no strategies");
  if (e.workloads.empty()) root["workloads"].fail("no workloads");
  if (root.has("repetitions")) e.repetitions = int(root["repetitions"].as_integer_in(1, 1000));
  if (root.has("build_repetitions"))
    e.build_repetitions = int(root["build_repetitions"].as_integer_in(1, 100));
  if (root.has("build_warmup_ms")) {
    e.build_warmup_ms = root["build_warmup_ms"].as_number();
    if (!(e.build_warmup_ms >= 0 && e.build_warmup_ms <= 60000))
      root["build_warmup_ms"].fail("expected milliseconds in [0, 60000]");
  }
  if (root.has("threads")) {
    e.threads.clear();
    for (const JsonAt& t : root["threads"].one_or_many())
      e.threads.push_back(int(t.as_integer_in(1, 1024)));
    if (e.threads.empty()) root["threads"].fail("empty list of thread counts");
  }
  if (root.has("mode")) {
    const std::string m = root["mode"].as_string();
    if (m == "count") e.mode = Mode::count;
    else if (m == "time") e.mode = Mode::time;
    else if (m == "both") e.mode = Mode::both;
    else root["mode"].fail("expected one of \"count\", \"time\", \"both\"");
  }
  for (const char* key : {"baseline", "reference"}) {
    if (!root.has(key)) continue;
    const std::string name = root[key].as_string();
    try {
      find_strategy(name);
    } catch (const UsageError& err) {
      root[key].fail(err.what());
    }
    (std::string(key) == "baseline" ? e.baseline : e.reference) = name;
  }
  if (root.has("min_time")) {
    e.min_time = root["min_time"].as_number();
    if (!(e.min_time > 0 && e.min_time <= 60)) root["min_time"].fail("expected seconds in (0, 60]");
  }
  if (root.has("interleave")) e.interleave = root["interleave"].as_bool();
  if (root.has("quality")) e.quality = root["quality"].as_bool();
  if (root.has("budget")) {
    const JsonAt b = root["budget"];
    b.expect_keys({"max_prim_tests"}, {"max_prim_tests"});
    e.max_prim_tests = b["max_prim_tests"].as_number();
    if (!(e.max_prim_tests > 0)) b["max_prim_tests"].fail("expected a positive number");
  }
  return e;
}

Experiment load_experiment(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  Experiment e = parse_experiment(text, path.string(), path.parent_path(), CB_SOURCE_DIR);
  e.file = path;
  e.hash = fnv1a_hex(text);
  return e;
}

}  // namespace cb
