#pragma once
// The scores of a long evaluation kept on disk while it runs, so that a
// killed experiment resumes it where it stopped instead of from its start
// (the statistics stage scores 3750 chromosomes on 103 scenarios; under
// slow readings that is hours). Genomes are scored in order, batch by batch
// (micro/evaluation_batches.hpp), and each genome's scores depend on it and
// its scenarios alone, so a resumed evaluation gives every bit of one that
// ran through.
//
// The file holds the first k genomes' scores behind a fingerprint of what
// was being scored (the genomes, the scenarios, the opponent's experiment
// file): a file made for other inputs is set aside, never mixed in. It is
// written atomically (base/atomic_file.hpp), so it is whole or absent:
//
//   micro3d scores
//   fingerprint,<16 hex digits>
//   genomes,<N>
//   index,damage_done,survival
//   0,<exact decimal>,<exact decimal>
//   ...
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

namespace micro3d {

class ScoreCheckpoint {
 public:
  // Scores of `genomes` genomes in `file` under `fingerprint`, written at
  // most every `interval_seconds` (and always when the last genome is in).
  ScoreCheckpoint(std::filesystem::path file, std::uint64_t fingerprint, std::size_t genomes,
                  double interval_seconds = 30);

  // The scores kept for the first genomes, into out (two values a genome):
  // how many. 0 when there is no file; 0 too for a file with another
  // fingerprint or genome count, which `note` is told of. A file that is not
  // this format throws InputError naming its line.
  std::size_t restore(std::span<double> out, const std::function<void(const std::string&)>& note);

  // The first `done` genomes' scores (out as restore fills it).
  void save(std::size_t done, std::span<const double> out);

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::uint64_t fingerprint_;
  std::size_t genomes_;
  double interval_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace micro3d
