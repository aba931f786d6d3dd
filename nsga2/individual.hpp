#pragma once
// A member of a population: what NSGA-II keeps of a genome and what the run
// files store of it. The standard library only, so that readers of run
// directories (report/) need nothing of the engine.
#include <cstdint>
#include <vector>

#include "nsga2/problem.hpp"

namespace micro3d {

template <class G>
struct BasicIndividual {
  std::uint64_t id = 0;  // unique within a run, in order of creation
  G genome;
  std::vector<double> objectives;
  int rank = 0;         // front index in the population, 0 = non-dominated
  double crowding = 0;  // crowding distance within its front
};
using Individual = BasicIndividual<Genome>;
using RealIndividual = BasicIndividual<RealVector>;

}  // namespace micro3d
