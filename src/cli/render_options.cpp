// The table of render flags, and the two walks over it: adding the flags, reporting the values.
#include "render_options.hpp"

#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace cb {
namespace {

using Member = std::variant<bool RenderSettings::*, int RenderSettings::*, float RenderSettings::*,
                            IntegratorKind RenderSettings::*,
                            std::vector<std::string> RenderSettings::*>;

struct Row {
  const char* flag;
  Member member;
  const char* stats_key;  // a JSON pointer into the stats file; null: not reported there
  const char* help;
};

const Row kRows[] = {
    {"--spd", &RenderSettings::spd, "/settings/spd",
     "SPD standard mode: corner rays, depth 5, no cutoff"},
    {"--max-depth", &RenderSettings::max_depth, "/settings/max_depth",
     "deepest ray traced (eye ray = 1)"},
    {"--cutoff", &RenderSettings::cutoff, "/settings/cutoff", "adaptive depth control threshold"},
    {"--threads", &RenderSettings::threads, nullptr, "worker threads (0 = all)"},
    {"--no-count", &RenderSettings::count, "/settings/counting",
     "time the non-counting variant (no test counts)"},
    {"--integrator", &RenderSettings::integrator, "/integrator", "whitted, distributed, path or cone"},
    {"--spp", &RenderSettings::spp, "/spp", "samples per pixel (stratified; 1 = the pixel centre)"},
    {"--light-samples", &RenderSettings::light_samples, "/light_samples",
     "samples per area light and hit (0 = each light's own)"},
    {"--uniform", &RenderSettings::uniform_lobes, "/uniform_lobes",
     "sample lobes uniformly on the hemisphere (no importance)"},
    {"--disable", &RenderSettings::disabled, "/disabled",
     "switch an effect off: area_light, glossy, depth_of_field, environment_map, "
     "reflection_map, diffuse (repeatable)"},
    {"--reflection-map-width", &RenderSettings::reflection_map_width, nullptr,
     "width of baked reflection maps"},
};

const std::pair<const char*, IntegratorKind> kIntegrators[] = {
    {"whitted", IntegratorKind::whitted},
    {"distributed", IntegratorKind::distributed},
    {"path", IntegratorKind::path},
    {"cone", IntegratorKind::cone},
};

std::string integrator_name(IntegratorKind kind) {
  for (const auto& [name, k] : kIntegrators)
    if (k == kind) return name;
  return "unknown";
}

}  // namespace

void add_render_setting_options(CLI::App& sub, RenderSettings& settings) {
  for (const Row& row : kRows)
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(settings.*member)>;
          if constexpr (std::is_same_v<T, bool>) {
            sub.add_flag_callback(
                row.flag, [&settings, member] { settings.*member = !(RenderSettings{}.*member); },
                row.help);
          } else if constexpr (std::is_same_v<T, IntegratorKind>) {
            std::vector<std::string> names;
            for (const auto& [name, kind] : kIntegrators) names.emplace_back(name);
            sub.add_option_function<std::string>(
                   row.flag,
                   [&settings, member](const std::string& given) {
                     for (const auto& [name, kind] : kIntegrators)
                       if (given == name) settings.*member = kind;
                   },
                   row.help)
                ->check(CLI::IsMember(names));
          } else {
            sub.add_option(row.flag, settings.*member, row.help);
          }
        },
        row.member);
}

void add_render_settings_json(const RenderSettings& settings, nlohmann::json& stats) {
  for (const Row& row : kRows) {
    if (!row.stats_key) continue;
    std::visit(
        [&](auto member) {
          const auto& value = settings.*member;
          nlohmann::json& at = stats[nlohmann::json::json_pointer(row.stats_key)];
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, IntegratorKind>)
            at = integrator_name(value);
          else
            at = value;
        },
        row.member);
  }
}

}  // namespace cb
