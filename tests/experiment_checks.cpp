#include "tests/experiment_checks.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "replays/member_replay.hpp"
#include "replays/replay_index.hpp"
#include "rundir/run_directory.hpp"
#include "tests/cli_runner.hpp"

namespace micro3d::test {

namespace fs = std::filesystem;

std::vector<Individual> front_file(const fs::path& p) {
  return read_population_csv(p.string(), {"damage_done", "survival"});
}

std::string bits_of(const Individual& m) {
  std::string bits;
  for (auto bit : m.genome) bits += bit ? '1' : '0';
  return bits;
}

Individual most_damage(const fs::path& front) {
  const auto f = front_file(front);
  Individual best = f.front();
  for (const auto& m : f)
    if (m.objectives[0] > best.objectives[0] ||
        (m.objectives[0] == best.objectives[0] &&
         (m.objectives[1] > best.objectives[1] ||
          (m.objectives[1] == best.objectives[1] && m.id < best.id))))
      best = m;
  return best;
}

std::size_t recorded_members(const std::vector<Individual>& front, bool knee) {
  std::set<std::vector<double>> distinct;
  for (const auto& m : front) distinct.insert(m.objectives);
  if (knee && distinct.size() >= 3) return 3;
  return std::min<std::size_t>(distinct.size(), 2);
}

void expect_replays_score_their_members(const fs::path& d) {
  for (const char* group : {"vultures", "zealots"}) {
    std::map<std::uint64_t, std::array<double, 4>> sums;  // dd, sv, member dd, member sv
    const fs::path dir = d / "replays" / group;
    const replay::ReplayIndex index = replay::read_replay_index(dir.string());
    EXPECT_FALSE(index.replays.empty()) << group;
    for (const auto& e : index.replays) {
      const replay::MemberReplay m =
          replay::read_member_replay((dir / e.file).string(), e.member_side);
      auto& s = sums[m.member];
      s[0] += m.result.damage_done / 3;
      s[1] += m.result.survival / 3;
      s[2] = m.member_damage_done;
      s[3] = m.member_survival;
    }
    for (const auto& [member, s] : sums) {
      EXPECT_NEAR(s[0], s[2], 1e-12) << group << " member " << member;
      EXPECT_NEAR(s[1], s[3], 1e-12) << group << " member " << member;
    }
  }
}

void expect_evaluate_reproduces_statistics(const fs::path& d, const std::string& experiment) {
  const auto stats = nlohmann::json::parse(slurp(d / "stats" / "evaluations.json"));
  const std::string common = " --seed 2026 --json --experiment " + experiment;
  const std::pair<const char*, std::string> checks[] = {
      {"random_training", "--random 40 --scenarios training"},
      {"random_random", "--random 40 --scenarios random:6"},
      {"R0", "--front " + (d / "fronts" / "P0.csv").string() + " --scenarios random:6"},
      {"Rlast", "--front " + (d / "fronts" / "Plast.csv").string() + " --scenarios random:6"}};
  for (const auto& [key, args] : checks) {
    const CommandResult r = run("evaluate " + args + common);
    ASSERT_EQ(r.code, 0) << args << "\n" << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out), stats[key]) << key;
  }
}

}  // namespace micro3d::test
