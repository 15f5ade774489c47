#pragma once
// The stepping loop of `grit run`, shared by a single run (run.cpp) and by the impacts of a
// sequence (cli/sequence/): step the world until its end condition, a stop request or an error,
// writing frames, time-series samples and checkpoints on the way.
#include <chrono>
#include <csignal>
#include <functional>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "bytes/byte_stream.hpp"
#include "cli/end_reason.hpp"
#include "cli/output/recorder.hpp"
#include "cli/scene/scene.hpp"
#include "coupling/world.hpp"
#include "sph/erosion.hpp"

namespace grit::cli {

// What the loop must carry over a restart, besides the world (member by member in checkpoints).
struct LoopState {
  std::uint64_t scene_hash = 0;
  double next_frame_time = 0.0;  // s of world time
  long next_frame_step = 0;      // world steps
  bool contact_seen = false;
  int quiet_steps = 0;
  double end_time = std::numeric_limits<double>::quiet_NaN();  // set once contact has ended
  // The last frame and sample were written off schedule, only because the run stopped: a restart
  // from the checkpoint taken then drops them (output::Recorder::ResumePoint).
  bool extra_frame = false, extra_sample = false;
  // s of wall-clock time spent stepping this loop, by every process that ran it: a run resumed from
  // a checkpoint goes on from the time the checkpoint was taken at (step_until_end keeps it).
  double wall_time = 0.0;

  // Every member by name, in checkpoint order: the checkpoint writes and reads these, value by value
  // (no raw struct bytes, no padding); a member added here is saved with it.
  template <class State, class F>
  static void for_each_field(State& s, F&& f) {
    f("scene_hash", s.scene_hash);
    f("next_frame_time", s.next_frame_time);
    f("next_frame_step", s.next_frame_step);
    f("contact_seen", s.contact_seen);
    f("quiet_steps", s.quiet_steps);
    f("end_time", s.end_time);
    f("extra_frame", s.extra_frame);
    f("extra_sample", s.extra_sample);
    f("wall_time", s.wall_time);
  }
  void write(bytes::ByteWriter& out) const { bytes::write_members(out, *this); }
  static LoopState read(bytes::ByteReader& in) { return bytes::read_members<LoopState>(in, "the loop state"); }
};

// Where a world's clock starts in the output: frames and samples are written at `time` + world
// time and `steps` + world steps, so that a sequence's impacts follow one another in one result.
struct Timeline {
  double time = 0.0;  // s
  long steps = 0;
  int impact = -1;    // >= 0: the impact of a sequence, also written as the series sequence/impact
};

// Ctrl-C and SIGTERM while alive: the loop finishes its step, writes a frame and a checkpoint, and
// ends with "interrupted". The previous handlers come back on destruction.
class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  static bool requested();

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

class Progress {
 public:
  Progress(double end_time, bool terminal, bool quiet);
  void update(double t, long step, bool force = false);
  void start_at(long step) { first_step_ = step; }
  void restart(double end_time, long step, std::string label);  // a sequence's next impact
  void finish();

 private:
  using clock = std::chrono::steady_clock;
  double end_;
  bool terminal_, quiet_;
  clock::time_point start_, last_;
  long first_step_ = 0;
  std::string label_;
};

template <int D>
void write_frame(output::Recorder& rec, const coupling::World<D>& world, const scene::Scene& sc, const Timeline& at,
                 std::vector<double>& scratch);
template <int D>
void write_sample(output::Recorder& rec, const coupling::World<D>& world, const Timeline& at);

// The first frame and sample of a world that starts now (first_frame: also the frame), and the
// loop's frame schedule from here.
template <int D>
void start_loop(output::Recorder& rec, const coupling::World<D>& world, const scene::Scene& sc, const Timeline& at,
                LoopState& loop, bool first_frame, std::vector<double>& scratch);

struct LoopEnd {
  EndReason end_reason = EndReason::time;
  std::string failure;     // the error's text (EndReason::error only)
  long last_checkpoint_step = -1;  // world steps at the last checkpoint written, -1: none
};

// Steps until the end condition of sc.end (world time), a stop request or an error. Calls `save`
// to write a checkpoint every output.checkpoint_every_steps steps (without them, every
// output.checkpoint_every_seconds of wall time, at least 50 times the last write's duration), at an
// interruption, and at the natural end when checkpoint_at_end. An error is caught: the state reached is written as a last
// frame and the error is returned as `failure`. loop.wall_time grows by the time spent here, and holds
// it up to the moment of each checkpoint when `save` is called.
template <int D>
LoopEnd step_until_end(coupling::World<D>& world, const scene::Scene& sc, LoopState& loop, output::Recorder& rec,
                       const Timeline& at, Progress& progress, bool checkpoint_at_end,
                       const std::function<void()>& save);

}  // namespace grit::cli
