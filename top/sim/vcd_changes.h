#pragma once
// Value changes added to a VCD after the run, for signals SystemC's tracer declared (tracing a
// constant) but could not show live: a memory port group's busy ports (plumbing/port_history.h).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace scalempa {

struct VcdSignalChanges {
  std::string name;  // as given to sc_trace: dots are the VCD's scopes
  int width = 1;
  std::vector<std::pair<std::int64_t, int>> changes;  // (time in the VCD's units, value)
};

// Copies the VCD `in` to `out` with the changes merged into its timeline. Throws InputError
// starting with `shown_as` if a read or write fails, or a signal is not declared in `in` (unless
// `in` declares none: SystemC writes nothing for a run that ends before its first cycle).
void write_vcd_with_changes(const std::string& in, const std::string& out,
                            const std::vector<VcdSignalChanges>& signals,
                            const std::string& shown_as);

}  // namespace scalempa
