#include "cli/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <span>
#include <string_view>
#include <type_traits>

#include "cli/output/pack.hpp"
#include "rigid/body_kinematics.hpp"
#include "coupling/stability_monitor.hpp"

namespace grit::cli {

namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void request_stop(int) { stop_requested = 1; }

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

// Every moving impactor leaves the target: its centre of mass moves up.
template <int D>
bool moving_away(const coupling::World<D>& world) {
  for (std::size_t k = 0; k < world.impactor_count(); ++k)
    if (!world.fixed(k) && !(world.linear_velocity(k).y() > 0.0)) return false;
  return true;
}

}  // namespace

StopOnSignal::StopOnSignal() {
  stop_requested = 0;
  previous_int_ = std::signal(SIGINT, request_stop);
  previous_term_ = std::signal(SIGTERM, request_stop);
}

StopOnSignal::~StopOnSignal() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

bool StopOnSignal::requested() { return stop_requested != 0; }

Progress::Progress(double end_time, bool terminal, bool quiet)
    : end_(end_time), terminal_(terminal), quiet_(quiet), start_(clock::now()), last_(start_) {}

void Progress::restart(double end_time, long step, std::string label) {
  end_ = end_time;
  start_ = last_ = clock::now();
  first_step_ = step;
  label_ = std::move(label);
}

void Progress::update(double t, long step, bool force) {
  if (quiet_) return;
  const auto now = clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (!force && since < (terminal_ ? 0.2 : 5.0)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? static_cast<double>(step - first_step_) / wall : 0.0;
  const double frac = std::clamp(t / end_, 0.0, 1.0);
  const double eta = frac > 0 ? wall * (1 - frac) / frac : 0.0;
  const char* label = label_.c_str();
  const char* gap = label_.empty() ? "" : " ";
  if (terminal_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r%s%s[%.*s%*s] t = %9.3f us  step %8ld  %7.0f steps/s  ETA %6.0f s ", label, gap, filled,
                 "##############################", width - filled, "", t * 1e6, step, rate, eta);
  } else {
    std::fprintf(stderr, "grit: %s%st = %.3f us (%.0f%%), step %ld, %.0f steps/s, ETA %.0f s\n", label, gap, t * 1e6,
                 100 * frac, step, rate, eta);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (terminal_ && !quiet_) std::fprintf(stderr, "\n");
}

// Impactor k's surface at its pose, with the rigid motion's velocity v + omega x r at each vertex.
template <int D>
void write_surface(output::Recorder& rec, const coupling::World<D>& world, std::size_t k) {
  const rigid::Shape& shape = world.impactor(k).shape;
  const rigid::Pose pose = world.pose(k);
  const Eigen::Vector3d v = world.linear_velocity(k), omega = world.angular_velocity(k);
  std::vector<double> vertices, velocity;
  std::vector<std::int64_t> cells;
  auto add = [&](const Eigen::Vector3d& body_frame) {
    const Eigen::Vector3d r = pose.orientation * body_frame;
    const Eigen::Vector3d x = pose.position + r, u = v + omega.cross(r);
    for (int d = 0; d < D; ++d) vertices.push_back(x[d]), velocity.push_back(u[d]);
  };
  if constexpr (D == 2) {
    for (const Eigen::Vector2d& p : shape.polygon_vertices()) {
      cells.push_back(static_cast<std::int64_t>(cells.size()));
      add(Eigen::Vector3d(p.x(), p.y(), 0.0));
    }
  } else {
    for (const Eigen::Vector3d& p : shape.mesh_vertices()) add(p);
    for (const auto& t : shape.mesh_triangles())
      for (const auto i : t) cells.push_back(static_cast<std::int64_t>(i));
  }
  rec.write_surface(k, world.impactor(k).name, vertices, cells, velocity,
                    std::span<const double>(omega.data(), 3));
}

template <int D>
void write_frame(output::Recorder& rec, const coupling::World<D>& world, const scene::Scene& sc, const Timeline& at,
                 std::vector<double>& scratch) {
  const auto& p = world.target().particles();
  rec.begin_frame(at.time + world.time(), at.steps + world.steps(), p.size());
  p.for_each_field([&](const sph::FieldInfo& f, const auto& field) {
    const char* name = f.name;
    const bool wanted = std::string_view(name) == "position" ||
                        std::find(sc.output.fields.begin(), sc.output.fields.end(), name) != sc.output.fields.end();
    if (!wanted || field.empty()) return;
    const std::size_t components = flatten(field, scratch);
    rec.write_field(name, scratch, components, f.unit);
  });
  for (std::size_t k = 0; k < world.impactor_count(); ++k) write_surface(rec, world, k);
  rec.end_frame();
}

template <int D>
void write_sample(output::Recorder& rec, const coupling::World<D>& world, const Timeline& at) {
  rec.begin_sample(at.time + world.time());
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
    rec.append_series(base + "kinetic_energy", world.fixed(k) ? 0.0 : rigid::kinetic_energy(world.solver(), world.body(k)),
                      D == 2 ? "J/m" : "J");
    const Eigen::Vector4d q(pose.orientation.w(), pose.orientation.x(), pose.orientation.y(), pose.orientation.z());
    rec.append_series(base + "orientation", std::span<const double>(q.data(), 4), "1 (w, x, y, z)");
  }
  const coupling::EnergyBudget e = world.energy();
  const char* J = D == 2 ? "J/m" : "J";
  for (const auto& line : coupling::EnergyBudget::lines)
    rec.append_series(std::string("energy/") + line.name, e.*line.value, J);
  rec.append_series("energy/balance_error", e.balance_error(), J);
  const sph::TargetEnergy& t = e.target;
  // kinetic, internal and plastic_work are written above under their budget names.
  for (const auto& line : sph::TargetEnergy::lines)
    if (std::string_view(line.name) != "kinetic" && std::string_view(line.name) != "internal" &&
        std::string_view(line.name) != "plastic_work")
      rec.append_series(std::string("energy/") + line.name, t.*line.value, J);
  rec.append_series("energy/constitutive_residual", t.constitutive_residual(), J);
  rec.append_series("energy/numerical_dissipation", e.numerical_dissipation(), J);
  // The coolest particle now (the summary holds the lowest over the run): e < 0 is unphysical.
  const sph::CoolestParticle cool = sph::coolest_particle(world.target().particles(), world.time());
  rec.append_series("target/lowest_specific_internal_energy", cool.specific_internal_energy, "J/kg");
  rec.append_series("contact/pairs", static_cast<double>(world.contact().pairs().size()), "1");
  rec.append_series("contact/deepest_penetration", world.contact().deepest_penetration(), "m");
  rec.append_series("time_step", world.last_time_step(), "s");
  if (at.impact >= 0) rec.append_series("sequence/impact", static_cast<double>(at.impact), "1");
  rec.end_sample();
}

