#pragma once
// Checks of an experiment directory's files that more than one experiment
// test makes (tests/experiment_stages_test.cpp, tests/experiment_cli_test.cpp).
#include <filesystem>
#include <string>
#include <vector>

#include "nsga2/individual.hpp"
#include "tests/test_files.hpp"

namespace micro3d::test {

// A front or population file of (damage done, survival).
std::vector<Individual> front_file(const std::filesystem::path& p);

std::string bits_of(const Individual& m);

// The member of a front file with the most damage done (ties: survival, then
// the lowest id), as experiment files name it.
Individual most_damage(const std::filesystem::path& front);

// How many members `micro3d record`'s default (extremes and knee) takes from
// a front: one per distinct extreme, and the knee when the front has three
// distinct points or more (docs/EVOLUTION.md, "Recording a run's members").
std::size_t recorded_members(const std::vector<Individual>& front, bool knee);

// The runs share their placements and the replays hold the opponent each
// group was evolved against, so each replayed member scores, as the mean
// over the training scenarios, exactly what it scored in its run (read from
// the replays the groups' indexes list).
void expect_replays_score_their_members(const std::filesystem::path& experiment);

// `micro3d evaluate` recomputes the statistics the experiment wrote, with the
// commands docs/EXPERIMENT.md gives (the quick scale's statistics_seed 2026,
// 40 random chromosomes, 6 random scenarios), against `experiment_file`'s
// opponent.
void expect_evaluate_reproduces_statistics(const std::filesystem::path& experiment,
                                           const std::string& experiment_file);

}  // namespace micro3d::test
