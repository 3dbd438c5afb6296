#include "top/evaluate/evaluate_study.h"

namespace scalempa {

// Each study is defined in its own file (top/evaluate/study_*.cpp).
EvalStudy scaling_study();
EvalStudy moped_conditions_study();
EvalStudy multires_conditions_study();
EvalStudy t3_conditions_study();
EvalStudy nn_exactness_study();
EvalStudy power_study();

const std::vector<EvalStudy>& evaluation_studies() {
  static const std::vector<EvalStudy> studies = {
      scaling_study(),              // per-iteration cost as the tree and the map grow
      moped_conditions_study(),     // the MOPED-like design's search, memory and tree size
      multires_conditions_study(),  // multi-resolution on and off, finest cell, level ratio
      t3_conditions_study(),        // grid collision check by obstacle count and size
      nn_exactness_study(),         // the grid's nearest neighbours against the exact ones
      power_study(),                // area, power and shares at the paper's design point
  };
  return studies;
}

}  // namespace scalempa
