// micro3d.evaluate: `micro3d evaluate` (app/evaluate_command.cpp) from
// Python. The same steps in the same order through the same functions
// (evaluation_scenario_count, load_experiment, check_genome_lengths,
// replace_fixed_controller, evaluation_problem_spec, make_micro_problem), so
// a row is the CSV row of the command for the same chromosome, bit for bit,
// for any thread count.
#include <span>

#include "base/input_error.hpp"
#include "micro/evaluation_backend.hpp"
#include "micro/evaluation_batches.hpp"
#include "micro/experiment_setup.hpp"
#include "nsga2/parallel.hpp"
#include "python/py_common.hpp"

namespace micro3d::python {
namespace {

// The `random=` count, as `micro3d evaluate --random` takes it.
int random_count(const py::handle& random) {
  const long long n = random.cast<long long>();
  if (n < 1 || n > 10000000)
    throw InputError("random: " + std::to_string(n) + " is not a count from 1 to 10000000");
  return static_cast<int>(n);
}

ExperimentSpec experiment_of(const SimConfig& sim, const py::handle& experiment) {
  const std::string path = optional_path(experiment, "experiment");
  return load_experiment(path.empty() ? sim.dir + "/experiments/paper-vultures.yaml" : path);
}

// micro3d.random_chromosomes: `micro3d evaluate --random N --seed S`'s
// chromosomes (random_genomes, the stream of run seed S's generation 0).
py::array_t<std::uint8_t> random_chromosomes(const py::handle& count, std::uint64_t seed,
                                             const py::handle& experiment,
                                             const py::handle& config) {
  const int n = random_count(count);
  const std::shared_ptr<const SimConfig> sim = config_of(config);
  const int bits = experiment_genome_bits(*sim, experiment_of(*sim, experiment));
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(n) * bits);
  for (const Genome& g : random_genomes(n, bits, seed)) out.insert(out.end(), g.begin(), g.end());
  return to_numpy(std::move(out), {n, bits});
}

py::array_t<double> evaluate(const py::handle& chromosomes, const py::handle& random,
                             const std::string& scenarios, std::uint64_t seed,
                             const py::handle& opponent, const std::string& opponent_member,
                             const py::handle& experiment, const py::handle& threads,
                             const py::handle& config) {
  if (chromosomes.is_none() == random.is_none())
    throw InputError("give one of chromosomes or random=N");
  const std::string opponent_path = optional_path(opponent, "opponent");
  if (!opponent_member.empty() && opponent_path.empty())
    throw InputError("--opponent-member needs --opponent (a front file or run directory)");
  const int random_scenarios = evaluation_scenario_count(scenarios);
  const std::shared_ptr<const SimConfig> sim = config_of(config);
  ExperimentSpec e = experiment_of(*sim, experiment);
  const int bits = experiment_genome_bits(*sim, e);
  std::vector<Genome> genomes;
  if (random.is_none()) {
    genomes = genomes_of(chromosomes);
    check_genome_lengths(genomes, bits, "chromosomes");
  } else {
    genomes = random_genomes(random_count(random), bits, seed);
  }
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

  // In batches (micro/evaluation_batches.hpp, which never change a result):
  // between two, Python may deliver a Ctrl-C.
  std::vector<double> values(2 * genomes.size());
  evaluate_in_batches(
      *problem, genomes, values,
      [&](std::span<const Genome> g, std::span<double> out) {
        py::gil_scoped_release free_python;
        problem->evaluate(g, 0, out);
      },
      [](std::size_t) {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      });
  return to_numpy(std::move(values), {static_cast<py::ssize_t>(genomes.size()), 2});
}

}  // namespace

void add_evaluate(py::module_& m) {
  m.def("evaluate", &evaluate, py::arg("chromosomes") = py::none(), py::kw_only(),
        py::arg("random") = py::none(), py::arg("scenarios") = "training", py::arg("seed") = 1,
        py::arg("opponent") = py::none(), py::arg("opponent_member") = "",
        py::arg("experiment") = py::none(), py::arg("threads") = py::none(),
        py::arg("config") = py::none(),
        R"(Score chromosomes as `micro3d evaluate --chromosomes FILE --csv` does.

chromosomes: a [n, bits] uint8 (or bool, or integer) array of 0/1, or a list
  of 0/1 strings; bits is 226 per unit type of the evolving side.
random: instead of chromosomes, N random ones from seed, as --random N
  (micro3d.random_chromosomes(N, seed=seed) gives them).
scenarios: "training" (the experiment's scenarios and placements) or
  "random:N" (N placements of the 'random' scenario from seed).
seed: random chromosomes, random placements (and the training ones when the
  experiment does not share them), as --seed.
opponent: a parameter file for the side the chromosomes do not play (as
  --opponent), or with opponent_member a front file or run directory.
experiment: an experiment file (default: the configuration's
  experiments/paper-vultures.yaml).
threads: evaluation threads (default: every core); never changes a result.
config: a Config or a configs/ directory (default: the command line's).

Returns a [n, 2] float64 array of (damage done, survival). The GIL is
released while skirmishes run; Ctrl-C stops between batches. Bad input
raises micro3d.InputError (a ValueError) with the command line's message.)");
  m.def("random_chromosomes", &random_chromosomes, py::arg("count"), py::kw_only(),
        py::arg("seed") = 1, py::arg("experiment") = py::none(), py::arg("config") = py::none(),
        R"(The chromosomes of `micro3d evaluate --random COUNT --seed SEED`.

A [count, bits] uint8 array of 0/1 (bits: 226 per unit type of the
experiment's evolving side): the top bits of successive draws of
xoshiro256** seeded with derive_seed(seed, 1), so the first P are the
initial population of run seed `seed`. experiment and config as evaluate's.)");
}

}  // namespace micro3d::python
