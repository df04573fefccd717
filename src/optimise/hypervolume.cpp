// Exact hypervolume by slicing objectives (HSO; While, Hingston, Barone & Huband 2006).
#include "auvplan/optimise/hypervolume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::optimise {
namespace {

// Hypervolume of `points` in the first `dims` coordinates (all strictly below the reference).
double slice(std::vector<const std::vector<double>*> points, std::size_t dims, std::span<const double> reference) {
  if (points.empty()) return 0.0;
  if (dims == 1) {
    double best = reference[0];
    for (const auto* p : points) best = std::min(best, (*p)[0]);
    return reference[0] - best;
  }
  const std::size_t last = dims - 1;
  std::sort(points.begin(), points.end(), [last](const std::vector<double>* a, const std::vector<double>* b) {
    return (*a)[last] < (*b)[last];
  });
  double volume = 0.0;
  std::vector<const std::vector<double>*> prefix;
  for (std::size_t i = 0; i < points.size(); ++i) {
    prefix.push_back(points[i]);
    const double upper = (i + 1 < points.size()) ? (*points[i + 1])[last] : reference[last];
    const double depth = upper - (*points[i])[last];
    if (depth > 0.0) volume += depth * slice(prefix, dims - 1, reference);
  }
  return volume;
}

}  // namespace

double hypervolume(std::span<const std::vector<double>> points, std::span<const double> reference) {
  const FpEnvironmentGuard guard;
  const std::size_t dims = reference.size();
  if (dims == 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<const std::vector<double>*> inside;
  for (const auto& p : points) {
    if (p.size() != dims) continue;
    bool below = true;
    for (std::size_t k = 0; k < dims; ++k) below = below && std::isfinite(p[k]) && p[k] < reference[k];
    if (below) inside.push_back(&p);
  }
  return slice(std::move(inside), dims, reference);
}

double worst_case_hypervolume(std::span<const IntervalFitness* const> fitness, std::span<const double> reference) {
  const FpEnvironmentGuard guard;
  if (reference.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> points;
  for (const IntervalFitness* f : fitness) {
    if (!f->feasible || f->objective_count != reference.size()) continue;
    std::vector<double> p(f->objective_count);
    for (std::size_t k = 0; k < f->objective_count; ++k) p[k] = f->objectives[k].hi();
    points.push_back(std::move(p));
  }
  return hypervolume(points, reference);
}

}  // namespace auvplan::optimise
