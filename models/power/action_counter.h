#pragma once
// The compute actions one part of the accelerator performs, counted as they happen. Each part
// declares its actions with what one of them costs in primitive operations (its own reading of
// its datapath), so the power model never needs to know what a part does: energy is actions x
// operations x energy per operation. Memory accesses and FIFO pushes and pops are counted by the
// memories and the FIFOs themselves. Plain C++.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace scalempa {

// Primitive operations, per action or summed over a run.
struct OperationCounts {
  double multiplies = 0, additions = 0, comparisons = 0;
  double register_bits_written = 0, buffer_bits_written = 0, buffer_bits_read = 0, lfsr_steps = 0;
  double sram_reads = 0, sram_writes = 0, fifo_pushes = 0, fifo_pops = 0;

  OperationCounts& add(const OperationCounts& o, double times = 1);
};

class ActionCounter {
 public:
  using Id = std::size_t;
  // An action and its cost; returns the handle count() takes.
  Id declare(std::string name, const OperationCounts& cost);
  void count(Id action, std::int64_t n = 1) { actions_[action].count += n; }

  // Every action's count times its cost.
  OperationCounts operations() const;
  // {"action": count, ...} in declaration order.
  nlohmann::ordered_json to_json() const;

 private:
  struct Action {
    std::string name;
    OperationCounts cost;
    std::int64_t count = 0;
  };
  std::vector<Action> actions_;
};

}  // namespace scalempa
