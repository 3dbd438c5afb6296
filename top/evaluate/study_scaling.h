#pragma once
// The scaling study (`evaluate --parts scaling`): the per-iteration cost of five designs as the
// tree grows and as the map grows, to test the paper's "scalability wall" (Sec. I, II, V): a
// tree-based accelerator's iteration costs more as its tree grows, ScaleMPA's does not.
//
// Tree growth: drone 640/160 with planner.termination: budget, iteration budgets from 1,024 to
// 65,536 (36,864 for the designs whose host time grows with the square of the budget: the
// RACOD-like design and tree-brute, which scan the whole tree each iteration), a tree memory of
// 65,536 nodes and a multi-resolution hash-grid memory large enough that no run ends on a full
// memory (a point whose task did not end "budget" is left out of the fit and said so). The cost
// at a tree size is the marginal cost between consecutive budgets, per task: the run with budget
// B1 is the prefix of the run with B2 (same seed, same sample stream), so
// (cycles(B2) - cycles(B1)) / (B2 - B1) is what iterations B1+1 .. B2 cost, at a tree of between
// nodes(B1) and nodes(B2) nodes (their mean is the size plotted). Map growth: the drone's five
// settings (40/10 ... 640/160) at a fixed budget, the same memories.
//
// Tasks are generated (workload.tasks of the setting, seed 1), not certified: a budget run grows
// its tree whether or not it finds a path, and the study's host time does not grow with
// --tasks-per-setting.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "top/evaluate/evaluate_study.h"

namespace scalempa {

struct ScalingDesign {
  std::string name;          // scalempa, moped, racod, tree, tree-brute
  std::string command;       // run | plan
  std::string planner;       // with plan
  std::string architecture;  // with run
  int tasks = 2;             // tasks per point
  int max_budget = 0;        // the largest iteration budget of the tree-growth sweep
  bool cpu() const { return command == "plan"; }
};

const std::vector<ScalingDesign>& scaling_designs();

// The design's iteration budgets, ascending.
std::vector<int> scaling_budgets(const ScalingDesign& d);

// The budget of the map-growth sweep.
inline constexpr int kScalingMapBudget = 4096;

// Least squares of log(y) on log(x): the slope, its 95% interval from the regression's standard
// error (Student's t, n - 2 degrees of freedom), and n. Points with x or y not positive are left
// out; fewer than three points give a null interval (two: the slope alone).
struct SlopeFit {
  double slope = 0, lo = 0, hi = 0;
  int points = 0;
  bool has_interval = false;
};
SlopeFit fit_loglog(const std::vector<double>& x, const std::vector<double>& y);

// The two-sided 95% quantile of Student's t with `df` degrees of freedom.
double t_quantile_975(int df);

// One design's tree-growth rows from its point reports in budget order (null where a point did
// not run): per pair of consecutive budgets, the marginal cost per iteration at the tree size
// between them, and the per-task points of the fit ("fit_points": [[nodes, cost], ...]).
nlohmann::ordered_json scaling_tree_rows(const ScalingDesign& d,
                                         const std::vector<nlohmann::ordered_json>& reports);

// The design's slopes from its rows (cost and, for the accelerators, energy), over all its rows
// and over the rows whose budgets every design ran (`common_budget`: the largest such budget).
nlohmann::ordered_json scaling_slope(const ScalingDesign& d, const nlohmann::ordered_json& rows,
                                     int common_budget);

EvalStudy scaling_study();

}  // namespace scalempa
