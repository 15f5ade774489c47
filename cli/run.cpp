// grit run / grit check: a scene from a TOML file through the coupled world, with HDF5/XDMF
// output, checkpoints, restart, a progress display and summary.json.
#include <omp.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>

#include "cli/output/checkpoint.hpp"
#include "cli/output/recorder.hpp"
#include "cli/run_end.hpp"
#include "cli/run_loop.hpp"
#include "cli/scene/scene.hpp"
#include "cli/scene/world_builder.hpp"
#include "cli/sequence/sequence.hpp"
#include "commands.hpp"
#include "coupling/world.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/erosion.hpp"
#include "summary.hpp"

namespace grit::cli {

namespace {

constexpr std::uint64_t checkpoint_magic = 0x34504b4354495247ull;  // "GRITCKP4": the loop state versioned by its layout
constexpr std::uint64_t checkpoint_magic_v3 = 0x33504b4354495247ull;  // "GRITCKP3": without the layout

template <int D>
RunResult run_dimension(const scene::Scene& sc, const RunOptions& o, bool quiet) {
  const std::unique_ptr<coupling::World<D>> built = scene::build_world<D>(sc);
  coupling::World<D>& world = *built;
  const OriginalLattice<D> original(world.target().particles());

  LoopState loop;
  loop.scene_hash = sc.hash;
  const std::filesystem::path checkpoint_path = o.out / "checkpoint.grit";
  if (o.restart) {
    const std::vector<std::byte> bytes = output::read_checkpoint(*o.restart);
    bytes::ByteReader in({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
    const auto magic = in.value<std::uint64_t>();
    if (magic == checkpoint_magic_v3)
      throw std::runtime_error(o.restart->string() + ": a run checkpoint of an older grit (format 3, before the "
                                                     "layout-versioned state): rerun from the start");
    if (magic != checkpoint_magic) throw std::runtime_error(o.restart->string() + ": not a grit run checkpoint");
    loop = read_loop_and_world(in, world, o.restart->string(), sc);
  }
  output::Recorder rec = o.restart ? output::Recorder::resume(o.out, D, {world.time(), !loop.extra_frame, !loop.extra_sample})
                                   : output::Recorder::create(o.out, D);
  write_run_attributes(rec, sc);

  const double end_time = sc.end.time ? *sc.end.time : sc.end.max_time;
  std::vector<double> scratch;
  const Timeline at;
  if (!o.restart) start_loop(rec, world, sc, at, loop, true, scratch);
  Progress progress(end_time, isatty(STDERR_FILENO) != 0, quiet);
  progress.start_at(world.steps());
  LoopEnd end;
  {
    const StopOnSignal stop;
    end = step_until_end(world, sc, loop, rec, at, progress, true, [&] {
      bytes::ByteWriter out;
      out.value(checkpoint_magic);
      write_loop_and_world(out, loop, world);
      write_checkpoint_file(checkpoint_path, out);
    });
  }
  progress.finish();
  rec.close();

  // The wall time of the whole run, across its restarts (LoopState::wall_time), as its step count is.
  const Measurement m = measure_end(sc, world, original, loop.wall_time, end);
  write_summary(o.out / "summary.json", m.summary);
  if (!quiet) print_summary(std::cout, m.summary);
  const EndPlace place{"the run",
                    world.time(),
                    "",
                    world.steps(),
                    o.out / "result.h5",
                    "",
                    checkpoint_path,
                    end.last_checkpoint_step >= 0 ? "step " + std::to_string(end.last_checkpoint_step) : ""};
  return {report_end(std::cerr, end, place), m.summary};
}

}  // namespace

RunResult run_scene_result(const RunOptions& o, bool quiet) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const scene::Scene sc = scene::load_scene(o.scene, o.overrides);
  for (const auto& w : sc.warnings) std::cerr << "grit: warning: " << w << "\n";
  if (sc.sequence) return sc.dimension == 2 ? run_sequence<2>(sc, o, quiet) : run_sequence<3>(sc, o, quiet);
  return sc.dimension == 2 ? run_dimension<2>(sc, o, quiet) : run_dimension<3>(sc, o, quiet);
}

int run_scene(const RunOptions& o) { return run_scene_result(o).exit_code; }

int check_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const scene::Scene sc = scene::load_scene(file, overrides);
  for (const auto& w : sc.warnings) std::cerr << "grit: warning: " << w << "\n";
  std::cout << file.string() << ": ok (" << sc.dimension << "D, " << sc.target.particle_total() << " particles, h/dx "
            << sc.target.model.numerics.smoothing_ratio << ", " << sc.impactors.size() << " impactor(s), rigid backend "
            << sc.rigid_backend << ", scene hash " << sc.hash_hex() << ")\n";
  if (sc.sequence) print_sequence_plan(std::cout, sc);
  return 0;
}

}  // namespace grit::cli
