// Competitive co-evolution: opponent selection (shared sampling, the hall of
// fame) and the knee on constructed outcomes, game deduplication, the CIAO
// data and master tournament against a game whose outcomes are known, and
// whole runs (seed, thread count, resume after a kill) of the micro game.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <set>

#include "base/input_error.hpp"
#include "micro/coevolution_setup.hpp"
#include "nsga2/coevolution.hpp"
#include "nsga2/coevolution_measures.hpp"
#include "nsga2/knee.hpp"
#include "nsga2/opponent_selection.hpp"
#include "rundir/coevolution_files.hpp"
#include "rundir/coevolution_run.hpp"
#include "rundir/measures_csv.hpp"
#include "rundir/run_files.hpp"
#include "sim/chromosome.hpp"
#include "tests/test_support.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() /
                     ("micro3d_coevolution_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p.string();
}

// --- Opponent selection ---------------------------------------------------

TEST(SharedSampling, PrefersOpponentsThatBeatMembersOthersDoNot) {
  // c0 beats four members, c1 three of the same, c2 two others: after c0,
  // c1's members are shared (worth 1/2 each, 1.5) and c2's are not (2).
  const std::vector<std::vector<std::uint64_t>> beaten = {{1, 2, 3, 4}, {1, 2, 3}, {5, 6}, {}};
  const std::vector<int> identity = {0, 1, 2, 3};
  EXPECT_EQ(shared_sample(beaten, 2, identity), (std::vector<int>{0, 2}));
  EXPECT_EQ(shared_sample(beaten, 3, identity), (std::vector<int>{0, 2, 1}));
  // Asking for more than there are gives every candidate once.
  EXPECT_EQ(shared_sample(beaten, 9, identity).size(), 4u);
}

TEST(SharedSampling, WeighsEachBeatenMemberByOneOverOnePlusItsBeaters) {
  // After c0 and c1 (both beat 7), c2 beating 7 scores 1/3; c3 beating an
  // unbeaten member scores 1/2 although c2 beats as many.
  const std::vector<std::vector<std::uint64_t>> beaten = {{7, 8}, {7, 9}, {7}, {10}};
  EXPECT_EQ(shared_sample(beaten, 4, std::vector<int>{0, 1, 2, 3}), (std::vector<int>{0, 1, 3, 2}));
}

TEST(SharedSampling, TiesGoToTheEarliestInThePriority) {
  const std::vector<std::vector<std::uint64_t>> beaten = {{1}, {2}, {}};
  EXPECT_EQ(shared_sample(beaten, 1, std::vector<int>{0, 1, 2}), (std::vector<int>{0}));
  EXPECT_EQ(shared_sample(beaten, 1, std::vector<int>{1, 0, 2}), (std::vector<int>{1}));
  // Nobody beats anybody: the priority alone decides.
  const std::vector<std::vector<std::uint64_t>> none(3);
  EXPECT_EQ(shared_sample(none, 2, std::vector<int>{2, 0, 1}), (std::vector<int>{2, 0}));
}

