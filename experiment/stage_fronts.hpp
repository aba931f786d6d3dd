#pragma once
// The unions of the vulture runs' first and last generations' fronts, U0 and
// U_last, and their non-dominated sets, P0 and P_last: DIR/fronts/U0.csv,
// Ulast.csv, P0.csv and Plast.csv, in the run files' CSV format.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/stage.hpp"
#include "nsga2/individual.hpp"

namespace micro3d {

struct Unions {
  std::vector<Individual> u0, ulast, p0, plast;
  std::vector<int> ulast_seed;  // the run (1, 2, ...) of each member of ulast
};

// Read from the runs' population files (rank 0 of generations 0 and `last`).
Unions read_unions(const std::vector<std::filesystem::path>& runs, int last);

// The seed of the run P_last's member `m` came from: nondominated_set keeps
// the first member of U_last with each objective vector.
int seed_of(const Unions& u, const Individual& m);

// A front or population file of (damage done, survival).
std::vector<Individual> read_front(const std::filesystem::path& csv);

Stage fronts_stage(const std::filesystem::path& out, const std::vector<std::filesystem::path>& runs,
                   int last);

}  // namespace micro3d
