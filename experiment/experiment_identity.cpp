#include "experiment/experiment_identity.hpp"

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "loaders/config_files.hpp"
#include "loaders/experiment_spec.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::string member(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) return "";
  return j.at(key).get<std::string>();
}

ExperimentIdentity parse(const fs::path& file) {
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file.string()));
    ExperimentIdentity id;
    const std::string kind = j.at("experiment").get<std::string>();
    const auto k = value_named(kExperimentKindNames, kind);
    if (!k)
      throw InputError(file.string() + ": experiment '" + kind + "' is not one of " +
                       name_list(kExperimentKindNames));
    id.kind = *k;
    id.scale = j.at("scale").get<std::string>();
    const std::string chain = member(j, "chain");
    if (id.kind == ExperimentKind::kPaper)
      id.chain = parse_chain(chain, file.string() + ": chain");
    else if (!chain.empty())
      throw InputError(file.string() + ": chain: only the paper experiment has one");
    return id;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

std::string describe(const ExperimentIdentity& id) {
  std::string out =
      std::string("the ") + std::string(name_of(kExperimentKindNames, id.kind)) + " experiment";
  if (!id.scale.empty()) out += " at scale " + id.scale;
  if (id.chain) out += std::string(" with the ") + chain_name(*id.chain) + " chain";
  return out;
}

}  // namespace

std::optional<ExperimentIdentity> read_experiment_identity(const fs::path& dir) {
  const fs::path file = dir / "experiment.json";
  std::error_code ec;
  if (fs::exists(file, ec)) return parse(file);
  // From before experiment.json: the paper experiment's chain file, or runs.
  const fs::path chain_file = dir / "chain.json";
  if (fs::exists(chain_file, ec)) {
    try {
      const std::string chain =
          nlohmann::json::parse(read_file(chain_file.string())).at("chain").get<std::string>();
      return ExperimentIdentity{ExperimentKind::kPaper, "",
                                parse_chain(chain, chain_file.string() + ": chain")};
    } catch (const nlohmann::json::exception& e) {
      throw InputError(chain_file.string() + ": " + e.what());
    }
  }
  if (fs::is_directory(dir / "runs" / "coevolution-seed-01", ec))
    return ExperimentIdentity{ExperimentKind::kCoevolution, "", std::nullopt};
  if (fs::is_directory(dir / "runs", ec) && !fs::is_empty(dir / "runs", ec))
    return ExperimentIdentity{ExperimentKind::kPaper, "", OpponentChain::kBaseline};
  return std::nullopt;
}

ConfigRecord config_record(const std::string& config_dir, const std::vector<std::string>& files) {
  ConfigRecord r{config_dir, {}};
  std::vector<std::string> all = {"world.yaml", "units.yaml", "scenarios.yaml", "baseline.yaml",
                                  "render.yaml"};
  all.insert(all.end(), files.begin(), files.end());
  const fs::path base = fs::weakly_canonical(config_dir);
  for (const std::string& f : all) {
    const fs::path path = fs::path(f).is_absolute() ? fs::path(f) : base / f;
    const fs::path relative = fs::weakly_canonical(path).lexically_relative(base);
    const std::string key = !relative.empty() && *relative.begin() != ".."
                                ? relative.generic_string()
                                : path.generic_string();
    std::error_code ec;
    r.files[key] =
        fs::is_regular_file(path, ec) ? config_digest(read_file(path.string())) : "absent";
  }
  return r;
}

namespace {

// The files whose digests differ between two records (or that one lacks).
std::vector<std::string> changed_files(const std::map<std::string, std::string>& a,
                                       const std::map<std::string, std::string>& b) {
  std::vector<std::string> out;
  for (const auto& [name, digest] : a) {
    const auto it = b.find(name);
    if (it == b.end() || it->second != digest) out.push_back(name);
  }
  for (const auto& [name, digest] : b)
    if (!a.count(name)) out.push_back(name);
  return out;
}

// DIR/experiment.json's "config", if it has one.
std::optional<std::map<std::string, std::string>> recorded_config(const fs::path& dir) {
  const fs::path file = dir / "experiment.json";
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file.string()));
    if (!j.contains("config")) return std::nullopt;
    return j.at("config").get<std::map<std::string, std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

