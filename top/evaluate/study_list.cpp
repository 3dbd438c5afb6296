#include "top/evaluate/evaluate_study.h"

namespace scalempa {

// Each study is defined in its own file (top/evaluate/study_*.cpp).
EvalStudy moped_conditions_study();

const std::vector<EvalStudy>& evaluation_studies() {
  static const std::vector<EvalStudy> studies = {moped_conditions_study()};
  return studies;
}

}  // namespace scalempa
