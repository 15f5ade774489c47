// grit run / grit check: a scene from a TOML file through the coupled world, with HDF5/XDMF
// output, checkpoints, restart, a progress display and summary.json.
#include <omp.h>
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <numbers>

#include "cli/output/checkpoint.hpp"
#include "cli/output/pack.hpp"
#include "cli/output/recorder.hpp"
#include "cli/scene/scene.hpp"
#include "cli/scene/world_builder.hpp"
#include "coupling/stability_monitor.hpp"
#include "commands.hpp"
#include "coupling/world.hpp"
#include "rigid/body_kinematics.hpp"
#include "sph/erosion.hpp"
#include "summary.hpp"

namespace grit::cli {

namespace {

constexpr std::uint64_t checkpoint_magic = 0x31504b4354495247ull;  // "GRITCKP1"

// Ctrl-C or SIGTERM: the loop finishes its step, writes a frame, a checkpoint and the summary.
volatile std::sig_atomic_t stop_requested = 0;
extern "C" void request_stop(int) { stop_requested = 1; }

// What the run loop itself must carry over a restart, besides the world.
struct LoopState {
  std::uint64_t scene_hash = 0;
  double next_frame_time = 0.0;
  long next_frame_step = 0;
  bool contact_seen = false;
  int quiet_steps = 0;
  double end_time = std::numeric_limits<double>::quiet_NaN();  // set once contact has ended
};

// Flattens one particle field (scalars, vectors, tensors) into doubles; returns the components.
template <class A>
std::size_t flatten(const A& field, std::vector<double>& out) {
  using T = typename A::value_type;
  out.clear();
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    for (const T& v : field) out.push_back(static_cast<double>(v));
    return 1;
  } else {
    output::pack_row_major(field, out);
    return output::components_of<T>();
  }
}

template <int D>
void write_frame(output::Recorder& rec, const coupling::World<D>& world, const scene::Scene& sc,
                 std::vector<double>& scratch) {
  const auto& p = world.target().particles();
  rec.begin_frame(world.time(), world.steps(), p.size());
  p.for_each_field([&](const char* name, const char* unit, const auto& field) {
    const bool wanted = std::string_view(name) == "position" ||
                        std::find(sc.output.fields.begin(), sc.output.fields.end(), name) != sc.output.fields.end();
    if (!wanted || field.empty()) return;
    const std::size_t components = flatten(field, scratch);
    rec.write_field(name, scratch, components, unit);
  });
  rec.end_frame();
}

template <int D>
void write_sample(output::Recorder& rec, const coupling::World<D>& world) {
  rec.begin_sample(world.time());
  for (std::size_t k = 0; k < world.impactor_count(); ++k) {
    const std::string base = "impactor_" + std::to_string(k) + "/";
    const auto pose = world.pose(k);
    auto put = [&](const std::string& name, const Eigen::Vector3d& v, const char* unit) {
      rec.append_series(base + name, std::span<const double>(v.data(), 3), unit);
    };
    put("position", pose.position, "m");
    put("velocity", world.linear_velocity(k), "m/s");
    put("angular_velocity", world.angular_velocity(k), "rad/s");
    put("force", world.contact().loads()[k].force, D == 2 ? "N/m" : "N");
    put("torque", world.contact().loads()[k].torque, D == 2 ? "N m/m" : "N m");
    const Eigen::Vector4d q(pose.orientation.w(), pose.orientation.x(), pose.orientation.y(), pose.orientation.z());
    rec.append_series(base + "orientation", std::span<const double>(q.data(), 4), "1 (w, x, y, z)");
  }
  const coupling::EnergyBudget e = world.energy();
  const char* J = D == 2 ? "J/m" : "J";
  rec.append_series("energy/impactor_translational", e.impactor_translational, J);
  rec.append_series("energy/impactor_rotational", e.impactor_rotational, J);
  rec.append_series("energy/target_kinetic", e.target_kinetic, J);
  rec.append_series("energy/target_internal", e.target_internal, J);
  rec.append_series("energy/plastic_work", e.plastic_work, J);
  rec.append_series("energy/contact_work", e.contact_work, J);
  rec.append_series("energy/contact_spring", e.contact_spring, J);
  rec.append_series("energy/damping_loss", e.damping_loss, J);
  rec.append_series("energy/friction_loss", e.friction_loss, J);
  rec.append_series("energy/gravity_work", e.gravity_work, J);
  rec.append_series("energy/collision_loss", e.collision_loss, J);
  rec.append_series("energy/balance_error", e.balance_error(), J);
  rec.append_series("contact/pairs", static_cast<double>(world.contact().pairs().size()), "1");
  rec.append_series("contact/deepest_penetration", world.contact().deepest_penetration(), "m");
  rec.append_series("time_step", world.last_time_step(), "s");
  rec.end_sample();
}

std::vector<std::byte> checkpoint_payload(const LoopState& loop, const std::vector<std::uint8_t>& world) {
  sph::ByteWriter out;
  out.value(checkpoint_magic);
  out.value(loop);
  out.array(world);
  const auto& b = out.bytes();
  return {reinterpret_cast<const std::byte*>(b.data()), reinterpret_cast<const std::byte*>(b.data()) + b.size()};
}

class Progress {
 public:
  Progress(double end_time, bool terminal, bool quiet)
      : end_(end_time), terminal_(terminal), quiet_(quiet), start_(clock::now()), last_(start_) {}
  void update(double t, long step, bool force = false) {
    if (quiet_) return;
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (terminal_ ? 0.2 : 5.0)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0 ? static_cast<double>(step - first_step_) / wall : 0.0;
    const double frac = std::clamp(t / end_, 0.0, 1.0);
    const double eta = frac > 0 ? wall * (1 - frac) / frac : 0.0;
    if (terminal_) {
      const int width = 30, filled = static_cast<int>(frac * width);
      std::fprintf(stderr, "\r[%.*s%*s] t = %9.3f us  step %8ld  %7.0f steps/s  ETA %6.0f s ", filled,
                   "##############################", width - filled, "", t * 1e6, step, rate, eta);
    } else {
      std::fprintf(stderr, "grit: t = %.3f us (%.0f%%), step %ld, %.0f steps/s, ETA %.0f s\n", t * 1e6, 100 * frac,
                   step, rate, eta);
    }
    std::fflush(stderr);
  }
  void start_at(long step) { first_step_ = step; }
  void finish() {
    if (terminal_ && !quiet_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  double end_;
  bool terminal_, quiet_;
  clock::time_point start_, last_;
  long first_step_ = 0;
};

template <int D>
RunResult run_dimension(const scene::Scene& sc, const RunOptions& o, bool quiet) {
  const std::unique_ptr<coupling::World<D>> built = scene::build_world<D>(sc);
  coupling::World<D>& world = *built;
  const sph::Array<sph::Vec<D>> original = world.target().particles().position;
  std::vector<Eigen::Vector3d> initial_velocity;
  for (const auto& s : sc.impactors) initial_velocity.push_back(s.velocity);

  LoopState loop;
  loop.scene_hash = sc.hash;
  const std::filesystem::path checkpoint_path = o.out / "checkpoint.grit";
  if (o.restart) {
    const std::vector<std::byte> bytes = output::read_checkpoint(*o.restart);
    sph::ByteReader in({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
    if (in.value<std::uint64_t>() != checkpoint_magic)
      throw std::runtime_error(o.restart->string() + ": not a grit run checkpoint");
    const LoopState saved = in.value<LoopState>();
    if (saved.scene_hash != sc.hash)
      throw std::runtime_error(o.restart->string() + ": written for another scene (hash " +
                               std::to_string(saved.scene_hash) + ", this scene " + sc.hash_hex() + ")");
    std::vector<std::uint8_t> state;
    in.array(state);
    world.restore_state(state);
    loop = saved;
  }
  output::Recorder rec = o.restart ? output::Recorder::resume(o.out, D, world.time()) : output::Recorder::create(o.out, D);
  rec.set_attribute("grit_version", GRIT_VERSION);
  rec.set_attribute("scene", sc.file.string());
  rec.set_attribute("scene_hash", sc.hash_hex());
  rec.set_attribute("rigid_backend", sc.rigid_backend);
  const std::vector<std::string> active = sc.target.model.effects.active();
  rec.set_attribute("active_effects", std::span<const std::string>(active));
  rec.set_attribute("particle_spacing", sc.target.resolution);

  const double end_time = sc.end.time ? *sc.end.time : sc.end.max_time;
  // Frames every `interval` seconds, or every `every_steps` steps, or (neither) first and last only.
  const bool by_interval = sc.output.interval.has_value();
  const bool by_steps = sc.output.every_steps.has_value();
  std::vector<double> scratch;
  if (!o.restart) {
    write_frame(rec, world, sc, scratch);
    write_sample(rec, world);
    loop.next_frame_time = by_interval ? *sc.output.interval : std::numeric_limits<double>::infinity();
    loop.next_frame_step = by_steps ? *sc.output.every_steps : std::numeric_limits<long>::max();
  }
  const long sample_every = 10;
  Progress progress(end_time, isatty(STDERR_FILENO) != 0, quiet);
  progress.start_at(world.steps());
  const auto wall0 = std::chrono::steady_clock::now();
  std::string end_reason = "end.time";
  std::string failure;
  long last_checkpoint_step = -1;
  stop_requested = 0;
  auto previous_int = std::signal(SIGINT, request_stop);
  auto previous_term = std::signal(SIGTERM, request_stop);
  coupling::StabilityMonitor<D> monitor(world, sc.stability);
  try {
    while (true) {
      world.step();
      monitor.enforce(world);
      if (world.in_contact()) {
        loop.contact_seen = true;
        loop.quiet_steps = 0;
        loop.end_time = std::numeric_limits<double>::quiet_NaN();
      } else if (loop.contact_seen && ++loop.quiet_steps == sc.end.contact_free_steps && sc.end.after_contact) {
        loop.end_time = world.time() + *sc.end.after_contact;
      }
      const bool frame_due = world.time() >= loop.next_frame_time || world.steps() >= loop.next_frame_step;
      bool done = false;
      if (sc.end.time && world.time() >= *sc.end.time) done = true, end_reason = "end.time";
      if (!std::isnan(loop.end_time) && world.time() >= loop.end_time) done = true, end_reason = "end.after_contact";
      if (!done && world.time() >= sc.end.max_time) done = true, end_reason = "end.max_time";
      if (!done && stop_requested) done = true, end_reason = "interrupted";
      if (frame_due || done) {
        write_frame(rec, world, sc, scratch);
        if (by_interval)
          while (loop.next_frame_time <= world.time()) loop.next_frame_time += *sc.output.interval;
        if (by_steps) loop.next_frame_step = world.steps() + *sc.output.every_steps;
      }
      if (frame_due || done || world.steps() % sample_every == 0) write_sample(rec, world);
      if (done || (sc.output.checkpoint_every_steps && world.steps() % *sc.output.checkpoint_every_steps == 0)) {
        output::write_checkpoint(checkpoint_path, checkpoint_payload(loop, world.save_state()));
        last_checkpoint_step = world.steps();
      }
      progress.update(world.time(), world.steps(), done);
      if (done) break;
    }
  } catch (const std::exception& e) {
    // Keep what was written: every committed frame and sample stays readable; add the state reached.
    failure = e.what();
    end_reason = "error";
    try {
      write_frame(rec, world, sc, scratch);
    } catch (...) {
    }
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  rec.close();

  const double dx = sc.target.resolution;
  const sph::Erosion erosion = sph::find_erosion(world.target().particles(), 1.5 * dx, sc.target.body_particles);
  const sph::CraterProfile crater = sph::crater_profile(world.target().particles(), erosion.attached, original, dx);
  const Summary summary = summarise(sc, world, initial_velocity, erosion, crater, wall, end_reason, failure);
  write_summary(o.out / "summary.json", summary);
  if (!quiet) print_summary(std::cout, summary);
  if (!failure.empty()) {
    std::cerr << "grit: the run stopped at t = " << world.time() << " s, step " << world.steps() << ": " << failure
              << "\n  every frame written so far, and the state reached, are in " << (o.out / "result.h5").string()
              << "\n  last good checkpoint: "
              << (last_checkpoint_step >= 0 ? checkpoint_path.string() + " (step " + std::to_string(last_checkpoint_step) + ")"
                                           : std::string("none written (set output.checkpoint_every_steps)"))
              << "\n";
    return {2, summary};
  }
  if (end_reason == "interrupted") {
    std::cerr << "grit: interrupted at step " << world.steps() << "; continue with --restart " << checkpoint_path.string()
              << "\n";
    return {130, summary};
  }
  return {0, summary};
}

}  // namespace

RunResult run_scene_result(const RunOptions& o, bool quiet) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const scene::Scene sc = scene::load_scene(o.scene, o.overrides);
  for (const auto& w : sc.warnings) std::cerr << "grit: warning: " << w << "\n";
  return sc.dimension == 2 ? run_dimension<2>(sc, o, quiet) : run_dimension<3>(sc, o, quiet);
}

int run_scene(const RunOptions& o) { return run_scene_result(o).exit_code; }

int check_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  const scene::Scene sc = scene::load_scene(file, overrides);
  for (const auto& w : sc.warnings) std::cerr << "grit: warning: " << w << "\n";
  std::cout << file.string() << ": ok (" << sc.dimension << "D, " << sc.target.particle_total() << " particles, "
            << sc.impactors.size() << " impactor(s), rigid backend " << sc.rigid_backend << ", scene hash "
            << sc.hash_hex() << ")\n";
  return 0;
}

}  // namespace grit::cli
