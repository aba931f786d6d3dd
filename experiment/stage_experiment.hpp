#pragma once
// The experiment files the opponent chain generates (DIR/experiments/
// zealots.yaml, and with the paper chain vultures.yaml): one side evolving
// against a chosen front member's chromosome, with everything else (the
// scenarios, placements, tick limit, GA settings) of the scale's experiment.
#include <filesystem>
#include <string>

#include "loaders/experiment_spec.hpp"
#include "nsga2/individual.hpp"

namespace micro3d {

// The file's text, in the configs/experiments/*.yaml format, written with
// yaml-cpp's emitter; `label` names the opponent in videos. Throws
// InputError unless `opponent` is a chromosome (kChromosomeBits bits).
std::string stage_experiment_yaml(const ExperimentSpec& base, const std::string& name,
                                  const std::string& description, int evolving_side,
                                  const Individual& opponent, const std::string& label);

// "member 57 of zealots-seed-01": a chosen opponent from `front` (a run's
// front.csv), as videos name it.
std::string member_label(const Individual& m, const std::filesystem::path& front);

// "member 57 of runs/zealots-seed-01/front.csv (its damage done 0.512,
// survival 0.833)": a chosen opponent, as the experiment files and the
// report name it.
std::string member_text(const Individual& m, const std::string& front);

}  // namespace micro3d