TEST(HallOfFame, LatestOrUniformAmongEarlierChampions) {
  Rng rng(1);
  EXPECT_EQ(hall_of_fame_sample(5, 3, HallOfFameChoice::kLatest, rng), (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(hall_of_fame_sample(2, 3, HallOfFameChoice::kLatest, rng), (std::vector<int>{0, 1}));
  EXPECT_TRUE(hall_of_fame_sample(0, 3, HallOfFameChoice::kUniform, rng).empty());
  std::vector<int> seen(10, 0);
  for (int k = 0; k < 2000; ++k) {
    const std::vector<int> s = hall_of_fame_sample(10, 3, HallOfFameChoice::kUniform, rng);
    ASSERT_EQ(s.size(), 3u);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_EQ(std::set<int>(s.begin(), s.end()).size(), 3u);
    for (int i : s) ++seen[i];
  }
  for (int n : seen) EXPECT_NEAR(n, 600, 90);  // 2000 x 3 / 10 each, uniform
}

Individual member(std::uint64_t id, std::vector<double> objectives = {0, 0}) {
  Individual ind;
  ind.id = id;
  ind.genome = Genome(4, static_cast<std::uint8_t>(id % 2));
  ind.objectives = std::move(objectives);
  return ind;
}

TEST(Opponents, HallOfFameFirstThenASampleThatMakesUpTheNumber) {
  CoevolutionSettings settings;
  settings.sample = 2;
  settings.hall_of_fame = 3;
  settings.hall_of_fame_choice = HallOfFameChoice::kLatest;
  std::vector<Individual> population;
  for (std::uint64_t id = 10; id < 16; ++id) population.push_back(member(id));
  // One champion so far, still in the population: it is not drawn twice.
  const std::vector<Champion> hall = {{0, member(12)}};
  std::vector<BeatRecord> beats;
  for (const auto& ind : population) beats.push_back({ind.id, {}});
  beats[4].beaten = {100, 101};  // id 14 beat two members
  beats[1].beaten = {100};       // id 11 beat one of them
  Rng rng(3);
  const std::vector<Opponent> o =
      Coevolution::choose_opponents(settings, population, beats, hall, false, rng);
  ASSERT_EQ(o.size(), 5u);
  // Shared sampling's first two choices, then random tie-breaking among
  // those that beat nothing (id 11 scores 1/2 after 14); the champion last.
  EXPECT_EQ(o[0].member.id, 14u);
  EXPECT_EQ(o[1].member.id, 11u);
  EXPECT_EQ(o.back().member.id, 12u);
  EXPECT_EQ(o.back().source, OpponentSource::kHallOfFame);
  std::set<std::uint64_t> ids;
  for (const auto& x : o) ids.insert(x.member.id);
  EXPECT_EQ(ids.size(), 5u);
  for (std::size_t k = 0; k + 1 < o.size(); ++k)
    EXPECT_EQ(o[k].source, OpponentSource::kPopulation);
}

TEST(Knee, LargestSumOfScaledObjectivesTiesToTheLowestId) {
  std::vector<Individual> front = {member(4, {0, 1}), member(3, {0.5, 0.6}), member(2, {0.6, 0.3}),
                                   member(1, {1, 0})};
  EXPECT_EQ(knee_index(front), 1);  // scaled sums 1, 1.1, 0.9, 1
  front = {member(4, {0, 1}), member(1, {1, 0})};
  EXPECT_EQ(knee_index(front), 1);  // both sum to 1: the lower id
  front = {member(9, {0.2, 0.2})};
  EXPECT_EQ(knee_index(front), 0);
  // Scaling: survival's small spread counts as much as damage's large one.
  front = {member(1, {0, 0.91}), member(2, {0.5, 0.905}), member(3, {1, 0.9})};
  EXPECT_EQ(knee_index(front), 0);  // sums 1, 1, 1: the lowest id
  front = {member(1, {0, 0.91}), member(2, {0.6, 0.906}), member(3, {1, 0.9})};
  EXPECT_EQ(knee_index(front), 1);  // 0.6 + 0.6 = 1.2
}

// --- A game whose outcomes are known ---------------------------------------

// Genomes of 6 bits. Side s's value is its genome's number of ones over 6;
// in scenario c the side with the larger value + c/10 (side 0) wins. Each
// side's objectives: (own value, 1 - other's value). Records every pairing.
class CountingGame : public TwoPlayerGame {
 public:
  int genome_bits(int) const override { return 6; }
  int scenario_count() const override { return 2; }
  int objective_count() const override { return 2; }
  std::vector<std::string> objective_names() const override { return {"a", "b"}; }
  std::vector<double> reference_point() const override { return {0, 0}; }
  static double value(const Genome& g) {
    int ones = 0;
    for (auto b : g) ones += b;
    return ones / 6.0;
  }
  void play(std::span<const GamePairing> pairings, int, std::span<GameResult> out) override {
    ++batches;
    for (std::size_t i = 0; i < pairings.size(); ++i) {
      const double v0 = value(*pairings[i].genomes[0]) + 0.1 * pairings[i].scenario;
      const double v1 = value(*pairings[i].genomes[1]);
      out[i].objectives[0] = {v0, 1 - v1};
      out[i].objectives[1] = {v1, 1 - v0};
      keys.push_back(
          game_key(*pairings[i].genomes[0], *pairings[i].genomes[1], pairings[i].scenario));
    }
  }
  std::vector<std::string> keys;
  int batches = 0;
};

Genome ones(int n) {
  Genome g(6, 0);
  for (int k = 0; k < n; ++k) g[k] = 1;
  return g;
}

TEST(ChampionGames, EveryPairOnceWithKnownOutcomes) {
  CountingGame game;
  // Side 0's champions: 1, 4, 4 (the same genome twice) ones; side 1's: 2, 5.
  std::vector<Champion> c0 = {{0, member(1)}, {1, member(2)}, {2, member(3)}};
  c0[0].member.genome = ones(1), c0[1].member.genome = ones(4), c0[2].member.genome = ones(4);
  std::vector<Champion> c1 = {{0, member(7)}, {1, member(8)}};
  c1[0].member.genome = ones(2), c1[1].member.genome = ones(5);
  const std::vector<ChampionGame> cells = champion_games(game, c0, c1, 0);
  ASSERT_EQ(cells.size(), 6u);
  // 2 distinct side-0 genomes x 2 side-1 genomes x 2 scenarios.
  EXPECT_EQ(game.keys.size(), 8u);
  // Row-major: side 0's generations outer.
  EXPECT_EQ(cells[1].generations, (std::array<int, 2>{0, 1}));
  EXPECT_EQ(cells[2].generations, (std::array<int, 2>{1, 0}));
  // Cell (1, 0): 4 ones (+0, +0.1) against 2: mean v0 = 4/6 + 0.05.
  const double v0 = 4 / 6.0 + 0.05, v1 = 2 / 6.0;
  EXPECT_NEAR(cells[2].objectives[0][0], v0, 1e-12);
  EXPECT_NEAR(cells[2].objectives[1][1], 1 - v0, 1e-12);
  EXPECT_NEAR(cells[2].margin, 2 * (v0 - v1), 1e-12);
  EXPECT_EQ(cells[2].winner, 0);
  EXPECT_EQ(cells[1].winner, 1);  // 1 one against 5
  EXPECT_EQ(cells[3].winner, 1);  // 4 + 0.05 against 5

  const std::vector<MasterScore> scores = master_tournament(cells);
  ASSERT_EQ(scores.size(), 5u);
  EXPECT_EQ(scores[0].side, 0);
  EXPECT_EQ(scores[0].wins, 0);  // 1 one beats neither
  EXPECT_EQ(scores[0].losses, 2);
  EXPECT_EQ(scores[1].wins, 1);  // 4 ones beat 2, lose to 5
  EXPECT_DOUBLE_EQ(scores[1].score, 0.5);
  EXPECT_EQ(scores[3].side, 1);
  EXPECT_EQ(scores[3].generation, 0);
  EXPECT_EQ(scores[3].wins, 1);  // 2 ones beat the 1-one champion only
  EXPECT_EQ(scores[4].wins, 3);
  EXPECT_DOUBLE_EQ(scores[4].score, 1.0);
  EXPECT_NEAR(scores[4].mean_objectives[0], 5 / 6.0, 1e-12);
}

TEST(ChampionGames, DrawsCountHalf) {
  CountingGame game;
  std::vector<Champion> c0 = {{0, member(1)}}, c1 = {{0, member(2)}};
  c0[0].member.genome = ones(3), c1[0].member.genome = ones(3);
  // Scenario 0 a draw, scenario 1 side 0 by 0.1: the mean is a win for 0.
  const std::vector<ChampionGame> cells = champion_games(game, c0, c1, 0);
  EXPECT_EQ(cells[0].winner, 0);
  std::vector<ChampionGame> drawn = cells;
  drawn[0].winner = -1;
  const std::vector<MasterScore> s = master_tournament(drawn);
  EXPECT_EQ(s[0].draws, 1);
  EXPECT_DOUBLE_EQ(s[0].score, 0.5);
}

TEST(GameMargin, EqualSumsAreADrawToTheLastBit) {
  // The micro game's shape: survival is 1 minus the other's damage done.
  for (double x : {0.0, 0.1, 0.3, 1.0 / 3, 0.7, 0.123456789}) {
    GameResult r;
    r.objectives[0] = {x, 1 - x};
    r.objectives[1] = {x, 1 - x};
    EXPECT_EQ(game_margin(r), 0.0) << x;
    EXPECT_EQ(game_winner(r), -1) << x;
  }
  GameResult r;
  r.objectives[0] = {0.5, 0.8};  // dealt half the other's hp, lost a fifth of its own
  r.objectives[1] = {0.2, 0.5};
  EXPECT_DOUBLE_EQ(game_margin(r), 0.6);  // 2 (0.5 - 0.2)
  EXPECT_EQ(game_winner(r), 0);
}

TEST(MeasuresCsv, WritesAndReadsBack) {
  CountingGame game;
  std::vector<Champion> c0 = {{0, member(1)}, {3, member(2)}}, c1 = {{0, member(5)}};
  c0[1].member.genome = ones(5);
  const std::vector<ChampionGame> cells = champion_games(game, c0, c1, 0);
  const std::string dir = temp_dir("csv");
  fs::create_directories(dir);
  write_file_atomically(dir + "/ciao.csv", ciao_csv(cells, {"a", "b"}));
  const std::vector<ChampionGame> back = read_ciao_csv(dir + "/ciao.csv", {"a", "b"});
  ASSERT_EQ(back.size(), cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    EXPECT_EQ(back[k].generations, cells[k].generations);
    EXPECT_EQ(back[k].ids, cells[k].ids);
    EXPECT_EQ(back[k].objectives, cells[k].objectives);
    EXPECT_EQ(back[k].margin, cells[k].margin);
    EXPECT_EQ(back[k].winner, cells[k].winner);
  }
  const std::vector<MasterScore> scores = master_tournament(cells);
  write_file_atomically(dir + "/m.csv", master_tournament_csv(scores, {"a", "b"}));
  const std::vector<MasterScore> m = read_master_tournament_csv(dir + "/m.csv", {"a", "b"});
  ASSERT_EQ(m.size(), scores.size());
  EXPECT_EQ(m[1].score, scores[1].score);
  EXPECT_EQ(m[1].mean_objectives, scores[1].mean_objectives);
  EXPECT_THROW(read_ciao_csv(dir + "/m.csv", {"a", "b"}), InputError);
  fs::remove_all(dir);
}

// --- Deduplication ----------------------------------------------------------

CoevolutionSettings tiny(int population, int sample, int hall_of_fame) {
  CoevolutionSettings s;
  for (auto& ga : s.ga) ga.population = population, ga.mutation_probability = 0.2;
  s.sample = sample;
  s.hall_of_fame = hall_of_fame;
  return s;
}

TEST(Coevolution, EachDistinctGameIsPlayedOnceAndServesBothSides) {
  CountingGame game;
  CoevolutionSettings settings = tiny(2, 2, 0);  // every member meets the whole other population
  settings.reuse_games = false;
  Coevolution co(game, settings, 5);
  co.initialize();
  std::size_t before = game.keys.size();
  // Generation 0: 2 x 2 pairs, each serving both sides, 2 scenarios.
  EXPECT_EQ(co.last_games().games.size(), 8u);
  EXPECT_EQ(before, static_cast<std::size_t>(co.last_games().distinct_games));
  for (int g = 1; g < 6; ++g) {
    co.advance();
    const GenerationGames& games = co.last_games();
    // 4 members x 2 opponents per side, of which the 2 x 2 parents' games
    // are the same for both: 12 pairings, each in 2 scenarios.
    EXPECT_EQ(games.games.size(), 24u);
    const std::set<std::string> played(game.keys.begin() + before, game.keys.end());
    EXPECT_EQ(played.size(), game.keys.size() - before) << "a game was played twice";
    EXPECT_EQ(static_cast<int>(played.size()), games.distinct_games);
    EXPECT_EQ(games.simulated, games.distinct_games);
    before = game.keys.size();
  }
}

TEST(Coevolution, RemembersEarlierGenerationsGames) {
  CountingGame fresh, reusing, forgetful;
  CoevolutionSettings settings = tiny(6, 2, 2);
  settings.reuse_games = false;
  Coevolution a(fresh, settings, 9);
  settings.reuse_games = true;
  Coevolution b(reusing, settings, 9);
  // A memory of 40 games starts afresh every generation or two.
  settings.remembered_games = 40;
  Coevolution c(forgetful, settings, 9);
  a.initialize(), b.initialize(), c.initialize();
  for (int g = 1; g < 8; ++g) a.advance(), b.advance(), c.advance();
  EXPECT_LT(reusing.keys.size(), forgetful.keys.size());
  EXPECT_LT(forgetful.keys.size(), fresh.keys.size());
  // With the whole memory no game is played twice in the run.
  EXPECT_EQ(std::set<std::string>(reusing.keys.begin(), reusing.keys.end()).size(),
            reusing.keys.size());
  EXPECT_LT(std::set<std::string>(fresh.keys.begin(), fresh.keys.end()).size(), fresh.keys.size());
  // Never a different result.
  for (const Coevolution* other : {&b, &c})
    for (int s = 0; s < 2; ++s) {
      ASSERT_EQ(a.side(s).population().size(), other->side(s).population().size());
      for (std::size_t i = 0; i < a.side(s).population().size(); ++i) {
        EXPECT_EQ(a.side(s).population()[i].genome, other->side(s).population()[i].genome);
        EXPECT_EQ(a.side(s).population()[i].objectives, other->side(s).population()[i].objectives);
      }
    }
}

TEST(Coevolution, ObjectivesAreMeansOverTheOpponentsAndScenarios) {
  CountingGame game;
  Coevolution co(game, tiny(4, 2, 1), 2);
  co.initialize();
  co.advance();
  const GenerationGames& g = co.last_games();
  ASSERT_EQ(g.opponents[0].size(), 3u);
  for (const Individual& ind : co.side(0).population()) {
    double a = 0;
    for (std::size_t o = 0; o < g.opponents[0].size(); ++o)
      for (int c = 0; c < 2; ++c) a += CountingGame::value(ind.genome) + 0.1 * c;
    EXPECT_NEAR(ind.objectives[0], a / 6, 1e-12);
    double b = 0;
    for (const Opponent& o : g.opponents[0]) b += 1 - CountingGame::value(o.member.genome);
    EXPECT_NEAR(ind.objectives[1], b / 3, 1e-12);
  }
  // A champion a generation per side, the hall of fame its distinct members.
  EXPECT_EQ(co.champions(0).size(), 2u);
  EXPECT_GE(co.hall_of_fame(0).size(), 1u);
  EXPECT_LE(co.hall_of_fame(0).size(), 2u);
}

TEST(Coevolution, TheSeedDecidesEverything) {
  CountingGame g1, g2, g3;
  Coevolution a(g1, tiny(6, 2, 2), 4), b(g2, tiny(6, 2, 2), 4), c(g3, tiny(6, 2, 2), 5);
  a.initialize(), b.initialize(), c.initialize();
  for (int g = 1; g < 5; ++g) a.advance(), b.advance(), c.advance();
  EXPECT_EQ(coevolution_checkpoint_json({a.snapshot(), {}, {}, {}}),
            coevolution_checkpoint_json({b.snapshot(), {}, {}, {}}));
  EXPECT_NE(coevolution_checkpoint_json({a.snapshot(), {}, {}, {}}),
            coevolution_checkpoint_json({c.snapshot(), {}, {}, {}}));
}

// --- Whole runs of the micro game ------------------------------------------

CoevolutionSpec quick_spec() {
  return load_coevolution(MICRO3D_TEST_CONFIG_DIR "/experiments/coevolution-quick.yaml");
}

CoevolutionRunSettings run_settings(const std::string& dir, int generations, bool resume) {
  const CoevolutionSpec spec = quick_spec();
  CoevolutionRunSettings s;
  s.dir = dir;
  s.generations = generations;
  s.resume = resume;
  s.run_yaml = "run: test\n";
  s.coevolution = coevolution_settings(spec);
  for (auto& ga : s.coevolution.ga) ga.population = 4;
  s.coevolution.sample = 2;
  s.coevolution.hall_of_fame = 1;
  s.seed = 3;
  s.progress = false;
  return s;
}

MicroGame quick_game(int threads) {
  CoevolutionSpec spec = quick_spec();
  spec.tick_limit = 100;
  return MicroGame(make_game_spec(test::paper_config(), spec, 3, threads));
}

// Every file of a run directory, generations.csv's seconds column and the
// checkpoint's seconds left out.
std::map<std::string, std::string> run_files_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "checkpoint.json") continue;
    std::string text = read_file(e.path().string());
    if (e.path().filename() == "generations.csv" && rel != "generations.csv") {
      std::string kept;
      std::size_t start = 0;
      while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end - start);
        kept += line.substr(0, line.rfind(',')) + "\n";
        start = end + 1;
      }
      text = kept;
    }
    files[rel] = text;
  }
  return files;
}

