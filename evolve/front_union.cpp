#include "evolve/front_union.hpp"

#include <algorithm>

#include "evolve/pareto.hpp"

namespace micro3d {

std::vector<Individual> nondominated_set(const std::vector<Individual>& all) {
  std::vector<Individual> out;
  for (const auto& a : all) {
    const int m = static_cast<int>(a.objectives.size());
    bool dominated = false, duplicate = false;
    for (const auto& b : all)
      dominated |= b.objectives.size() == a.objectives.size() &&
                   dominates(b.objectives.data(), a.objectives.data(), m);
    for (const auto& o : out) duplicate |= o.objectives == a.objectives;
    if (!dominated && !duplicate) out.push_back(a);
  }
  std::stable_sort(out.begin(), out.end(), [](const Individual& x, const Individual& y) {
    for (std::size_t k = 0; k < x.objectives.size() && k < y.objectives.size(); ++k)
      if (x.objectives[k] != y.objectives[k])
        return k == 0 ? x.objectives[k] < y.objectives[k] : x.objectives[k] > y.objectives[k];
    return false;
  });
  return out;
}

}  // namespace micro3d
