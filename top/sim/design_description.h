#pragma once
// The design a config builds, without simulating it: its parts (modules with their variants, and
// memories) and their inventories, the top-level channels, every FIFO with its depth, every unit
// with the part that built it, and every memory with its ports, latency and banks. `scalempa
// netlist` prints it and check-config checks it; the power model's tests evaluate it. Elaborates
// in the current SystemC context (once per process, or after a fresh context in tests).
#include <vector>

#include "top/sim/accelerator.h"

namespace scalempa {

// A unit (a stage's datapath that is busy or idle), with the part that built it.
struct BuiltUnit {
  std::string name, kind, part;
};

struct DesignDescription {
  std::vector<PartInfo> parts;
  std::vector<ChannelInfo> channels;
  std::vector<FifoStats> fifos;  // name and depth of every FIFO, stage buffers included
  std::vector<MemoryStats> memories;
  std::vector<BuiltUnit> units;  // in build order
  Design design;
  AreaResult area;  // under the config's technology table
};

// Throws the config's one-line error (InputError) for an unknown variant or a memory the
// technology table cannot build.
DesignDescription describe_design(const RunConfig& config, const Workload& workload,
                                  const VariantRegistry* variants = nullptr);

}  // namespace scalempa
