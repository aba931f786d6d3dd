#pragma once
// Fronts read back from an evolution run directory as figures need them,
// (damage done, survival) points, through the run directory's own reader
// (rundir/run_directory.hpp): DIR/population/gen-NNN.csv, with the columns
// id,rank,crowding,damage_done,survival,chromosome.
//
// Errors (no such directory, no generation files, a malformed file) throw
// micro3d::InputError, a std::runtime_error; a malformed file's message is
// "FILE:LINE: what is wrong".
#include <string>
#include <utility>
#include <vector>

namespace micro3d::report {

using Point = std::pair<double, double>;  // (damage done, survival)

// The generations of DIR/population/gen-NNN.csv files present, ascending.
std::vector<int> generations(const std::string& run_dir);
// The highest of them.
int last_generation(const std::string& run_dir);

// The rank-0 members' objectives in that generation's file, sorted by damage
// done (then by survival, descending); members with equal objectives all appear.
std::vector<Point> front_of_generation(const std::string& run_dir, int generation);

// The points no other point dominates, both objectives maximised; equal
// points appear once and points with a NaN are dropped. Sorted by the first
// objective. The run directory's non-dominated set (nondominated_set).
std::vector<Point> nondominated(const std::vector<Point>& points);

// The (damage done, survival) of every row of a population CSV whose rank is
// `rank`, or of every row when rank < 0, in file order.
std::vector<Point> read_objectives(const std::string& csv_path, int rank = -1);

}  // namespace micro3d::report
