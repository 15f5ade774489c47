#pragma once
// grit run on a scene with [sequence]: the impactor hits the same target again and again, the
// deformed and damaged target carried from one impact to the next (docs/campaigns.md, Sequential
// impacts; what is carried and why: docs/decisions.md).
//
//   for each impact k: launch the impactor over (x_k, z_k), gap above the deformed surface
//                      (launch.hpp); build the World from the carried particles; step to the end
//                      condition (run_loop.hpp), frames continuing in result.h5;
//                      measure (rebound, crater, eroded mass) into the table (table.hpp);
//                      carry over: cool, remove the detached material, at rest (carry.hpp).
//
// Checkpoints (DIR/checkpoint.grit) hold the sequence's state, the particles at the launch of the
// impact in progress and the world's state, so that --restart continues bit-identically inside an
// impact or between two; one is written after every launch, every output.checkpoint_every_seconds
// of wall time (or checkpoint_every_steps steps) and at Ctrl-C.
#include <ostream>

#include "cli/commands.hpp"
#include "cli/scene/scene.hpp"

namespace grit::cli {

template <int D>
RunResult run_sequence(const scene::Scene& scene, const RunOptions& options, bool quiet);

extern template RunResult run_sequence<2>(const scene::Scene&, const RunOptions&, bool);
extern template RunResult run_sequence<3>(const scene::Scene&, const RunOptions&, bool);

// The planned impacts, one line each (grit check).
void print_sequence_plan(std::ostream& out, const scene::Scene& scene);

}  // namespace grit::cli
