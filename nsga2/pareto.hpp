#pragma once
// Non-dominated sorting, crowding distance and hypervolume for maximised
// objectives, stored row by row: objectives[i * m + k] is objective k of
// point i.
#include <span>
#include <vector>

namespace micro3d {

// a dominates b: no worse in every objective, better in one.
bool dominates(const double* a, const double* b, int m);

// Front index (0 = non-dominated) of each of the n points. Two objectives
// take O(n log n) (Jensen's sweep); more take Deb's O(m n^2) sort.
std::vector<int> nondominated_ranks(std::span<const double> objectives, int m);

// Crowding distance of each member of one front (`members` index the
// points). Rule for duplicates: points with identical objective vectors are
// one point for the computation (so they neither see each other as zero-
// distance neighbours nor share an infinite boundary); the first of them in
// `members` order receives that point's distance and the others 0. Boundary
// points of each objective get +infinity; an objective on which the front
// has no spread adds 0. Never NaN.
std::vector<double> crowding_distances(std::span<const double> objectives, int m,
                                       std::span<const int> members);

// Exact hypervolume of two-objective points against `reference` (only points
// that strictly dominate the reference count).
double hypervolume_2d(std::span<const double> objectives, const double reference[2]);

// Deb et al. 2002's convergence metric: the mean, over the points, of the
// Euclidean distance from each to the nearest point of `reference_front` (a
// dense sample of the true Pareto front), both stored row by row with m
// objectives; 0 when there are no points. Brute force, O(points x samples).
double convergence_metric(std::span<const double> points, std::span<const double> reference_front,
                          int m);

}  // namespace micro3d
