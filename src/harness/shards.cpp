#include "harness/shards.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/printable.hpp"
#include "harness/journal.hpp"
#include "harness/run_context.hpp"
#include "io/atomic_write.hpp"
#include "io/scene_io.hpp"

namespace cb {
namespace {

constexpr const char* kManifest = "shard.json";

std::string shard_id(const CellPlan& plan, const Cell& c) {
  return plan.scenes[c.scene].name + ".t" + std::to_string(c.threads);
}

const Shard* find_shard(const std::vector<Shard>& shards, const std::string& id) {
  for (const Shard& s : shards)
    if (s.id == id) return &s;
  return nullptr;
}

// What a merge checks a shard against: which experiment file and binary made it, where.
nlohmann::json manifest(const Experiment& e, const Shard& s) {
  return {{"shard", s.id},
          {"experiment", e.name},
          {"experiment_file", e.file.empty() ? "" : std::filesystem::absolute(e.file).lexically_normal().string()},
          {"experiment_hash", e.hash},
          {"binary_hash", executable_hash()},
          {"git_revision", git_revision()},
          {"cpu_model", cpu_model()},
          {"host_name", host_name()},
          {"date", utc_now_iso()},
          {"threads", s.threads},
          {"cells", s.cells.size()}};
}

nlohmann::json read_manifest(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kManifest;
  if (!std::filesystem::exists(path))
    throw InputError(dir.string() + ": no " + kManifest + ", not the output of `cullbench sweep --shard`");
  const nlohmann::json m = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (m.is_discarded() || !m.is_object() || !m.contains("shard") || !m.contains("experiment_hash") ||
      !m.contains("binary_hash") || !m.contains("experiment_file"))
    throw InputError(path.string() + ": not a shard manifest");
  return m;
}

std::string field(const nlohmann::json& m, const char* key) {
  return m.contains(key) && m[key].is_string() ? m[key].get<std::string>() : "?";
}

}  // namespace

std::vector<Shard> plan_shards(const Experiment& e) {
  const CellPlan plan = expand_cells(e);
  std::vector<Shard> shards;
  std::map<std::string, std::size_t> index;
  for (const Cell& c : plan.cells) {
    const std::string id = shard_id(plan, c);
    auto [it, fresh] = index.try_emplace(id, shards.size());
    if (fresh) shards.push_back({id, c.threads, {}});
    shards[it->second].cells.push_back(c);
  }
  return shards;
}

void print_plan(const Experiment& e, std::ostream& out) {
  for (const Shard& s : plan_shards(e)) out << s.id << " " << s.threads << " " << s.cells.size() << "\n";
}

SweepSummary run_shard(const Experiment& e, const std::string& id, const std::filesystem::path& out) {
  const std::vector<Shard> shards = plan_shards(e);
  const Shard* shard = find_shard(shards, id);
  if (!shard)
    throw UsageError("--shard '" + printable(id) + "': " + e.file.string() + " has no such shard (" +
                     std::to_string(shards.size()) + " shards; `cullbench sweep " + e.file.string() + " --plan` lists them)");
  if (std::filesystem::exists(out) && !std::filesystem::is_empty(out))
    throw UsageError("--out " + out.string() + ": exists and is not empty; remove it to run the shard again");
  std::filesystem::path partial = out;
  partial += ".partial";
  std::filesystem::remove_all(partial);
  SweepSummary summary = run_sweep_cells(e, shard->cells, {partial, "", false});
  write_file_atomically(partial / kManifest, manifest(e, *shard).dump(2) + "\n");
  std::filesystem::remove(out);  // an empty folder (a workflow engine may make it)
  std::filesystem::rename(partial, out);
  summary.json = out / summary.json.filename();
  summary.csv = out / summary.csv.filename();
  return summary;
}

std::filesystem::path shard_experiment_file(const std::filesystem::path& dir) {
  return field(read_manifest(dir), "experiment_file");
}

SweepSummary merge_shards(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out,
                          const Experiment& e) {
  if (shard_dirs.empty()) throw UsageError("--merge: no shard folders given");
  std::vector<nlohmann::json> manifests;
  for (const auto& dir : shard_dirs) manifests.push_back(read_manifest(dir));
  const std::vector<Shard> shards = plan_shards(e);
  const std::string binary = executable_hash();

  std::map<std::string, std::size_t> given;  // shard id -> position in shard_dirs
  std::map<std::string, nlohmann::json> finished;
  for (std::size_t i = 0; i < shard_dirs.size(); ++i) {
    const nlohmann::json& m = manifests[i];
    const std::string where = (shard_dirs[i] / kManifest).string() + ": ";
    const std::string id = field(m, "shard");
    if (field(m, "experiment_hash") != e.hash)
      throw InputError(where + "a shard of another experiment file (" + field(m, "experiment_file") + ", hash " +
                       field(m, "experiment_hash") + "; merging " + e.file.string() + ", hash " + e.hash + ")");
    if (field(m, "binary_hash") != binary)
      throw InputError(where + "made by another cullbench binary (hash " + field(m, "binary_hash") + ", this one " +
                       binary + "); run every shard and the merge with one build");
    const Shard* shard = find_shard(shards, id);
    if (!shard) throw InputError(where + "shard '" + printable(id) + "' is not in the plan of " + e.file.string());
    if (auto [it, fresh] = given.try_emplace(id, i); !fresh)
      throw InputError(where + "shard '" + id + "' is given twice (also " + shard_dirs[it->second].string() + ")");
    const JournalContents journal = read_journal(shard_dirs[i] / "journal.jsonl", e);
    for (const Cell& c : shard->cells) {
      const auto r = journal.finished.find(c.name);
      if (r == journal.finished.end())
        throw InputError((shard_dirs[i] / "journal.jsonl").string() + ": cell " + c.name + " of shard '" + id + "' is missing");
      finished[c.name] = r->second;
    }
  }
  nlohmann::json hosts = nlohmann::json::array();
  std::set<std::string> cpus;
  for (const Shard& s : shards) {
    const auto it = given.find(s.id);
    if (it == given.end())
      throw InputError("--merge: shard '" + s.id + "' of " + e.file.string() + " is missing (" + std::to_string(given.size()) +
                       " of " + std::to_string(shards.size()) + " given; run it with --shard " + s.id + ")");
    const nlohmann::json& m = manifests[it->second];
    hosts.push_back({{"shard", s.id}, {"host_name", field(m, "host_name")}, {"cpu_model", field(m, "cpu_model")},
                     {"date", field(m, "date")}});
    cpus.insert(field(m, "cpu_model"));
  }

  std::vector<Cell> cells;
  for (const Shard& s : shards) cells.insert(cells.end(), s.cells.begin(), s.cells.end());
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.index < b.index; });
  std::filesystem::create_directories(out);
  {
    Journal journal(out / "journal.jsonl", e, false);
    for (const Cell& c : cells) journal.append(finished.at(c.name));
  }
  SweepSummary summary = finish_sweep(e, cells, finished, out, {{"shards", hosts}, {"shard_cpu_models", cpus}});
  summary.selected = cells.size();
  summary.resumed = cells.size();
  return summary;
}

}  // namespace cb
