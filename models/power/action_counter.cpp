#include "models/power/action_counter.h"

namespace scalempa {

OperationCounts& OperationCounts::add(const OperationCounts& o, double times) {
  multiplies += times * o.multiplies;
  additions += times * o.additions;
  comparisons += times * o.comparisons;
  register_bits_written += times * o.register_bits_written;
  buffer_bits_written += times * o.buffer_bits_written;
  buffer_bits_read += times * o.buffer_bits_read;
  lfsr_steps += times * o.lfsr_steps;
  sram_reads += times * o.sram_reads;
  sram_writes += times * o.sram_writes;
  fifo_pushes += times * o.fifo_pushes;
  fifo_pops += times * o.fifo_pops;
  return *this;
}

ActionCounter::Id ActionCounter::declare(std::string name, const OperationCounts& cost) {
  actions_.push_back({std::move(name), cost, 0});
  return actions_.size() - 1;
}

OperationCounts ActionCounter::operations() const {
  OperationCounts o;
  for (const Action& a : actions_) o.add(a.cost, static_cast<double>(a.count));
  return o;
}

nlohmann::ordered_json ActionCounter::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const Action& a : actions_) j[a.name] = a.count;
  return j;
}

}  // namespace scalempa
