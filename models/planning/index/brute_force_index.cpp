#include "models/planning/index/brute_force_index.h"

namespace scalempa {

int BruteForceIndex::nearest(const Config& q, int visible, PlanStats& stats) {
  ++stats.nn_queries;
  int best = 0;
  double best_d = (tree_.q(0) - q).squaredNorm();
  for (int i = 1; i < visible; ++i) {
    const double d = (tree_.q(i) - q).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  stats.distance_evals += visible;
  return best;
}

void BruteForceIndex::near(const Config& q, double r, int visible, std::vector<int>& out,
                           PlanStats& stats) {
  out.clear();
  for (int i = 0; i < visible; ++i) {
    if ((tree_.q(i) - q).squaredNorm() <= r * r) out.push_back(i);
  }
  stats.distance_evals += visible;
}

}  // namespace scalempa
