// architecture.collision_check.sat_formulation: the paper's count by default, Ericson's by
// choice, anything else refused up front with the one error line of every bad value.
#include <string>

#include <gtest/gtest.h>

#include "bad_input_harness.h"
#include "cli_harness.h"
#include "models/geometry/sat.h"

namespace scalempa {
namespace {
using namespace cli_harness;
using namespace bad_input;

TEST(SatFormulation, CountsAreThePapersAndOurs) {
  const SatOpCount paper = sat_formulation_op_count("paper");
  EXPECT_EQ(paper.multiplies, 459);
  EXPECT_EQ(paper.additions, 315);
  const SatOpCount ericson = sat_formulation_op_count("ericson");
  EXPECT_EQ(ericson.multiplies, sat_full_op_count().multiplies);
  EXPECT_EQ(ericson.additions, sat_full_op_count().additions);
  EXPECT_THROW(sat_formulation_op_count("rapid"), std::invalid_argument);
}

TEST_F(BadInput, UnknownSatFormulationNamesTheKey) {
  const std::string set = "architecture.collision_check.sat_formulation=rapid";
  const ProcResult r =
      expect_rejected({"check-config", config("drone"), "--set", set},
                      {"architecture.collision_check.sat_formulation", "paper", "ericson"});
  EXPECT_TRUE(starts_with(r.err, "scalempa: error: --set " + set + ": ")) << r.err;
}

TEST(SatFormulation, DefaultIsThePapers) {
  const ProcResult r = scalempa({"check-config", config("drone"), "--keys"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  EXPECT_NE(r.out.find("sat_formulation"), std::string::npos);
  const ProcResult resolved = scalempa({"check-config", config("drone")});
  ASSERT_EQ(resolved.exit_code, 0) << resolved.describe();
  EXPECT_NE(resolved.out.find("sat_formulation: paper"), std::string::npos) << resolved.out;
}

}  // namespace
}  // namespace scalempa
