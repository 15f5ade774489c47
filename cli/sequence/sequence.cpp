#include "cli/sequence/sequence.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>

#include "cli/output/checkpoint.hpp"
#include "cli/output/recorder.hpp"
#include "cli/run_end.hpp"
#include "cli/run_loop.hpp"
#include "cli/scene/target_builder.hpp"
#include "cli/scene/world_builder.hpp"
#include "cli/sequence/carry.hpp"
#include "cli/sequence/launch.hpp"
#include "cli/sequence/table.hpp"
#include "bytes/byte_stream.hpp"
#include "sph/erosion.hpp"
#include "sph/particle_state.hpp"

namespace grit::cli {

namespace {

constexpr std::uint64_t sequence_magic = 0x3551455354495247ull;  // "GRITSEQ5": with the stage times of the impacts ended
constexpr std::uint64_t sequence_magic_v4 = 0x3451455354495247ull;  // "GRITSEQ4": clock, rows and LoopState by their field lists
constexpr std::uint64_t sequence_magic_v3 = 0x3351455354495247ull;  // "GRITSEQ3": clock and rows as raw struct bytes
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

template <int D>
class SequenceRun {
 public:
  SequenceRun(const scene::Scene& sc, const RunOptions& o, bool quiet)
      : sc_(sc), o_(o), quiet_(quiet), seq_(*sc.sequence), dx_(sc.target.resolution),
        checkpoint_path_(o.out / "checkpoint.grit") {
    // The undeformed lattice: the crater's reference.
    sph::Particles<D> initial = scene::build_target_particles<D>(sc);
    original_ = OriginalLattice<D>(initial);
    const sph::CraterProfile flat =
        sph::crater_profile(initial, std::vector<bool>(initial.size(), true), original_.of(initial), dx_);
    profiles_.x_min = flat.x_min;
    profiles_.bin_width = flat.bin_width;
    profiles_.original_surface = flat.original_surface;
    if (o.restart) {
      restore(*o.restart);
    } else {
      clock_.initial_mass = sph::total_mass(initial, scratch_);
      clock_.initial_particles = static_cast<std::int64_t>(initial.size());
      profiles_.rows.push_back(flat.surface);
      launch(0, std::move(initial));
    }
  }

  RunResult run();

 private:
  // The profile on the bins of the undeformed target (they shift if an edge column was eroded).
  std::vector<double> on_original_bins(const sph::CraterProfile& c) const {
    std::vector<double> row(profiles_.rows.front().size(), nan);
    const long offset = std::lround((c.x_min - profiles_.x_min) / profiles_.bin_width);
    for (std::size_t j = 0; j < c.surface.size(); ++j) {
      const long to = static_cast<long>(j) + offset;
      if (to >= 0 && to < static_cast<long>(row.size())) row[static_cast<std::size_t>(to)] = c.surface[j];
    }
    return row;
  }

  // The scene's impactor as impact k launches it.
  scene::ImpactorSpec launched(std::size_t k, double centre_y) const {
    scene::ImpactorSpec imp = sc_.impactors[0];
    const scene::PlannedImpact& p = seq_.impacts[k];
    imp.position = Eigen::Vector3d(p.x, centre_y, D == 3 ? p.z : 0.0);
    imp.orientation = p.orientation;
    imp.velocity = p.velocity;
    if (D == 2) imp.theta_deg = p.theta_deg;
    if (imp.speed) {
      imp.speed = p.speed;
      imp.impact_angle_deg = p.impact_angle_deg;
    }
    return imp;
  }

  // Impact k starts: the impactor placed over the carried target, a new world from them.
  void launch(std::size_t k, sph::Particles<D> particles) {
    const scene::PlannedImpact& p = seq_.impacts[k];
    const Launch l = launch_height<D>(*sc_.impactors[0].shape, p.orientation, p.x, p.z, particles, dx_,
                                      *sc_.impactors[0].gap);
    clock_.impact = static_cast<std::int64_t>(k);
    clock_.launch_y = l.centre_y;
    clock_.surface_y = l.surface_y;
    build(k, std::move(particles));
    // As the target holds them: with the fields of every effect allocated.
    launch_particles_ = world_->target().particles();
    clock_.launch_plastic_work = world_->target().plastic_work();
    loop_ = LoopState{};
    loop_.scene_hash = sc_.hash;
  }

