#pragma once
// Effects of a two-level factorial or fractional factorial experiment: for
// each factor (main effect) and each pair of factors (two-factor
// interaction), the mean response where the term's coded column is +1 minus
// the mean where it is -1. Terms whose columns coincide over the runs made
// (aliases, in a fractional design) are one estimate, reported once with
// the terms they stand for. Knows nothing of what the factors are.
#include <string>
#include <vector>

namespace micro3d::report {

struct EffectRow {
  std::string term;  // "speed", or "speed:turn"
  bool interaction = false;
  std::vector<std::string> aliases;  // the other terms with the same column ("-a:b" if negated)
  std::vector<double> effects;       // one per response
};

// `coded[r][f]` is -1 or +1 for run r and factor f; `responses[r][k]` the
// k-th response of run r. Main effects first (factor order), then one row
// per distinct interaction column (pair order); a pair whose column equals
// a main effect's is listed among that row's aliases. A term whose column is
// constant over the runs (a factor held at one level, or a pair whose
// product is fixed in this fraction) estimates nothing and has no row.
std::vector<EffectRow> factorial_effects(const std::vector<std::string>& factors,
                                         const std::vector<std::vector<int>>& coded,
                                         const std::vector<std::vector<double>>& responses);

// Whether the runs (`coded[r][f]` = -1 or +1, distinct rows) are a regular
// two-level fraction: a coset of a subgroup of the 2^k level combinations,
// that is a full factorial or a fractional factorial with its defining
// relation, or such a fraction's half, quarter, ... cut by fixing some
// words' signs. Only then is every term's column balanced or constant, so
// that each effect is the difference of two means over equal halves and
// aliases are whole columns. At least two runs.
bool regular_fraction(const std::vector<std::vector<int>>& coded);

}  // namespace micro3d::report
