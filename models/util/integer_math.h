#pragma once
// Whole-number helpers the inventories and the area model share.
#include <cstdint>

namespace scalempa {

// ceil(a / b) for a >= 0, b > 0.
constexpr std::int64_t ceil_div(std::int64_t a, std::int64_t b) {
  return (a + b - 1) / b;
}

}  // namespace scalempa
