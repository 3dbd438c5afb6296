#include "top/evaluate/claims_ledger.h"

namespace scalempa {

void paper_part_claims(const nlohmann::ordered_json& evaluation, std::vector<Claim>& out) {
  (void)evaluation;
  (void)out;
}

}  // namespace scalempa