// Removes what depends on the changed files: the videos and the gallery for
// the render style alone, everything else otherwise (every stage reads the
// simulator's files or the experiment settings, directly or through the
// runs before it).
void redo_changed(const fs::path& dir, const std::vector<std::string>& changed,
                  const std::function<void(const std::string&)>& say) {
  const bool render_only = changed.size() == 1 && changed[0] == "render.yaml";
  std::vector<fs::path> doomed;
  if (render_only) {
    doomed = {dir / "videos", dir / "gallery"};
  } else {
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
      if (e.path().filename() != "experiment.json") doomed.push_back(e.path());
  }
  std::string what;
  for (const fs::path& p : doomed) {
    std::error_code ec;
    if (!fs::exists(p, ec)) continue;
    fs::remove_all(p);
    what += (what.empty() ? "" : ", ") + p.filename().string();
  }
  say(changed[0] + " changed: removed " + (what.empty() ? std::string("nothing") : what) +
      " to redo " + (render_only ? "the videos and the gallery" : "every stage"));
}

}  // namespace

void settle_experiment_identity(const fs::path& dir, const ExperimentIdentity& id,
                                const ConfigRecord& config, ConfigChange change,
                                const std::function<void(const std::string&)>& say) {
  if (const auto recorded = read_experiment_identity(dir)) {
    const bool same = recorded->kind == id.kind && recorded->chain == id.chain &&
                      (recorded->scale.empty() || recorded->scale == id.scale);
    if (!same) {
      ExperimentIdentity continuing = *recorded;
      if (continuing.scale.empty()) continuing.scale = id.scale;
      std::string words;
      for (const std::string& w : experiment_arguments(continuing)) words += " " + w;
      throw InputError(dir.string() + ": holds " + describe(*recorded) + ", not " + describe(id) +
                       "; continue it with `experiment" + words + "`, or choose another --out");
    }
    if (const auto files = recorded_config(dir)) {
      const std::vector<std::string> changed = changed_files(*files, config.files);
      if (!changed.empty()) {
        if (change == ConfigChange::kRefuse) {
          const auto was = files->find(changed[0]);
          const auto now = config.files.find(changed[0]);
          const bool missing = now == config.files.end() || now->second == "absent";
          const bool added = was == files->end() || was->second == "absent";
          const std::string path = fs::path(changed[0]).is_absolute()
                                       ? changed[0]
                                       : (fs::path(config.dir) / changed[0]).string();
          const std::string what =
              missing ? ": is missing, but " + dir.string() + " was made with it"
              : added
                  ? ": is new, but " + dir.string() + " was made without it"
                  : ": differs from the " + changed[0] + " that " + dir.string() + " was made with";
          throw InputError(path + what +
                           " (experiment.json); add --redo-changed to redo the stages that read "
                           "it, or choose another --out");
        }
        redo_changed(dir, changed, say);
      }
    }
  }
  fs::create_directories(dir);
  nlohmann::ordered_json j{{"experiment", name_of(kExperimentKindNames, id.kind)},
                           {"scale", id.scale}};
  if (id.chain) j["chain"] = chain_name(*id.chain);
  j["config"] = config.files;
  write_file_if_changed((dir / "experiment.json").string(), j.dump() + "\n");
}

std::vector<std::string> experiment_arguments(const ExperimentIdentity& id) {
  std::vector<std::string> out{std::string(name_of(kExperimentKindNames, id.kind))};
  if (!id.scale.empty()) out.insert(out.end(), {"--scale", id.scale});
  if (id.chain) out.insert(out.end(), {"--chain", chain_name(*id.chain)});
  return out;
}

}  // namespace micro3d
