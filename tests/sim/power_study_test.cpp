// The `power` study of `scalempa evaluate` (top/evaluate/study_power.h) on a real run report of
// the paper's design point: every module share more than 5 points off the paper's gets a reason
// computed from its activity and inventory, one within 5 points gets none, and the ledger's
// verdicts follow from the numbers (a report moved off the paper turns them).
#include <cmath>
#include <string>
#include <vector>

#include "tests/sim/sim_fixture.h"
#include "top/evaluate/evaluate_study.h"
#include "top/evaluate/study_power.h"
#include "top/report/run_report.h"

namespace scalempa::simtest {
namespace {

using Json = nlohmann::ordered_json;

class PowerStudy : public SimTest {};

// One run report of the paper's design point on the drone (2 tasks).
const Json& paper_report() {
  static const Json report = [] {
    const RunConfig config = load_config("drone", {{"architecture", "scalempa-paper"}}, 2);
    const Workload workload = make_workload(config);
    const SimRunResult sim = run_sim(config, workload);
    EXPECT_FALSE(sim.deadlock) << sim.deadlock_report;
    ReportOptions options;
    options.include_wall_time = false;
    return run_report(config, workload, sim, options);
  }();
  return report;
}

Json summary_of(const Json& report) {
  return summarize_power_point({{"drone", "160/40", "scalempa-paper"}}, {report});
}

const Json& module_row(const Json& s, const std::string& name) {
  for (const Json& m : s["modules"])
    if (m["module"] == name) return m;
  ADD_FAILURE() << "no module " << name;
  static const Json none;
  return none;
}

std::vector<Claim> claims_of(const Json& summary) {
  Json e;
  e["power"] = summary;
  std::vector<Claim> out;
  for (const EvalStudy& s : evaluation_studies())
    if (s.name == "power") s.claims(e, out);
  return out;
}

TEST_F(PowerStudy, AReasonForEveryShareMoreThanFivePointsOff) {
  const Json s = summary_of(paper_report());
  ASSERT_EQ(s["robots_run"], 1);
  EXPECT_EQ(s["area_mm2"], paper_report()["area"]["total_mm2"]);
  EXPECT_EQ(s["power_mw"], paper_report()["power"]["total_mw"]);
  int reasons = 0;
  double power_shares = 0;
  for (const Json& m : s["modules"]) {
    SCOPED_TRACE(m["module"].get<std::string>());
    const double off =
        std::abs(m["power_share"].get<double>() - m["paper_power_share"].get<double>());
    EXPECT_EQ(m["power_reason"].is_string(), off > 0.05);
    const double area_off =
        std::abs(m["area_share"].get<double>() - m["paper_area_share"].get<double>());
    EXPECT_EQ(m["area_reason"].is_string(), area_off > 0.05);
    reasons += m["power_reason"].is_string();
    power_shares += m["power_share"].get<double>();
    // Each module's power is its activity plus its clock and leakage.
    EXPECT_NEAR(m["power_mw"].get<double>(),
                m["dynamic_mw"].get<double>() + m["clock_and_leakage_mw"].get<double>(), 1e-9);
  }
  EXPECT_NEAR(power_shares, 1.0, 1e-9);
  ASSERT_GT(reasons, 0) << "the model's split follows the paper: nothing to explain";
  // Neighbour search's reason is in distance evaluations, counted by the run.
  const Json& ns = module_row(s, "neighbor_search");
  if (ns["power_reason"].is_string()) {
    EXPECT_NE(ns["power_reason"].get<std::string>().find("distance evaluations per cycle"),
              std::string::npos);
    const double per_cycle =
        paper_report()["power"]["actions"]["neighbor_search"]["distance_evals"].get<double>() /
        paper_report()["summary"]["cycles"].get<double>();
    EXPECT_DOUBLE_EQ(ns["activity_per_cycle"].get<double>(), per_cycle);
  }
}

TEST_F(PowerStudy, AModuleMovedOntoThePapersShareLosesItsReason) {
  // Give the module with the largest gap exactly the power the paper's share implies, with the
  // rest as measured: its reason goes, and the total and the others' shares move with it.
  const Json s = summary_of(paper_report());
  std::string worst;
  double gap = 0;
  for (const Json& m : s["modules"]) {
    const double g =
        std::abs(m["power_share"].get<double>() - m["paper_power_share"].get<double>());
    if (g > gap) gap = g, worst = m["module"].get<std::string>();
  }
  ASSERT_GT(gap, 0.05);
  Json r = paper_report();
  const double total = r["power"]["total_mw"].get<double>();
  for (Json& m : r["power"]["modules"]) {
    if (m["name"] != worst) continue;
    const double p = module_row(s, worst)["paper_power_share"].get<double>();
    const double mw = m["mw"].get<double>();
    const double wanted = p * (total - mw) / (1 - p);
    const double scale = wanted / mw;
    for (const char* k : {"mw", "dynamic_mw", "clock_mw", "leakage_mw"})
      m[k] = m[k].get<double>() * scale;
    r["power"]["total_mw"] = total - mw + wanted;
  }
  const Json moved = summary_of(r);
  EXPECT_NEAR(module_row(moved, worst)["power_share"].get<double>(),
              module_row(s, worst)["paper_power_share"].get<double>(), 1e-9);
  EXPECT_TRUE(module_row(moved, worst)["power_reason"].is_null());
}

TEST_F(PowerStudy, VerdictsFollowTheNumbers) {
  const Json s = summary_of(paper_report());
  const std::vector<Claim> claims = claims_of(s);
  ASSERT_EQ(claims.size(), 3u);
  const bool within = s["within_10pct"].get<bool>();
  EXPECT_EQ(claims[0].verdict.rfind("reproduced", 0) == 0, within) << claims[0].verdict;
  // The power-share verdict lists the reasons, or says every module is within 5 points.
  bool any = false;
  for (const Json& m : s["modules"]) any = any || m["power_reason"].is_string();
  EXPECT_EQ(claims[1].verdict.rfind("not reproduced", 0) == 0, any) << claims[1].verdict;
  // An area 30% above the paper's turns the first verdict and names the area.
  Json big = paper_report();
  big["area"]["total_mm2"] = 0.88 * 1.3;
  const std::vector<Claim> off = claims_of(summary_of(big));
  EXPECT_EQ(off[0].verdict.rfind("not reproduced", 0), 0u) << off[0].verdict;
  EXPECT_NE(off[0].verdict.find("area +30"), std::string::npos) << off[0].verdict;
  // No run: every row says so.
  for (const Claim& c : claims_of(summarize_power_point({{"drone", "160/40", ""}}, {Json()})))
    EXPECT_EQ(c.verdict, "not run");
}

}  // namespace
}  // namespace scalempa::simtest
