#pragma once
// The evaluation back-end of rank 0 in an MPI job (evolve/
// evaluation_backend.hpp): its problems and games are the plain MicroProblem
// and MicroGame, whose evaluate and play hand their skirmishes to the
// workers through a Dispatcher instead of playing them here. A problem's
// task is one (genome, scenario) skirmish, and its objectives are averaged
// here by MicroProblem::mean_objectives, in the same order as a local
// evaluation: the same bits. A game's task is one pairing. Each problem
// sends its recipe once, when made, and is forgotten by the workers when
// destroyed.
//
// Tasks are handed out longest first, by the mean wall time each scenario
// took on the workers so far (a guess; any order gives the same results),
// so that the batch does not end waiting for a long skirmish started last.
#include <memory>

#include "cluster/dispatcher.hpp"
#include "micro/evaluation_backend.hpp"

namespace micro3d::cluster {

class ClusterBackend : public EvaluationBackend {
 public:
  explicit ClusterBackend(Dispatcher& dispatcher) : dispatcher_(dispatcher) {}
  std::unique_ptr<MicroProblem> micro_problem(const SimConfig& sim, MicroProblemSpec spec) override;
  std::unique_ptr<MicroGame> micro_game(const SimConfig& sim, MicroGameSpec spec) override;
  int parallelism(int) const override { return dispatcher_.total_threads(); }

  // The last batch's measures, and the dispatcher itself
  // (benchmarks/cluster_benchmark.cpp).
  const BatchStats& last_batch() const { return last_; }
  Dispatcher& dispatcher() { return dispatcher_; }

 private:
  friend class RemoteProblem;
  friend class RemoteGame;
  Dispatcher& dispatcher_;
  BatchStats last_;
};

}  // namespace micro3d::cluster
