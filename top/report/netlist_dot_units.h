#pragma once
// A module's inside in `netlist --dot` at the units detail: a cluster holding the module's box
// and its lanes and units, each a cluster of its stages in pipeline order with the stage buffers
// (FIFO and depth) between them. What is drawn is what the design built (its FIFOs and units),
// so a wider design draws more lanes and a variant's own stages appear when it is built; a FIFO
// or unit no pipeline here knows is still drawn, unconnected, in its module's cluster.
#include <ostream>

#include "top/sim/design_description.h"

namespace scalempa {

// The cluster "cluster_NAME" of the module `p`. Its box keeps the ID p.name, so the channels and
// memory links drawn outside attach to it as in the block diagram.
void module_cluster(std::ostream& o, const DesignDescription& d, const PartInfo& p);

}  // namespace scalempa
