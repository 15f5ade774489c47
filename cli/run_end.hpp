#pragma once
// The start and end that grit run and each impact of a sequence share (the one run driver around
// run_loop's stepping): the result's metadata, the final measurement of what the target lost,
// and the message and exit code of how the run ended.
#include <filesystem>
#include <ostream>
#include <string>

#include "cli/output/recorder.hpp"
#include "cli/run_loop.hpp"
#include "cli/scene/scene.hpp"
#include "cli/summary.hpp"
#include "coupling/world.hpp"
#include "sph/erosion.hpp"

namespace grit::cli {

inline constexpr int kExitFailed = 2;         // the run stopped with an error (diagnosis on stderr)
inline constexpr int kExitInterrupted = 130;  // Ctrl-C or SIGTERM: continue with --restart

// result.h5's attributes: grit's version, the scene, its hash, the rigid backend, the effects, dx.
void write_run_attributes(output::Recorder& rec, const scene::Scene& sc);

// A checkpoint's scene hash must be this scene's (std::runtime_error naming both, from `origin`).
void check_scene_hash(const std::string& origin, std::uint64_t stored, const scene::Scene& sc);

// The part of a checkpoint that grit run and a sequence both carry: the loop's state, then the
// world's. Read back into a world made from the same scene (its hash checked); returns the loop's.
template <int D>
void write_loop_and_world(bytes::ByteWriter& out, const LoopState& loop, const coupling::World<D>& world);
template <int D>
LoopState read_loop_and_world(bytes::ByteReader& in, coupling::World<D>& world, const std::string& origin,
                              const scene::Scene& sc);
// The checkpoint file of a payload (output::write_checkpoint: atomic, with its checksum).
void write_checkpoint_file(const std::filesystem::path& path, const bytes::ByteWriter& payload);

// The particles that left the target: not linked, within kErosionLinkSpacings dx, to a body's
// largest cluster (sph/erosion.hpp).
template <int D>
sph::Erosion erosion_of(const sph::Particles<D>& p, const scene::Scene& sc);

// The undeformed target by particle id: the crater's reference, whatever particles remain and in
// whatever order the target holds them.
template <int D>
class OriginalLattice {
 public:
  OriginalLattice() = default;
  explicit OriginalLattice(const sph::Particles<D>& undeformed);
  // Each particle's undeformed position, index-aligned with p.
  sph::Array<sph::Vec<D>> of(const sph::Particles<D>& p) const;

 private:
  sph::Array<sph::Vec<D>> by_id_;
};

struct Measurement {
  sph::Erosion erosion;
  sph::CraterProfile crater;
  Summary summary;
};

// What a world's run measured at its end: what left the target, the crater of what stayed against
// the undeformed lattice, and the summary of sc (its impactors as launched, with their initial
// velocities) over the world as it ended.
template <int D>
Measurement measure_end(const scene::Scene& sc, const coupling::World<D>& world, const OriginalLattice<D>& original,
                        double wall_time, const LoopEnd& end);

// Where a run ended, for its message.
struct EndPlace {
  std::string what;                // "the run", "impact 3 of the sequence"
  double time = 0.0;               // s, of its world's clock ...
  std::string time_note;           // ... said so ("" or " after its launch")
  long step = 0;                   // of its world
  std::filesystem::path result;    // result.h5
  std::string written_besides;     // other outputs that hold the run so far ("" for none)
  std::filesystem::path checkpoint;
  std::string checkpoint_state;    // when the last good one was written, in words ("" for none yet)
};

// The exit code of a run that ended so: 0; kExitFailed, with the failure's diagnosis, where every
// output written so far is and the last good checkpoint on `err`; kExitInterrupted, with how to
// continue.
int report_end(std::ostream& err, const LoopEnd& end, const EndPlace& at);

}  // namespace grit::cli
