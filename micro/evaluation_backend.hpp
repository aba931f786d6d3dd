#pragma once
// Where a process plays the skirmishes that score genomes, in the spirit of
// pagmo2's batch fitness evaluator (bfe.hpp): the algorithm only calls
// Problem::evaluate and TwoPlayerGame::play, and never learns whether they
// ran on this machine's threads or on a cluster. A back-end makes the micro
// problems and games; the local one (the default) makes the plain
// MicroProblem and MicroGame, and the MPI master (cluster/mpi_master.hpp),
// installed by main under mpirun, makes ones that hand their skirmishes to
// worker ranks. Either way a genome's objectives are the same bits: they
// depend only on the genome, the generation and the spec.
//
// One back-end per process, because a process is one MPI rank: commands and
// experiment stages ask make_micro_problem / make_micro_game instead of
// constructing the classes, and stay unaware of MPI.
#include <memory>
#include <stdexcept>

#include "loaders/sim_config.hpp"
#include "micro/micro_game.hpp"
#include "micro/micro_problem.hpp"

namespace micro3d {

class EvaluationBackend {
 public:
  virtual ~EvaluationBackend() = default;
  // `sim` holds the configuration texts `spec` was made from
  // (make_problem_spec, make_game_spec): a remote back-end sends those.
  virtual std::unique_ptr<MicroProblem> micro_problem(const SimConfig& sim,
                                                      MicroProblemSpec spec) = 0;
  virtual std::unique_ptr<MicroGame> micro_game(const SimConfig& sim, MicroGameSpec spec) = 0;
  // How many skirmishes it plays at once, given a spec's thread count.
  virtual int parallelism(int spec_threads) const = 0;
};

// The problems and games of this process's back-end.
std::unique_ptr<MicroProblem> make_micro_problem(const SimConfig& sim, MicroProblemSpec spec);
std::unique_ptr<MicroGame> make_micro_game(const SimConfig& sim, MicroGameSpec spec);
// Skirmishes played at once (the spec's threads here, every worker's
// threads on a cluster): callers that cut work into batches (for progress)
// make them this many times larger.
int evaluation_parallelism(int spec_threads);

// Installs `backend` (not owned; nullptr: the local one again). Called by
// main before any command runs.
void set_evaluation_backend(EvaluationBackend* backend);

}  // namespace micro3d
