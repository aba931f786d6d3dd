#include "experiment/experiment_identity.hpp"

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"
#include "evolve/run_files.hpp"
#include "loaders/experiment_spec.hpp"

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
    id.chain = member(j, "chain");
    if (id.kind == ExperimentKind::kPaper)
      parse_chain(id.chain, file.string() + ": chain");
    else if (!id.chain.empty())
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
  if (!id.chain.empty()) out += " with the " + id.chain + " chain";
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
      parse_chain(chain, chain_file.string() + ": chain");
      return ExperimentIdentity{ExperimentKind::kPaper, "", chain};
    } catch (const nlohmann::json::exception& e) {
      throw InputError(chain_file.string() + ": " + e.what());
    }
  }
  if (fs::is_directory(dir / "runs" / "coevolution-seed-01", ec))
    return ExperimentIdentity{ExperimentKind::kCoevolution, "", ""};
  if (fs::is_directory(dir / "runs", ec) && !fs::is_empty(dir / "runs", ec))
    return ExperimentIdentity{ExperimentKind::kPaper, "", chain_name(OpponentChain::kBaseline)};
  return std::nullopt;
}

void settle_experiment_identity(const fs::path& dir, const ExperimentIdentity& id) {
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
  }
  fs::create_directories(dir);
  nlohmann::ordered_json j{{"experiment", name_of(kExperimentKindNames, id.kind)},
                           {"scale", id.scale}};
  if (!id.chain.empty()) j["chain"] = id.chain;
  write_file_if_changed((dir / "experiment.json").string(), j.dump() + "\n");
}

std::vector<std::string> experiment_arguments(const ExperimentIdentity& id) {
  std::vector<std::string> out{std::string(name_of(kExperimentKindNames, id.kind))};
  if (!id.scale.empty()) out.insert(out.end(), {"--scale", id.scale});
  if (!id.chain.empty()) out.insert(out.end(), {"--chain", id.chain});
  return out;
}

}  // namespace micro3d
