#pragma once
// The paper's figures, drawn from the files of runs and of an experiment
// directory (`micro3d experiment paper`, docs/EXPERIMENT.md): the same
// figures whether the experiment draws them or `micro3d plot` does later.
//
// Errors (a missing or malformed file) throw micro3d::InputError naming it.
#include <string>

#include "base/enum_names.hpp"
#include "report/figure.hpp"
#include "report/objective_stats.hpp"

namespace micro3d::report {

// One run's first front every `every` generations, and the last: the paper's
// "Pareto front evolution" figures.
Figure front_evolution_figure(const std::string& run_dir, int every, const std::string& title);

// The figures of an experiment directory: unions (U0 and U_last as points,
// P0 and P_last as lines), random-chromosomes (the random chromosomes' means
// on the training and random scenarios, bars of half a standard deviation)
// and random-scenarios (R0 and R_last, the same way). Their names are those
// of `micro3d plot --kind` and of the experiment's figure files.
enum class ExperimentFigure { kUnions, kRandomChromosomes, kRandomScenarios };
inline constexpr EnumNames<ExperimentFigure, 3> kExperimentFigureNames{
    {{ExperimentFigure::kUnions, "unions"},
     {ExperimentFigure::kRandomChromosomes, "random-chromosomes"},
     {ExperimentFigure::kRandomScenarios, "random-scenarios"}}};

Figure experiment_figure(ExperimentFigure figure, const std::string& experiment_dir);

}  // namespace micro3d::report
