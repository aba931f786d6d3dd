#include "replays/replay_index.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"

namespace micro3d::replay {
namespace {

constexpr const char* kFormat = "micro3d-replay-index";
constexpr int kVersion = 1;
constexpr const char* kSideNames[2] = {"player", "opponent"};

int side_of(const std::string& name) {
  for (int side = 0; side < 2; ++side)
    if (name == kSideNames[side]) return side;
  throw InputError("member_side '" + name + "': expected player or opponent");
}

ReplayIndex parse(const nlohmann::json& j) {
  if (j.at("format") != kFormat || j.at("version") != kVersion)
    throw InputError(std::string("expected format ") + kFormat + " version " +
                     std::to_string(kVersion));
  ReplayIndex index;
  index.title = j.at("title").get<std::string>();
  for (const auto& r : j.at("replays"))
    index.replays.push_back({r.at("file").get<std::string>(),
                             side_of(r.at("member_side").get<std::string>()),
                             r.at("scenario_label").get<std::string>()});
  return index;
}

}  // namespace

std::string replay_index_json(const ReplayIndex& index) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["title"] = index.title;
  j["replays"] = nlohmann::json::array();
  for (const IndexedReplay& r : index.replays)
    j["replays"].push_back({{"file", r.file},
                            {"member_side", kSideNames[r.member_side]},
                            {"scenario_label", r.scenario_label}});
  return j.dump(2) + "\n";
}

void write_replay_index(const std::string& path, const ReplayIndex& index) {
  write_file_atomically(path, replay_index_json(index));
}

std::string replay_index_path(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec)
             ? (std::filesystem::path(path) / "index.json").string()
             : path;
}

ReplayIndex read_replay_index(const std::string& path) {
  const std::string file = replay_index_path(path);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse(nlohmann::json::parse(text.str()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not a replay index: " + e.what());
  } catch (const InputError& e) {
    throw InputError(file + ": not a replay index: " + e.what());
  }
}

}  // namespace micro3d::replay
