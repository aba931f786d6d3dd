#pragma once
// The files of an evolution run directory (docs/EVOLUTION.md): each written
// whole under a temporary name and renamed, so a reader never sees half a
// file and a killed run leaves its last complete state.
#include <cstdint>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/text_formats.hpp"
#include "nsga2/nsga2.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {

std::string read_file(const std::string& path);  // throws InputError if unreadable
// write_file_atomically (base/atomic_file.hpp) unless `path` already holds exactly `content` (its
// modification time then stays as it was: resumed stages leave files alone).
void write_file_if_changed(const std::string& path, const std::string& content);

struct GenerationRecord {
  int generation = 0;
  std::uint64_t evaluations = 0;  // genomes scored so far (cache hits included)
  double hypervolume = 0;
  std::vector<double> best;  // best value of each objective in the population
  int front_size = 0;
  double seconds = 0;  // wall time since the run began, across resumes
};

GenerationRecord summarise(const Nsga2& ga, const std::vector<double>& reference, double seconds);

// The population CSV and gen-NNN.csv names: rundir/run_directory.hpp.
std::string generations_csv(const std::vector<GenerationRecord>& records,
                            const std::vector<std::string>& objective_names);

struct Checkpoint {
  Nsga2::Snapshot snapshot;
  std::vector<GenerationRecord> history;
};

std::string checkpoint_json(const Checkpoint& checkpoint);
// Throws InputError naming the file for anything malformed.
Checkpoint read_checkpoint(const std::string& path, int genome_bits, int objective_count);
// The same from the checkpoint's text, `path` naming it in messages.
Checkpoint parse_checkpoint(const std::string& text, const std::string& path, int genome_bits,
                            int objective_count);

}  // namespace micro3d