  void build(std::size_t k, sph::Particles<D> particles) {
    spec_ = launched(k, clock_.launch_y);
    world_ = scene::build_world<D>(sc_, std::move(particles), std::span<const scene::ImpactorSpec>(&spec_, 1));
  }

  void save(bool complete) const {
    bytes::ByteWriter out;
    out.value(sequence_magic);
    out.value(sc_.hash);
    bytes::write_members(out, clock_);
    out.value<std::uint64_t>(rows_.size());
    for (const SequenceRow& row : rows_) bytes::write_members(out, row);
    out.value<std::uint64_t>(profiles_.rows.size());
    for (const auto& row : profiles_.rows) out.array(row);
    out.value<std::uint64_t>(stage_seconds_.size());
    for (const auto& [name, seconds] : stage_seconds_) out.text(name), out.value(seconds);
    out.value<std::uint8_t>(complete ? 1 : 0);
    if (!complete) {
      sph::write_fields(out, launch_particles_);
      write_loop_and_world(out, loop_, *world_);
    }
    write_checkpoint_file(checkpoint_path_, out);
  }

  void restore(const std::filesystem::path& file) {
    const std::string origin = file.string();
    const std::vector<std::byte> bytes = output::read_checkpoint(file);
    bytes::ByteReader in({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
    const auto magic = in.value<std::uint64_t>();
    if (magic == sequence_magic_v3)
      throw std::runtime_error(origin + ": a sequence checkpoint of an older grit (format 3, rows as raw bytes): "
                                        "rerun the sequence from the start");
    if (magic == sequence_magic_v4)
      throw std::runtime_error(origin + ": a sequence checkpoint of an older grit (format 4, without the stage "
                                        "times): rerun the sequence from the start");
    if (magic != sequence_magic)
      throw std::runtime_error(origin + ": not a checkpoint of a grit sequence (this scene has [sequence])");
    check_scene_hash(origin, in.value<std::uint64_t>(), sc_);
    clock_ = bytes::read_members<SequenceClock>(in, "the sequence clock");
    const auto row_count = in.value<std::uint64_t>();
    if (row_count > seq_.impacts.size())
      throw std::runtime_error(origin + ": the sequence's state is damaged (" + std::to_string(row_count) +
                               " impacts measured of " + std::to_string(seq_.impacts.size()) + ")");
    rows_.clear();
    for (std::uint64_t k = 0; k < row_count; ++k) rows_.push_back(bytes::read_members<SequenceRow>(in, "a sequence row"));
    const auto profile_count = in.value<std::uint64_t>();
    profiles_.rows.assign(profile_count, {});
    for (auto& row : profiles_.rows) in.array(row);
    stage_seconds_.clear();
    const auto stage_count = in.value<std::uint64_t>();
    if (stage_count > sph::kStageCount)
      throw std::runtime_error(origin + ": the sequence's state is damaged (" + std::to_string(stage_count) + " stages)");
    for (std::uint64_t k = 0; k < stage_count; ++k) {
      std::string name = in.text();
      stage_seconds_[name] = in.value<double>();
    }
    const bool complete = in.value<std::uint8_t>() != 0;
    if (complete)
      throw std::runtime_error(origin + ": the sequence is complete (" + std::to_string(clock_.impact) +
                               " impacts): nothing to continue");
    if (clock_.impact < 0 || clock_.impact >= static_cast<std::int64_t>(seq_.impacts.size()) ||
        profiles_.rows.size() != rows_.size() + 1)
      throw std::runtime_error(origin + ": the sequence's state is damaged (impact " + std::to_string(clock_.impact) +
                               " of " + std::to_string(seq_.impacts.size()) + ")");
    launch_particles_ = {};
    sph::read_fields(in, launch_particles_, origin);
    build(static_cast<std::size_t>(clock_.impact), launch_particles_);
    loop_ = read_loop_and_world(in, *world_, origin, sc_);
    if (!in.done()) throw std::runtime_error(origin + ": trailing bytes after the sequence's state");
  }

  void write_table() const {
    const std::vector<output::TableAttribute> attributes = {
        {"format", std::string("grit-sequence")},
        {"format_version", std::int64_t{1}},
        {"grit_version", std::string(GRIT_VERSION)},
        {"scene", sc_.file.string()},
        {"scene_hash", sc_.hash_hex()},
        {"impacts_planned", static_cast<std::int64_t>(seq_.impacts.size())},
        {"impacts_in_table", static_cast<std::int64_t>(rows_.size())},
        {"seed", static_cast<std::int64_t>(seq_.seed)},
        {"initial_target_mass", clock_.initial_mass},
    };
    write_sequence_table(o_.out, rows_, profiles_, D, attributes);
  }

  // The row of the impact just ended (world_ at its end); the carried target follows in finish_row.
  SequenceRow measure(const Summary& s, const sph::Erosion& erosion, const LoopEnd& end, double wall) const {
    const scene::PlannedImpact& p = seq_.impacts[static_cast<std::size_t>(clock_.impact)];
    SequenceRow r;
    r.impact = clock_.impact + 1;
    r.x = p.x;
    r.z = D == 3 ? p.z : 0.0;
    r.theta_deg = D == 2 ? p.theta_deg : nan;
    r.orientation = {spec_.orientation.w(), spec_.orientation.x(), spec_.orientation.y(), spec_.orientation.z()};
    r.speed = p.speed;
    r.impact_angle_deg = p.impact_angle_deg;
    r.launch_y = clock_.launch_y;
    r.surface_y = clock_.surface_y;
    const ImpactorSummary& m = s.impactors.front();
    for (int c = 0; c < 3; ++c) {
      r.rebound_velocity[static_cast<std::size_t>(c)] = m.rebound_velocity[c];
      r.angular_velocity[static_cast<std::size_t>(c)] = m.angular_velocity[c];
    }
    r.rebound_speed = m.rebound_speed;
    r.rebound_angle_deg = m.rebound_angle_deg;
    r.restitution = m.restitution;
    r.crater_depth = s.crater.depth;
    r.crater_length = s.crater.length;
    r.crater_lip_height = s.crater.lip_height;
    r.crater_area = s.crater.area;
    r.eroded_mass = erosion.eroded_mass;
    r.eroded_particles = static_cast<std::int64_t>(erosion.eroded_particles);
    r.plastic_work = world_->energy().plastic_work - clock_.launch_plastic_work;
    const auto& strain = world_->target().particles().plastic_strain;
    r.max_plastic_strain = strain.empty() ? 0.0 : *std::max_element(strain.begin(), strain.end());
    const sph::CoolestParticle cool = coolest_on_sequence_clock();
    r.lowest_specific_internal_energy = cool.specific_internal_energy;
    r.coolest_particle = cool.id;
    r.coolest_time = cool.time;
    r.end_code = static_cast<std::int32_t>(end.end_reason);
    r.steps = world_->steps();
    r.simulated_time = world_->time();
    r.end_time = clock_.time + world_->time();
    r.wall_time = wall;
    return r;
  }

  // The coolest particle of the impact in progress, its time on the sequence's clock.
  sph::CoolestParticle coolest_on_sequence_clock() const {
    sph::CoolestParticle c = world_->target().coolest();
    c.time += clock_.time;
    return c;
  }

  // The coolest particle over the impacts ended and, when it stopped inside one, that one.
  sph::CoolestParticle coolest_of_sequence(bool inside) const {
    sph::CoolestParticle c;
    for (const SequenceRow& r : rows_) {
      const sph::CoolestParticle row{r.lowest_specific_internal_energy, static_cast<std::uint32_t>(r.coolest_particle),
                                     r.coolest_time};
      if (row.cooler_than(c)) c = row;
    }
    if (inside)
      if (const sph::CoolestParticle now = coolest_on_sequence_clock(); now.cooler_than(c)) c = now;
    return c;
  }

  // The impact in progress's world measured as grit run measures its own: the scene with the
  // impactor as this impact launched it.
  Measurement measure_impact(double wall, const LoopEnd& end) const {
    scene::Scene one = sc_;
    one.impactors = {spec_};
    return measure_end(one, *world_, original_, wall, end);
  }

  void add_stage_seconds() {
    for (const auto& e : world_->target().timers().entries()) stage_seconds_[e.name] += e.seconds;
  }

  const scene::Scene& sc_;
  const RunOptions& o_;
  bool quiet_;
  const scene::SequenceSpec& seq_;
  double dx_;
  std::filesystem::path checkpoint_path_;
  OriginalLattice<D> original_;
  SequenceClock clock_;
  std::vector<SequenceRow> rows_;
  SurfaceProfiles profiles_;
  sph::Particles<D> launch_particles_;  // the target at the launch of the impact in progress
  scene::ImpactorSpec spec_;            // the impactor of the impact in progress
  std::unique_ptr<coupling::World<D>> world_;
  LoopState loop_;
  std::vector<double> scratch_;  // of the sums over particles
  std::map<std::string, double> stage_seconds_;  // summed over the impacts ended, across restarts
  Summary last_;                                 // of the last impact that ended
  std::size_t final_particles_ = 0;              // the target after it
  double final_mass_ = 0.0;
};

template <int D>
RunResult SequenceRun<D>::run() {
  const std::size_t impacts = seq_.impacts.size();
  const bool resumed = o_.restart.has_value();
  output::Recorder rec =
      resumed ? output::Recorder::resume(o_.out, D, {clock_.time + world_->time(), !loop_.extra_frame, !loop_.extra_sample})
              : output::Recorder::create(o_.out, D);
  write_run_attributes(rec, sc_);
  rec.set_attribute("sequence_impacts", static_cast<std::int64_t>(impacts));
  std::vector<double> scratch;
  if (!resumed) start_loop(rec, *world_, sc_, Timeline{0.0, 0, 1}, loop_, true, scratch);
  write_table();

  const double end_time = sc_.end.time ? *sc_.end.time : sc_.end.max_time;
  Progress progress(end_time, isatty(STDERR_FILENO) != 0, quiet_);
  LoopEnd end;
  bool inside = false;  // stopped inside an impact (interrupted): world_ holds its state
  {
    const StopOnSignal stop;
    for (std::size_t k = static_cast<std::size_t>(clock_.impact); k < impacts; ++k) {
      const Timeline at{clock_.time, static_cast<long>(clock_.steps), static_cast<int>(k + 1)};
      progress.restart(end_time, world_->steps(),
                       "impact " + std::to_string(k + 1) + "/" + std::to_string(impacts));
      end = step_until_end(*world_, sc_, loop_, rec, at, progress, false, [&] { save(false); });
      const double wall = loop_.wall_time;  // of this impact, across restarts
      add_stage_seconds();
      if (end.end_reason == EndReason::interrupted) {
        inside = true;
        break;
      }
      // The impact has ended (or failed): measure it, then carry the target over.
      const Measurement m = measure_impact(wall, end);
      last_ = m.summary;
      SequenceRow row = measure(last_, m.erosion, end, wall);
      sph::Particles<D> carried = world_->target().particles();
      const Carried c = carry_over<D>(carried, m.erosion.attached,
                                        {seq_.cool_between_impacts, sc_.target.initial_temperature,
                                         &world_->target().model().material});
      clock_.eroded_mass += c.removed_mass;
      clock_.eroded_particles += static_cast<std::int64_t>(c.removed);
      clock_.plastic_work += row.plastic_work;
      clock_.time += world_->time();
      clock_.steps += world_->steps();
      clock_.resting_steps += world_->resting_steps();
      row.cumulative_eroded_mass = clock_.eroded_mass;
      row.cumulative_eroded_particles = clock_.eroded_particles;
      row.target_mass = sph::total_mass(carried, scratch_);
      row.target_particles = static_cast<std::int64_t>(carried.size());
      rows_.push_back(row);
      profiles_.rows.push_back(on_original_bins(m.crater));
      write_table();
      final_particles_ = carried.size();
      final_mass_ = row.target_mass;
      if (end.end_reason == EndReason::error) break;
      if (k + 1 < impacts) {
        launch(k + 1, std::move(carried));
        start_loop(rec, *world_, sc_, Timeline{clock_.time, static_cast<long>(clock_.steps), static_cast<int>(k + 2)},
                   loop_, false, scratch);
        save(false);
      } else {
        clock_.impact = static_cast<std::int64_t>(impacts);
        save(true);
      }
    }
  }
  progress.finish();
  // The stepping's wall time, across restarts: the impacts ended (their rows') and the one stopped inside.
  double wall = inside ? loop_.wall_time : 0.0;
  for (const SequenceRow& row : rows_) wall += row.wall_time;
  rec.close();

  // summary.json: the sequence as a whole (SequenceTotals), the last impact's kinematics.
  Summary s;
  SequenceTotals t;
  t.eroded_mass = clock_.eroded_mass;
  t.eroded_particles = static_cast<std::size_t>(clock_.eroded_particles);
  if (inside) {
    // Stopped inside an impact: what it has detached so far counts, nothing is removed yet.
    const sph::Particles<D>& p = world_->target().particles();
    const Measurement m = measure_impact(loop_.wall_time, end);
    s = m.summary;
    t.eroded_mass += m.erosion.eroded_mass;
    t.eroded_particles += m.erosion.eroded_particles;
    t.target_particles = p.size();
    t.target_mass = sph::total_mass(p, scratch_);
    t.plastic_work = clock_.plastic_work + world_->energy().plastic_work - clock_.launch_plastic_work;
    s.steps = static_cast<long>(clock_.steps) + world_->steps();
    s.resting_steps = static_cast<long>(clock_.resting_steps) + world_->resting_steps();
    s.simulated_time = clock_.time + world_->time();
  } else {
    s = last_;
    t.target_particles = final_particles_;
    t.target_mass = final_mass_;
    t.plastic_work = clock_.plastic_work;
    s.steps = static_cast<long>(clock_.steps);
    s.resting_steps = static_cast<long>(clock_.resting_steps);
    s.simulated_time = clock_.time;
  }
  t.impacts_planned = impacts;
  t.impacts_done = rows_.size();
  t.initial_target_mass = clock_.initial_mass;
  t.initial_particles = static_cast<std::size_t>(clock_.initial_particles);
  s.end_reason = name_of(end.end_reason);
  s.failure = end.failure;
  s.wall_time = wall;
  s.particles = t.target_particles;
  s.eroded_mass = t.eroded_mass;
  s.eroded_particles = t.eroded_particles;
  s.stage_seconds.assign(stage_seconds_.begin(), stage_seconds_.end());
  s.sequence = t;
  if (!rows_.empty() || inside) s.coolest = coolest_of_sequence(inside);
  write_summary(o_.out / "summary.json", s);
  if (!quiet_) print_summary(std::cout, s);
  const EndPlace place{"impact " + std::to_string(clock_.impact + 1) + " of " + std::to_string(impacts) + " of the sequence",
                       world_->time(),
                       " after its launch",
                       world_->steps(),
                       o_.out / "result.h5",
                       "; the impacts before it are in " + (o_.out / "sequence.csv").string(),
                       checkpoint_path_,
                       "written at the launch of an impact, and every output.checkpoint_every_seconds of wall time "
                       "or output.checkpoint_every_steps steps"};
  return {report_end(std::cerr, end, place), s};
}

}  // namespace

template <int D>
RunResult run_sequence(const scene::Scene& sc, const RunOptions& o, bool quiet) {
  SequenceRun<D> run(sc, o, quiet);
  return run.run();
}

template RunResult run_sequence<2>(const scene::Scene&, const RunOptions&, bool);
template RunResult run_sequence<3>(const scene::Scene&, const RunOptions&, bool);

void print_sequence_plan(std::ostream& out, const scene::Scene& sc) {
  const scene::SequenceSpec& seq = *sc.sequence;
  out << "  sequence: " << seq.impacts.size() << " impacts (seed " << seq.seed << ", "
      << (seq.cool_between_impacts ? "cooled" : "adiabatic") << " between impacts)\n";
  out << std::setprecision(6);
  for (std::size_t k = 0; k < seq.impacts.size(); ++k) {
    const scene::PlannedImpact& p = seq.impacts[k];
    out << "    " << k + 1 << ": x = " << p.x * 1e3 << " mm";
    if (sc.dimension == 3) out << ", z = " << p.z * 1e3 << " mm";
    if (sc.dimension == 2) {
      out << ", theta = " << p.theta_deg << " deg";
    } else {
      out << ", orientation (w, x, y, z) = (" << p.orientation.w() << ", " << p.orientation.x() << ", "
          << p.orientation.y() << ", " << p.orientation.z() << ")";
    }
    out << ", velocity (" << p.velocity.x() << ", " << p.velocity.y();
    if (sc.dimension == 3) out << ", " << p.velocity.z();
    out << ") m/s\n";
  }
}

}  // namespace grit::cli
