#include "report/factorial_effects.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

namespace micro3d::report {
namespace {

// A column up to its sign, and the sign that makes its first entry +1.
std::pair<std::vector<int>, int> canonical(std::vector<int> column) {
  const int sign = column.empty() || column[0] > 0 ? 1 : -1;
  for (int& v : column) v *= sign;
  return {column, sign};
}

std::vector<double> effects_of(const std::vector<int>& column,
                               const std::vector<std::vector<double>>& responses) {
  const std::size_t k = responses.empty() ? 0 : responses[0].size();
  std::vector<double> plus(k, 0), minus(k, 0);
  int n_plus = 0, n_minus = 0;
  for (std::size_t r = 0; r < column.size(); ++r) {
    std::vector<double>& sum = column[r] > 0 ? plus : minus;
    (column[r] > 0 ? n_plus : n_minus) += 1;
    for (std::size_t j = 0; j < k; ++j) sum[j] += responses[r][j];
  }
  std::vector<double> e(k, 0);
  for (std::size_t j = 0; j < k; ++j) e[j] = plus[j] / n_plus - minus[j] / n_minus;
  return e;
}

bool constant(const std::vector<int>& column) {
  return std::all_of(column.begin(), column.end(), [&](int v) { return v == column[0]; });
}

}  // namespace

bool regular_fraction(const std::vector<std::vector<int>>& coded) {
  // Rows as bit sets (bit f: factor f at +1). A set S is a coset of a
  // subgroup iff S + s0 (XOR) is closed under XOR, for any s0 in S.
  if (coded.size() < 2 || coded[0].size() > 64) return false;
  const std::size_t k = coded[0].size();
  std::vector<std::uint64_t> bits;
  for (const std::vector<int>& row : coded) {
    if (row.size() != k) return false;
    std::uint64_t b = 0;
    for (std::size_t f = 0; f < k; ++f)
      if (row[f] > 0) b |= std::uint64_t{1} << f;
    bits.push_back(b);
  }
  const std::set<std::uint64_t> runs(bits.begin(), bits.end());
  if (runs.size() != bits.size()) return false;  // a repeated run
  for (std::size_t i = 1; i < bits.size(); ++i)
    for (std::size_t j = i + 1; j < bits.size(); ++j)
      if (!runs.count(bits[0] ^ bits[i] ^ bits[j])) return false;
  return true;
}

std::vector<EffectRow> factorial_effects(const std::vector<std::string>& factors,
                                         const std::vector<std::vector<int>>& coded,
                                         const std::vector<std::vector<double>>& responses) {
  if (coded.size() != responses.size())
    throw std::invalid_argument("factorial_effects: one response row per run");
  const std::size_t f_count = factors.size();
  auto column = [&](std::size_t a, std::size_t b) {
    std::vector<int> c(coded.size());
    for (std::size_t r = 0; r < coded.size(); ++r) c[r] = coded[r][a] * (b == a ? 1 : coded[r][b]);
    return c;
  };
  std::vector<EffectRow> rows;
  std::map<std::vector<int>, std::pair<std::size_t, int>> seen;  // column -> row, its sign
  for (std::size_t a = 0; a < f_count; ++a) {
    if (constant(column(a, a))) continue;
    const auto [key, sign] = canonical(column(a, a));
    seen.emplace(key, std::make_pair(rows.size(), sign));
    rows.push_back({factors[a], false, {}, effects_of(column(a, a), responses)});
  }
  for (std::size_t a = 0; a < f_count; ++a) {
    for (std::size_t b = a + 1; b < f_count; ++b) {
      const std::string term = factors[a] + ":" + factors[b];
      const std::vector<int> col = column(a, b);
      if (constant(col)) continue;
      const auto [key, sign] = canonical(col);
      const auto it = seen.find(key);
      if (it != seen.end()) {
        const bool negated = sign != it->second.second;
        rows[it->second.first].aliases.push_back((negated ? "-" : "") + term);
        continue;
      }
      seen.emplace(key, std::make_pair(rows.size(), sign));
      rows.push_back({term, true, {}, effects_of(col, responses)});
    }
  }
  return rows;
}

}  // namespace micro3d::report
