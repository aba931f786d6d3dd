#pragma once
// The one reader and writer of what an evolution run directory holds for
// other programs (docs/EVOLUTION.md, "The run directory"): the population
// CSV of population/gen-NNN.csv and front.csv, the gen-NNN.csv names, and
// the non-dominated set of a union of fronts. The standard library and base
// only, so that report/ (which links neither evolve nor sim) reads runs with
// the code that writes them.
//
// Errors are InputError naming the file, and for a malformed CSV the line:
// "FILE:LINE: what is wrong".
#include <map>
#include <string>
#include <vector>

#include "nsga2/individual.hpp"

namespace micro3d {

// A genome as its 0/1 text (population files, checkpoints), and back;
// false for any other character.
std::string genome_to_bits(const Genome& g);
bool bits_to_genome(const std::string& s, Genome& g);

// "population/gen-007.csv": the file of generation `generation`, relative to
// the run directory.
std::string generation_file_name(int generation);
// The generation a population/ file name ("gen-NNN.csv", NNN one to nine
// digits) stands for; false for any other name (temporaries, notes).
bool generation_of_file_name(const std::string& name, int& generation);
// Every RUN/population/gen-NNN.csv present, by generation. Throws when the
// run directory, its population/ folder or any generation file is missing.
std::map<int, std::string> generation_files(const std::string& run_dir);

// `id,rank,crowding,<objective names>,chromosome`, one row per individual,
// every number in its shortest form that reads back to the same double.
std::string population_csv(const std::vector<Individual>& individuals,
                           const std::vector<std::string>& objective_names);

// A file written by population_csv with these objective names. Objectives
// must be finite (a run's objectives always are; "inf" or "nan" there is
// damage); a crowding distance may be "inf" (the boundary members of a
// front), never NaN or negative. Blank lines and a '\r' before each line end
// are accepted.
std::vector<Individual> read_population_csv(const std::string& path,
                                            const std::vector<std::string>& objective_names);

// The members of `all` no other member dominates (objectives maximised),
// each objective vector once (its first member), sorted by the first
// objective ascending, then by the others descending. A member with a NaN
// objective compares with nothing and is left out.
std::vector<Individual> nondominated_set(const std::vector<Individual>& all);

}  // namespace micro3d
