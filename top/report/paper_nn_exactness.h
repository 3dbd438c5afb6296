#pragma once
// The paper's Table II ("Approximation accuracy of grid-based neighbor search", Sec. III-B), the
// one place the program holds it: per planning scenario, the share of nearest queries whose grid
// answer is the exact nearest neighbour, and the average distance increase, which the text
// defines over the mismatches ("the remaining mismatches increase the nearest-neighbor distance
// by only 1.2% on average"): PlanStats::nn_mismatch_increase, not the mean over every query.
// The text's overall 92.5% / 1.2% is the mean of the four rows.
#include <string>

namespace scalempa {

struct PaperNnExactness {
  const char* robot;         // the robot's name here (configs/<robot>.yaml)
  double exact_match_rate;   // "Exact Match Rate"
  double mismatch_increase;  // "Avg. Distance Increase", over the mismatches
};

inline constexpr PaperNnExactness kPaperNnExactness[] = {
    {"drone", 0.931, 0.017},      // "3D Drone"
    {"viperx300", 0.926, 0.010},  // "ViperX 300"
    {"rozum", 0.919, 0.009},      // "ROZUM"
    {"baxter", 0.924, 0.011},     // "Baxter"
};
inline constexpr PaperNnExactness kPaperNnExactnessOverall = {"all", 0.925, 0.012};

// The row of `robot`; null for a robot the table does not have.
inline const PaperNnExactness* paper_nn_exactness(const std::string& robot) {
  for (const PaperNnExactness& p : kPaperNnExactness)
    if (robot == p.robot) return &p;
  return nullptr;
}

}  // namespace scalempa
