// micro3d.evaluate: `micro3d evaluate` (app/evaluate_command.cpp) from
// Python. The same steps in the same order through the same functions
// (evaluation_scenario_count, load_experiment, check_genome_lengths,
// replace_fixed_controller, evaluation_problem_spec, make_micro_problem), so
// a row is the CSV row of the command for the same chromosome, bit for bit,
// for any thread count.
#include <algorithm>
#include <span>

#include "base/input_error.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/experiment_setup.hpp"
#include "nsga2/parallel.hpp"
#include "python/py_common.hpp"

namespace micro3d::python {
namespace {

py::array_t<double> evaluate(const py::handle& chromosomes, const std::string& scenarios,
                             std::uint64_t seed, const py::handle& opponent,
                             const std::string& opponent_member, const py::handle& experiment,
                             const py::handle& threads, const py::handle& config) {
  const std::string opponent_path = optional_path(opponent, "opponent");
  if (!opponent_member.empty() && opponent_path.empty())
    throw InputError("--opponent-member needs --opponent (a front file or run directory)");
  const int random_scenarios = evaluation_scenario_count(scenarios);
  const std::shared_ptr<const SimConfig> sim = config_of(config);
  const std::string experiment_path = optional_path(experiment, "experiment");
  ExperimentSpec e = load_experiment(
      experiment_path.empty() ? sim->dir + "/experiments/paper-vultures.yaml" : experiment_path);
  const std::vector<Genome> genomes = genomes_of(chromosomes);
  check_genome_lengths(genomes, experiment_genome_bits(*sim, e), "chromosomes");
  replace_fixed_controller(e, opponent_path, opponent_member);
  int thread_count = default_thread_count();
  if (!threads.is_none()) {
    thread_count = threads.cast<int>();
    if (thread_count < 1 || thread_count > 4096)
      throw InputError("threads: " + std::to_string(thread_count) +
                       " is not a thread count from 1 to 4096");
  }
  const std::unique_ptr<MicroProblem> problem = make_micro_problem(
      *sim, evaluation_problem_spec(*sim, e, random_scenarios, seed, thread_count));

  // In batches, as the command does for its progress line: between two,
  // Python may deliver a Ctrl-C. Each skirmish depends on its genome and
  // placement alone, so batches never change a result.
  std::vector<double> values(2 * genomes.size());
  const std::size_t batch = std::max<std::size_t>(
      1, 64 * evaluation_parallelism(thread_count) / problem->spec().scenarios.size());
  for (std::size_t first = 0; first < genomes.size(); first += batch) {
    const std::size_t count = std::min(batch, genomes.size() - first);
    {
      py::gil_scoped_release free_python;
      problem->evaluate(std::span<const Genome>(genomes).subspan(first, count), 0,
                        std::span<double>(values).subspan(2 * first, 2 * count));
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return to_numpy(std::move(values), {static_cast<py::ssize_t>(genomes.size()), 2});
}

}  // namespace

void add_evaluate(py::module_& m) {
  m.def("evaluate", &evaluate, py::arg("chromosomes"), py::kw_only(),
        py::arg("scenarios") = "training", py::arg("seed") = 1, py::arg("opponent") = py::none(),
        py::arg("opponent_member") = "", py::arg("experiment") = py::none(),
        py::arg("threads") = py::none(), py::arg("config") = py::none(),
        R"(Score chromosomes as `micro3d evaluate --chromosomes FILE --csv` does.

chromosomes: a [n, bits] uint8 (or bool, or integer) array of 0/1, or a list
  of 0/1 strings; bits is 226 per unit type of the evolving side.
scenarios: "training" (the experiment's scenarios and placements) or
  "random:N" (N placements of the 'random' scenario from seed).
seed: placements (and the training ones when the experiment does not share
  them), as --seed.
opponent: a parameter file for the side the chromosomes do not play (as
  --opponent), or with opponent_member a front file or run directory.
experiment: an experiment file (default: the configuration's
  experiments/paper-vultures.yaml).
threads: evaluation threads (default: every core); never changes a result.
config: a Config or a configs/ directory (default: the command line's).

Returns a [n, 2] float64 array of (damage done, survival). The GIL is
released while skirmishes run; Ctrl-C stops between batches. Bad input
raises micro3d.InputError (a ValueError) with the command line's message.)");
}

}  // namespace micro3d::python
