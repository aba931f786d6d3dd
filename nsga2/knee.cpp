#include "nsga2/knee.hpp"

#include <algorithm>
#include <stdexcept>

namespace micro3d {

int knee_index(const std::vector<Individual>& front) {
  if (front.empty()) throw std::invalid_argument("knee_index: empty front");
  const std::size_t m = front.front().objectives.size();
  std::vector<double> lo(m), hi(m);
  for (std::size_t k = 0; k < m; ++k) {
    lo[k] = hi[k] = front.front().objectives[k];
    for (const auto& ind : front) {
      lo[k] = std::min(lo[k], ind.objectives[k]);
      hi[k] = std::max(hi[k], ind.objectives[k]);
    }
  }
  int best = -1;
  double best_sum = 0;
  for (int i = 0; i < static_cast<int>(front.size()); ++i) {
    double sum = 0;
    for (std::size_t k = 0; k < m; ++k)
      if (hi[k] > lo[k]) sum += (front[i].objectives[k] - lo[k]) / (hi[k] - lo[k]);
    if (best < 0 || sum > best_sum || (sum == best_sum && front[i].id < front[best].id))
      best = i, best_sum = sum;
  }
  return best;
}

}  // namespace micro3d
