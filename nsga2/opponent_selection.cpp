#include "nsga2/opponent_selection.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace micro3d {

std::vector<int> shared_sample(const std::vector<std::vector<std::uint64_t>>& beaten, int count,
                               std::span<const int> priority) {
  const int n = static_cast<int>(beaten.size());
  if (static_cast<int>(priority.size()) != n)
    throw std::invalid_argument("shared_sample: the priority must rank every candidate");
  count = std::clamp(count, 0, n);
  std::unordered_map<std::uint64_t, int> beaten_by_chosen;  // member id -> chosen that beat it
  std::vector<bool> taken(n, false);
  std::vector<int> chosen;
  chosen.reserve(count);
  while (static_cast<int>(chosen.size()) < count) {
    int best = -1;
    double best_score = -1;
    for (const int c : priority) {
      if (taken[c]) continue;
      double score = 0;
      for (const std::uint64_t member : beaten[c]) {
        const auto it = beaten_by_chosen.find(member);
        score += 1.0 / (1 + (it == beaten_by_chosen.end() ? 0 : it->second));
      }
      if (score > best_score) best = c, best_score = score;  // strictly: ties keep the earlier
    }
    taken[best] = true;
    chosen.push_back(best);
    for (const std::uint64_t member : beaten[best]) ++beaten_by_chosen[member];
  }
  return chosen;
}

std::vector<int> uniform_sample(int n, int count, Rng& rng) {
  count = std::clamp(count, 0, std::max(0, n));
  std::vector<int> pool(std::max(0, n));
  std::iota(pool.begin(), pool.end(), 0);
  for (int k = 0; k < count; ++k) {
    const int j = k + static_cast<int>(rng.below(n - k));
    std::swap(pool[k], pool[j]);
  }
  pool.resize(count);
  return pool;
}

std::vector<int> hall_of_fame_sample(int size, int count, HallOfFameChoice choice, Rng& rng) {
  count = std::clamp(count, 0, std::max(0, size));
  std::vector<int> picked;
  if (choice == HallOfFameChoice::kLatest) {
    for (int k = size - count; k < size; ++k) picked.push_back(k);
    return picked;
  }
  picked = uniform_sample(size, count, rng);
  std::sort(picked.begin(), picked.end());
  return picked;
}

}  // namespace micro3d
