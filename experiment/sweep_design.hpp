#pragma once
// A sweep's design file (docs/SWEEP.md, configs/sweeps/): factors, each a set
// of named levels and each level a set of configuration edits (file, key
// path, value), and a design that says which combinations of levels are the
// cells: the full factorial, a two-level fractional factorial built from
// base factors and named generators, of a stated minimum resolution, or one
// factor at a time (the base configuration and each other level alone).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "base/enum_names.hpp"

namespace micro3d {

// One edit of a configuration file: the node at `path` (mapping keys and
// sequence indices) of `file` (relative to the configuration directory)
// becomes `value`.
struct ConfigEdit {
  std::string file;
  std::vector<std::string> path;
  YAML::Node value;
  std::string where;  // "DESIGN:LINE:COL" of the edit, for messages
};

struct FactorLevel {
  std::string name;
  std::vector<ConfigEdit> edits;
};

struct SweepFactor {
  std::string name, description;
  std::vector<FactorLevel> levels;  // two-level designs: the first is -1, the second +1
};

// kOneAtATime: cell 1 has every factor at its first level (the base
// configuration); then one cell per other level of each factor, in factor
// and level order, with every other factor at its first level. It says what
// each reading does beside the base alone (no interaction, no averaging
// over other readings), in 1 + sum (levels - 1) cells. kGiven: the cells
// named on the command line (`sweep --levels`), e.g. the combination a
// screen's main effects predict best, to confirm it (never a design file's
// own kind).
enum class DesignKind { kFull, kFractional, kOneAtATime, kGiven };
inline constexpr EnumNames<DesignKind, 4> kDesignKindNames{
    {{DesignKind::kFull, "full"},
     {DesignKind::kFractional, "fractional"},
     {DesignKind::kOneAtATime, "one-at-a-time"},
     {DesignKind::kGiven, "given"}}};

// What each cell runs. `paper`: the whole `experiment paper` at the scale,
// scored on the eight claims. `random-chromosomes`: only the scale's random
// chromosomes, on the training and the random scenarios (its statistics
// stage's first half), scored on the two claims they decide (C4, C5): a
// screen of the readings in seconds a cell, since neither evolves anything.
enum class SweepPipeline { kPaper, kRandomChromosomes };
inline constexpr EnumNames<SweepPipeline, 2> kSweepPipelineNames{
    {{SweepPipeline::kPaper, "paper"}, {SweepPipeline::kRandomChromosomes, "random-chromosomes"}}};

struct SweepDesign {
  std::string file, text;  // where it was read from, and its bytes (the sweep's identity)
  std::string description;
  SweepPipeline pipeline = SweepPipeline::kPaper;  // `experiment:` in the file
  std::string scale;                               // a scale of the cells' experiments/paper.yaml
  std::vector<SweepFactor> factors;
  DesignKind kind = DesignKind::kFull;
  DesignKind declared = DesignKind::kFull;  // the file's own kind (kind: another --plan's)
  // Fractional: the base factors (a full factorial in them gives the cells)
  // and, for every other factor, the product of base factors it follows.
  std::vector<int> base;  // factor indices
  std::vector<std::vector<int>>
      generators;      // per factor: base factor indices; empty for a base factor
  int resolution = 0;  // fractional: the design's resolution (computed)
  // The cells: level index of every factor, in run order.
  std::vector<std::vector<int>> cells;
};

// Reads and checks a design file: unknown keys, unknown factors in the
// design, duplicate names, a fractional design below its stated resolution
// or whose generators repeat a column: InputError "FILE:LINE:COL: ...".
SweepDesign load_sweep_design(const std::string& path);
SweepDesign parse_sweep_design(const std::string& name, const std::string& text);

// The resolution of a two-level fractional design: the length of the
// shortest word of its defining relation (generators as products of base
// factors); 0 when two factors share a column or a factor is constant.
int design_resolution(int factor_count, const std::vector<int>& base,
                      const std::vector<std::vector<int>>& generators);

// Makes the design's cells those of `kind`, which needs no parameters (full
// or one-at-a-time): `sweep --plan` runs a design file's factors in another
// plan than its own. InputError for a full factorial of more than 4096 cells
// or for kFractional (its generators live in the file).
void replan_sweep_design(SweepDesign& design, DesignKind kind);

// Makes the design's cells the given ones (kGiven), each written as
// "factor=level,factor=level" with every factor not named at its first
// level, or "base" for every factor at its first level. InputError for an
// unknown factor or level, a factor named twice in one cell, or two equal
// cells.
void plan_given_cells(SweepDesign& design, const std::vector<std::string>& cells);

// "factor=level, factor=level" of the factors off their first level, or
// "" when none is: how a cell's levels are shown and given to --levels.
std::string levels_of(const SweepDesign& design, const std::vector<int>& cell,
                      const char* separator = ", ");

// The factor a one-at-a-time cell changes (-1 for the base cell).
int changed_factor(const SweepDesign& design, int cell);

// -1 or +1 of factor `f` in `cell` (two-level factors).
int coded_level(const SweepDesign& design, int cell, int f);

// "cell-07": a cell's directory name.
std::string cell_name(int cell);

}  // namespace micro3d
