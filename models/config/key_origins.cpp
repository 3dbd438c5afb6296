#include "models/config/key_origins.h"

namespace scalempa {

std::string KeyOrigins::source(const std::string& path) const {
  std::string p = path;
  for (;;) {
    auto it = origins_.find(p);
    if (it != origins_.end()) return it->second;
    const auto dot = p.rfind('.');
    if (dot == std::string::npos) break;
    p.erase(dot);
  }
  return top_file_.empty() ? std::string("config") : top_file_;
}

}  // namespace scalempa
