#include "micro/evaluation_backend.hpp"

namespace micro3d {
namespace {

// Threads of this machine, as MicroProblem and MicroGame evaluate.
class LocalBackend : public EvaluationBackend {
 public:
  std::unique_ptr<MicroProblem> micro_problem(const SimConfig&, MicroProblemSpec spec) override {
    return std::make_unique<MicroProblem>(std::move(spec));
  }
  std::unique_ptr<MicroGame> micro_game(const SimConfig&, MicroGameSpec spec) override {
    return std::make_unique<MicroGame>(std::move(spec));
  }
  int parallelism(int spec_threads) const override { return spec_threads; }
};

LocalBackend local_backend;
EvaluationBackend* installed = &local_backend;

}  // namespace

std::unique_ptr<MicroProblem> make_micro_problem(const SimConfig& sim, MicroProblemSpec spec) {
  return installed->micro_problem(sim, std::move(spec));
}

std::unique_ptr<MicroGame> make_micro_game(const SimConfig& sim, MicroGameSpec spec) {
  return installed->micro_game(sim, std::move(spec));
}

int evaluation_parallelism(int spec_threads) {
  return installed->parallelism(spec_threads);
}

void set_evaluation_backend(EvaluationBackend* backend) {
  installed = backend ? backend : &local_backend;
}

}  // namespace micro3d
