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
      scaling_study(),
      moped_conditions_study(),
      multires_conditions_study(),
      t3_conditions_study(),
      nn_exactness_study(),
      power_study(),
  };
  return studies;
}

}  // namespace scalempa