template <int D>
void start_loop(output::Recorder& rec, const coupling::World<D>& world, const scene::Scene& sc, const Timeline& at,
                LoopState& loop, bool first_frame, std::vector<double>& scratch) {
  if (first_frame) write_frame(rec, world, sc, at, scratch);
  write_sample(rec, world, at);
  loop.next_frame_time = sc.output.interval ? *sc.output.interval : std::numeric_limits<double>::infinity();
  loop.next_frame_step = sc.output.every_steps ? *sc.output.every_steps : std::numeric_limits<long>::max();
}

namespace {

// Advances `next` by whole intervals past `now`. Step by step as always (so frame times keep their
// bits), but an interval far below the time step (1e-300 s: it vanished in the sum, and the loop
// never ended) jumps straight to the first multiple after `now`.
void next_frame_after(double& next, double interval, double now) {
  for (int k = 0; next <= now && k < 1000; ++k) next += interval;
  if (next <= now) next = std::max(std::nextafter(now, INFINITY), (std::floor(now / interval) + 1.0) * interval);
}

}  // namespace

template <int D>
LoopEnd step_until_end(coupling::World<D>& world, const scene::Scene& sc, LoopState& loop, output::Recorder& rec,
                       const Timeline& at, Progress& progress, bool checkpoint_at_end,
                       const std::function<void()>& save) {
  // Frames every `interval` seconds, or every `every_steps` steps, or (neither) first and last only.
  const bool by_interval = sc.output.interval.has_value();
  const bool by_steps = sc.output.every_steps.has_value();
  const long sample_every = 10;
  std::vector<double> scratch;
  LoopEnd end;
  end.end_reason = EndReason::time;
  coupling::StabilityMonitor<D> monitor(world, sc.stability);
  // Wall-clock checkpoints (without checkpoint_every_steps): never more often than 50 times what the
  // last one took to write, so they cost under 2% of the run.
  using clock = std::chrono::steady_clock;
  auto last_save = clock::now();
  const auto started = last_save;
  const double wall_before = loop.wall_time;
  const auto keep_wall_time = [&] {
    loop.wall_time = wall_before + std::chrono::duration<double>(clock::now() - started).count();
  };
  double save_seconds = 0.0;
  const double every_seconds = sc.output.checkpoint_every_seconds;
  auto timed_save = [&] {
    const auto start = clock::now();
    keep_wall_time();
    save();
    last_save = clock::now();
    save_seconds = std::chrono::duration<double>(last_save - start).count();
  };
  try {
    while (true) {
      world.step();
      monitor.enforce(world);
      if (world.in_contact()) {
        loop.contact_seen = true;
        loop.quiet_steps = 0;
        loop.end_time = std::numeric_limits<double>::quiet_NaN();
      } else if (loop.contact_seen && ++loop.quiet_steps >= sc.end.contact_free_steps && sc.end.after_contact &&
                 std::isnan(loop.end_time) && (!sc.end.moving_away || moving_away(world))) {
        loop.end_time = world.time() + *sc.end.after_contact;
      }
      const bool frame_due = world.time() >= loop.next_frame_time || world.steps() >= loop.next_frame_step;
      bool done = false;
      if (sc.end.time && world.time() >= *sc.end.time) done = true, end.end_reason = EndReason::time;
      if (!std::isnan(loop.end_time) && world.time() >= loop.end_time) done = true, end.end_reason = EndReason::after_contact;
      if (!done && world.time() >= sc.end.max_time) done = true, end.end_reason = EndReason::max_time;
      if (!done && StopOnSignal::requested()) done = true, end.end_reason = EndReason::interrupted;
      if (frame_due || done) {
        write_frame(rec, world, sc, at, scratch);
        loop.extra_frame = !frame_due;
        if (by_interval)
          next_frame_after(loop.next_frame_time, *sc.output.interval, world.time());
        if (by_steps) loop.next_frame_step = world.steps() + *sc.output.every_steps;
      }
      const bool sample_due = frame_due || world.steps() % sample_every == 0;
      if (sample_due || done) {
        write_sample(rec, world, at);
        loop.extra_sample = !sample_due;
      }
      const bool periodic =
          sc.output.checkpoint_every_steps
              ? world.steps() % *sc.output.checkpoint_every_steps == 0
              : every_seconds > 0.0 && std::chrono::duration<double>(clock::now() - last_save).count() >=
                                           std::max(every_seconds, 50.0 * save_seconds);
      if (periodic || (done && (checkpoint_at_end || end.end_reason == EndReason::interrupted))) {
        timed_save();
        end.last_checkpoint_step = world.steps();
      }
      progress.update(world.time(), world.steps(), done);
      if (done) break;
    }
  } catch (const std::exception& e) {
    // Keep what was written: every committed frame and sample stays readable; add the state reached.
    end.failure = e.what();
    end.end_reason = EndReason::error;
    try {
      write_frame(rec, world, sc, at, scratch);
    } catch (...) {
    }
  }
  keep_wall_time();
  return end;
}

template void write_frame<2>(output::Recorder&, const coupling::World<2>&, const scene::Scene&, const Timeline&,
                             std::vector<double>&);
template void write_frame<3>(output::Recorder&, const coupling::World<3>&, const scene::Scene&, const Timeline&,
                             std::vector<double>&);
template void write_sample<2>(output::Recorder&, const coupling::World<2>&, const Timeline&);
template void write_sample<3>(output::Recorder&, const coupling::World<3>&, const Timeline&);
template void start_loop<2>(output::Recorder&, const coupling::World<2>&, const scene::Scene&, const Timeline&,
                            LoopState&, bool, std::vector<double>&);
template void start_loop<3>(output::Recorder&, const coupling::World<3>&, const scene::Scene&, const Timeline&,
                            LoopState&, bool, std::vector<double>&);
template LoopEnd step_until_end<2>(coupling::World<2>&, const scene::Scene&, LoopState&, output::Recorder&,
                                   const Timeline&, Progress&, bool, const std::function<void()>&);
template LoopEnd step_until_end<3>(coupling::World<3>&, const scene::Scene&, LoopState&, output::Recorder&,
                                   const Timeline&, Progress&, bool, const std::function<void()>&);

}  // namespace grit::cli
