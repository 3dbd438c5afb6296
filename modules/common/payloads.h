#pragma once
// What travels on the FIFO channels between the module families: the payload structs
// themselves, so no module reaches into another's state. A candidate (models/planning: x_rand,
// its nearest node, x_new, X_near, parent and rewires) flows from Sampling through Neighbor
// Search and Collision Check to Tree Refinement, each adding what it computed.
#include <cstdint>
#include <vector>

#include "models/planning/rrt_kernel.h"
#include "plumbing/critical_path.h"

namespace scalempa {

// Tree Refinement -> Sampling: draw the next batch, or (`replay` not empty) send a stale batch's
// samples through the front again (RrtKernel::revalidate); no header follows a replay.
struct BatchStart {
  std::int64_t batch = 0;
  std::vector<Candidate> replay;
  CriticalPath path;  // every payload carries its work's critical path (plumbing/critical_path.h)
};

// A job for a Neighbor Search lane: the nearest node to c.x_rand (from Sampling; `batch_size`
// samples are in the batch, which deduplication releases in sample order), or X_near of c.x_new
// (from Collision Check once the extension is free). The candidate carries its batch
// (c.batch): with speculation several batches are in flight, each searching its own view of the
// tree (RrtKernel::view).
struct SearchJob {
  enum Kind { kNearest, kNeighborhood } kind = kNearest;
  Candidate candidate;
  int batch_size = 0;
  CriticalPath path;
};

// Neighbor Search -> Collision Check: a steered, deduplicated x_new to check from its nearest.
struct Extension {
  Candidate candidate;
  CriticalPath path;
};

// A message to Tree Refinement: the batch header (`count` samples accepted), a candidate with its
// neighbourhood ready, or a candidate dropped (deduplication or a colliding extension). A
// candidate's batch is candidate.batch; headers come in batch order (Sampling serves the
// BatchStarts in order).
struct RefineMessage {
  enum Kind { kBatch, kReady, kDropped } kind = kReady;
  Candidate candidate;
  int count = 0;  // kBatch: samples accepted
  int drawn = 0;  // kBatch: samples drawn, accepted or not
  CriticalPath path;
};

// A motion to check, from Tree Refinement (parent, rewire and goal motions).
struct MotionRequest {
  Config from, to;
  int tag = 0;
  CriticalPath path;
  std::int64_t batch = 0;  // whose motion it is, for the trace
};

struct MotionResponse {
  int tag = 0;
  bool free = false;
  CriticalPath path;
};

}  // namespace scalempa
