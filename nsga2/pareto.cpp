#include "nsga2/pareto.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace micro3d {

bool dominates(const double* a, const double* b, int m) {
  bool better = false;
  for (int k = 0; k < m; ++k) {
    if (a[k] < b[k]) return false;
    better = better || a[k] > b[k];
  }
  return better;
}

namespace {

std::vector<int> ranks_2d(std::span<const double> f, int n) {
  // Sweep in decreasing f1 (then f2). Within a front, f2 rises as f1 falls,
  // so a front dominates a newcomer exactly when its last member does, and
  // that holds for a prefix of the fronts: binary search.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (f[2 * a] != f[2 * b]) return f[2 * a] > f[2 * b];
    if (f[2 * a + 1] != f[2 * b + 1]) return f[2 * a + 1] > f[2 * b + 1];
    return a < b;
  });
  std::vector<int> last;  // last member of each front
  std::vector<int> rank(n);
  for (const int i : order) {
    int lo = 0, hi = static_cast<int>(last.size());
    while (lo < hi) {
      const int mid = (lo + hi) / 2;
      if (dominates(&f[2 * last[mid]], &f[2 * i], 2)) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    if (lo == static_cast<int>(last.size())) last.push_back(i);
    last[lo] = i;
    rank[i] = lo;
  }
  return rank;
}

std::vector<int> ranks_general(std::span<const double> f, int n, int m) {
  std::vector<std::vector<int>> dominated(n);
  std::vector<int> count(n, 0), rank(n, 0), current;
  for (int p = 0; p < n; ++p) {
    for (int q = 0; q < n; ++q) {
      if (dominates(&f[p * m], &f[q * m], m)) {
        dominated[p].push_back(q);
      } else if (dominates(&f[q * m], &f[p * m], m)) {
        ++count[p];
      }
    }
    if (count[p] == 0) current.push_back(p);
  }
  for (int front = 0; !current.empty(); ++front) {
    std::vector<int> next;
    for (const int p : current) {
      rank[p] = front;
      for (const int q : dominated[p])
        if (--count[q] == 0) next.push_back(q);
    }
    current.swap(next);
  }
  return rank;
}

}  // namespace

std::vector<int> nondominated_ranks(std::span<const double> objectives, int m) {
  const int n = static_cast<int>(objectives.size()) / m;
  return m == 2 ? ranks_2d(objectives, n) : ranks_general(objectives, n, m);
}

std::vector<double> crowding_distances(std::span<const double> f, int m,
                                       std::span<const int> members) {
  const int n = static_cast<int>(members.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> distance(n, 0.0);
  // Distinct objective vectors, each represented by its first member.
  auto less = [&](int a, int b) {
    for (int k = 0; k < m; ++k)
      if (f[members[a] * m + k] != f[members[b] * m + k])
        return f[members[a] * m + k] < f[members[b] * m + k];
    return a < b;
  };
  auto same = [&](int a, int b) {
    for (int k = 0; k < m; ++k)
      if (f[members[a] * m + k] != f[members[b] * m + k]) return false;
    return true;
  };
  std::vector<int> by_vector(n);
  std::iota(by_vector.begin(), by_vector.end(), 0);
  std::sort(by_vector.begin(), by_vector.end(), less);
  std::vector<int> unique;
  for (int k = 0; k < n; ++k)
    if (k == 0 || !same(by_vector[k], by_vector[k - 1])) unique.push_back(by_vector[k]);
  const int u = static_cast<int>(unique.size());
  std::vector<double> d(u, 0.0);
  if (u <= 2) {
    std::fill(d.begin(), d.end(), inf);
  } else {
    std::vector<int> order(u);
    for (int k = 0; k < m; ++k) {
      std::iota(order.begin(), order.end(), 0);
      auto value = [&](int j) { return f[members[unique[j]] * m + k]; };
      std::sort(order.begin(), order.end(), [&](int a, int b) {
        return value(a) != value(b) ? value(a) < value(b) : unique[a] < unique[b];
      });
      d[order.front()] = inf;
      d[order.back()] = inf;
      const double range = value(order.back()) - value(order.front());
      if (range <= 0) continue;
      for (int j = 1; j + 1 < u; ++j) {
        d[order[j]] += (value(order[j + 1]) - value(order[j - 1])) / range;
      }
    }
  }
  // The first member (in `members` order) of each group takes the distance;
  // `unique` holds the member with the lowest position in its group.
  for (int j = 0; j < u; ++j) distance[unique[j]] = d[j];
  return distance;
}

double hypervolume_2d(std::span<const double> f, const double reference[2]) {
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i + 1 < f.size(); i += 2) {
    if (f[i] > reference[0] && f[i + 1] > reference[1]) points.emplace_back(f[i], f[i + 1]);
  }
  // Decreasing f1; each point adds the slab its f2 rises above the best so far.
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  double volume = 0, top = reference[1];
  for (const auto& [x, y] : points) {
    if (y <= top) continue;
    volume += (x - reference[0]) * (y - top);
    top = y;
  }
  return volume;
}

double convergence_metric(std::span<const double> points, std::span<const double> reference_front,
                          int m) {
  const std::size_t n = points.size() / m, samples = reference_front.size() / m;
  if (n == 0) return 0;
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < samples; ++j) {
      double squared = 0;
      for (int k = 0; k < m; ++k) {
        const double d = points[i * m + k] - reference_front[j * m + k];
        squared += d * d;
      }
      nearest = std::min(nearest, squared);
    }
    total += std::sqrt(nearest);
  }
  return total / static_cast<double>(n);
}

}  // namespace micro3d