TEST(CoevolutionRun, ThreadCountNeverChangesAResult) {
  const std::string one = temp_dir("one"), two = temp_dir("two");
  MicroGame g1 = quick_game(1), g2 = quick_game(2);
  EXPECT_EQ(run_coevolution(g1, run_settings(one, 3, false)), RunResult::kFinished);
  EXPECT_EQ(run_coevolution(g2, run_settings(two, 3, false)), RunResult::kFinished);
  const auto a = run_files_of(one), b = run_files_of(two);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a.count("player/population/gen-002.csv"));
  EXPECT_TRUE(a.count("opponent/front.csv"));
  EXPECT_TRUE(a.count("games/gen-002.csv"));
  EXPECT_TRUE(a.count("hall_of_fame.csv"));
  EXPECT_TRUE(a.count("champions.csv"));
  EXPECT_TRUE(a.count("opponents.csv"));
  for (const auto& [name, text] : a) EXPECT_EQ(text, b.at(name)) << name;
  fs::remove_all(one), fs::remove_all(two);
}

TEST(CoevolutionRun, ResumesBitIdenticallyAfterAKill) {
  const std::string straight = temp_dir("straight"), killed = temp_dir("killed");
  MicroGame game = quick_game(2);
  run_coevolution(game, run_settings(straight, 4, false));
  run_coevolution(game, run_settings(killed, 2, false));
  // Killed after generation 2's data files, before its checkpoint: the
  // resumed run redoes generation 2 and writes the same bytes.
  const std::string checkpoint = read_file(killed + "/checkpoint.json");
  run_coevolution(game, run_settings(killed, 3, true));
  write_file_atomically(killed + "/checkpoint.json", checkpoint);
  MicroGame fresh = quick_game(1);  // a new process: nothing remembered
  run_coevolution(fresh, run_settings(killed, 4, true));
  const auto a = run_files_of(straight), b = run_files_of(killed);
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) EXPECT_EQ(text, b.at(name)) << name;
  const StoredCoevolution s = read_stored_coevolution(killed, fresh);
  EXPECT_EQ(s.generation, 3);
  EXPECT_EQ(s.champions[1].size(), 4u);
  fs::remove_all(straight), fs::remove_all(killed);
}

