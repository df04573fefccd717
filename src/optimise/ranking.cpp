// Non-dominated sorting, interval crowding distance and crowded comparison (docs/design/algorithms.md 2.3-2.4, 2.8).
#include "auvplan/optimise/ranking.hpp"

#include "optimise/dominance_keys.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::optimise {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

inline double mid(const Interval& x) noexcept { return 0.5 * x.lo() + 0.5 * x.hi(); }
inline double plain_width(const Interval& x) noexcept { return x.hi() - x.lo(); }

// Adds the NSGA-II contributions of one coordinate to the crowding of a front. `key(m)` is the
// coordinate of member m (position in the front); order: key, then width, then index.
template <class Key>
void add_coordinate(std::span<const std::size_t> front, std::span<double> crowding, std::span<const double> raw_width,
                    std::vector<std::size_t>& order, Key key) {
  const std::size_t n = front.size();
  order.resize(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ka = key(a);
    const double kb = key(b);
    if (ka != kb) return ka < kb;
    if (raw_width[a] != raw_width[b]) return raw_width[a] < raw_width[b];
    return front[a] < front[b];
  });
  crowding[order.front()] = infinity;
  crowding[order.back()] = infinity;
  const double range = key(order.back()) - key(order.front());
  if (!(range > 0.0) || !std::isfinite(range)) return;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    crowding[order[j]] += (key(order[j + 1]) - key(order[j - 1])) / range;
  }
}

}  // namespace

std::vector<std::vector<std::size_t>> non_dominated_fronts(std::span<const IntervalFitness> fitness,
                                                           DominanceRule rule, std::vector<std::size_t>& rank_out) {
  const FpEnvironmentGuard guard;
  const std::size_t n = fitness.size();
  rank_out.assign(n, 0);
  std::vector<std::vector<std::size_t>> dominated_by_me(n);
  std::vector<std::size_t> domination_count(n, 0);
  std::vector<detail::DominanceKey> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = detail::make_dominance_key(fitness[i]);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t q = p + 1; q < n; ++q) {
      const DominanceRelation relation = detail::keyed_relation(keys[p], keys[q], rule);
      if (relation == DominanceRelation::first_dominates) {
        dominated_by_me[p].push_back(q);
        ++domination_count[q];
      } else if (relation == DominanceRelation::second_dominates) {
        dominated_by_me[q].push_back(p);
        ++domination_count[p];
      }
    }
  }
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t p = 0; p < n; ++p) {
    if (domination_count[p] == 0) current.push_back(p);
  }
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t p : current) {
      rank_out[p] = fronts.size();
      for (std::size_t q : dominated_by_me[p]) {
        if (--domination_count[q] == 0) next.push_back(q);
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

void front_crowding(std::span<const IntervalFitness> fitness, std::span<const std::size_t> front, CrowdingRule rule,
                    std::span<double> crowding_out, std::span<double> width_out) {
  const FpEnvironmentGuard guard;
  const std::size_t n = front.size();
  if (n == 0) return;
  const std::size_t k_count = fitness[front[0]].objective_count;
  std::fill(crowding_out.begin(), crowding_out.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
  if (!fitness[front[0]].feasible) {
    // A front of infeasible members (they share one CV: constrained domination orders them by CV
    // alone, and feasible members dominate them). Their objectives are never read (docs/optimiser.md,
    // "Infeasible individuals"), so none of them is more crowded or wider than another.
    for (std::size_t m = 0; m < n; ++m) {
      crowding_out[m] = infinity;
      width_out[m] = 0.0;
    }
    return;
  }
  // Normalised total width: sum_k w_k / range_k over the midpoint spread of the front.
  std::vector<double> raw_width(n, 0.0);
  for (std::size_t k = 0; k < k_count; ++k) {
    double lo = infinity;
    double hi = -infinity;
    for (std::size_t m = 0; m < n; ++m) {
      const double v = mid(fitness[front[m]].objectives[k]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const double range = hi - lo;
    const double scale = (range > 0.0 && std::isfinite(range)) ? range : 1.0;
    for (std::size_t m = 0; m < n; ++m) raw_width[m] += plain_width(fitness[front[m]].objectives[k]) / scale;
  }
  for (std::size_t m = 0; m < n; ++m) width_out[m] = raw_width[m];
  if (n == 1) {
    crowding_out[0] = infinity;
    return;
  }
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < k_count; ++k) {
    if (rule == CrowdingRule::midpoint) {
      add_coordinate(front, crowding_out, raw_width, order,
                     [&](std::size_t m) { return mid(fitness[front[m]].objectives[k]); });
    } else {
      add_coordinate(front, crowding_out, raw_width, order,
                     [&](std::size_t m) { return fitness[front[m]].objectives[k].lo(); });
      add_coordinate(front, crowding_out, raw_width, order,
                     [&](std::size_t m) { return fitness[front[m]].objectives[k].hi(); });
    }
  }
}

void rank_population(std::span<const IntervalFitness> fitness, DominanceRule rule, CrowdingRule crowding_rule,
                     PopulationRanking& out) {
  const FpEnvironmentGuard guard;
  out.fronts = non_dominated_fronts(fitness, rule, out.rank);
  out.crowding.assign(fitness.size(), 0.0);
  out.width.assign(fitness.size(), 0.0);
  std::vector<double> c;
  std::vector<double> w;
  for (const auto& front : out.fronts) {
    c.resize(front.size());
    w.resize(front.size());
    front_crowding(fitness, front, crowding_rule, c, w);
    for (std::size_t m = 0; m < front.size(); ++m) {
      out.crowding[front[m]] = c[m];
      out.width[front[m]] = w[m];
    }
  }
}

void first_front(std::span<const IntervalFitness> fitness, DominanceRule rule, std::vector<std::size_t>& front_out) {
  const FpEnvironmentGuard guard;
  front_out.clear();
  const std::size_t n = fitness.size();
  // Each unordered pair once; a pair whose members are both known to be dominated is skipped.
  std::vector<char> dominated(n, 0);
  std::vector<detail::DominanceKey> keys(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = detail::make_dominance_key(fitness[i]);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (dominated[a] != 0 && dominated[b] != 0) continue;
      const DominanceRelation relation = detail::keyed_relation(keys[a], keys[b], rule);
      if (relation == DominanceRelation::first_dominates) dominated[b] = 1;
      if (relation == DominanceRelation::second_dominates) dominated[a] = 1;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (dominated[i] == 0) front_out.push_back(i);
  }
}

bool crowded_fitter(const PopulationRanking& ranking, std::span<const IntervalFitness> fitness, std::size_t a,
                    std::size_t b) noexcept {
  const IntervalFitness& fa = fitness[a];
  const IntervalFitness& fb = fitness[b];
  if (fa.feasible != fb.feasible) return fa.feasible;
  if (!fa.feasible && fa.constraint_violation != fb.constraint_violation) {
    return fa.constraint_violation < fb.constraint_violation;
  }
  if (ranking.rank[a] != ranking.rank[b]) return ranking.rank[a] < ranking.rank[b];
  if (ranking.crowding[a] != ranking.crowding[b]) return ranking.crowding[a] > ranking.crowding[b];
  if (ranking.width[a] != ranking.width[b]) return ranking.width[a] < ranking.width[b];
  return a < b;
}

}  // namespace auvplan::optimise
