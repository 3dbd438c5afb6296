#pragma once
// Builds a memory subsystem by the name a MemoryLink gives (memory_list.cpp holds the table).
#include <memory>
#include <string>
#include <vector>

#include "plumbing/build_context.h"
#include "plumbing/ported_memory.h"

namespace scalempa {

// Throws std::logic_error for a name no memory has (a part links to a memory that does not exist).
std::unique_ptr<PortedMemory> make_memory(const std::string& name, BuildContext& ctx);
std::vector<std::string> memory_names();

}  // namespace scalempa