TEST(MicroGame, ScenariosMustShareEachSidesComposition) {
  CoevolutionSpec spec = quick_spec();
  const SimConfig& sim = test::paper_config();
  const MicroGame game(make_game_spec(sim, spec, 1, 1));
  EXPECT_EQ(game.genome_bits(0), 226);
  EXPECT_EQ(game.genome_bits(1), 226);
  // Both sides' objectives from one skirmish, each from its own view.
  MicroGame g = quick_game(1);
  Genome a(226, 0), b(226, 1);
  for (int k = 0; k < 226; k += 3) a[k] = 1;
  std::vector<GameResult> out(1);
  const GamePairing p{{&a, &b}, 0};
  g.play(std::span<const GamePairing>(&p, 1), 0, out);
  SkirmishModel model = g.spec().model;
  model.controllers[0] = decode_side(a, g.spec().composition[0], {});
  model.controllers[1] = decode_side(b, g.spec().composition[1], {});
  const Outcome o = run_skirmish(model, g.spec().scenarios[0], g.placement_seed(0, 0));
  EXPECT_EQ(out[0].objectives[0],
            (std::vector<double>{objectives_of(o, 0).damage_done, objectives_of(o, 0).survival}));
  EXPECT_EQ(out[0].objectives[1],
            (std::vector<double>{objectives_of(o, 1).damage_done, objectives_of(o, 1).survival}));
  // A mixed scenario after a one-type one: refused, naming the file and it.
  spec.scenarios = {"clump-vs-clump", "mixed-clumps"};
  try {
    make_game_spec(sim, spec, 1, 1);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coevolution-quick.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("'mixed-clumps'"), std::string::npos) << what;
  }
}

// Mixed sides: a 226-bit block per unit type of the side's composition.
TEST(MicroGame, MixedSidesPlayOneBlockPerType) {
  CoevolutionSpec spec = quick_spec();
  spec.scenarios = {"mixed-clumps", "mixed-clump-in-cloud"};
  spec.tick_limit = 50;
  MicroGame game(make_game_spec(test::paper_config(), spec, 1, 1));
  EXPECT_EQ(game.genome_bits(0), 2 * 226);
  EXPECT_EQ(game.genome_bits(1), 2 * 226);
  Genome a(452, 0), b(452, 1);
  for (int k = 0; k < 452; k += 5) a[k] = 1;
  std::vector<GameResult> out(2);
  const std::vector<GamePairing> p = {{{&a, &b}, 0}, {{&b, &a}, 1}};
  game.play(p, 0, out);
  for (const auto& r : out)
    for (const auto& side : r.objectives) {
      ASSERT_EQ(side.size(), 2u);
      EXPECT_GE(side[1], 0.0);
      EXPECT_LE(side[1], 1.0);
    }
}

}  // namespace
}  // namespace micro3d
