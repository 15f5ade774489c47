#include "cli/run_end.hpp"

#include "bytes/fnv1a.hpp"
#include "cli/output/checkpoint.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace grit::cli {

void write_run_attributes(output::Recorder& rec, const scene::Scene& sc) {
  rec.set_attribute("grit_version", GRIT_VERSION);
  rec.set_attribute("scene", sc.file.string());
  rec.set_attribute("scene_hash", sc.hash_hex());
  rec.set_attribute("rigid_backend", sc.rigid_backend);
  const std::vector<std::string> active = sc.target.model.effects.active();
  rec.set_attribute("active_effects", std::span<const std::string>(active));
  rec.set_attribute("particle_spacing", sc.target.resolution);
}

void check_scene_hash(const std::string& origin, std::uint64_t stored, const scene::Scene& sc) {
  if (stored == sc.hash) return;
  throw std::runtime_error(origin + ": written for another scene (hash " + bytes::hex64(stored) + ", this scene " +
                           sc.hash_hex() + ")");
}

template <int D>
void write_loop_and_world(bytes::ByteWriter& out, const LoopState& loop, const coupling::World<D>& world) {
  loop.write(out);
  out.array(world.save_state());
}

template <int D>
LoopState read_loop_and_world(bytes::ByteReader& in, coupling::World<D>& world, const std::string& origin,
                              const scene::Scene& sc) {
  const LoopState loop = LoopState::read(in);
  check_scene_hash(origin, loop.scene_hash, sc);
  std::vector<std::uint8_t> state;
  in.array(state);
  world.restore_state(state);
  return loop;
}

void write_checkpoint_file(const std::filesystem::path& path, const bytes::ByteWriter& payload) {
  output::write_checkpoint(path, std::as_bytes(std::span(payload.bytes())));
}

template <int D>
sph::Erosion erosion_of(const sph::Particles<D>& p, const scene::Scene& sc) {
  return sph::find_erosion(p, sph::kErosionLinkSpacings * sc.target.resolution, sc.target.body_particles);
}

template <int D>
OriginalLattice<D>::OriginalLattice(const sph::Particles<D>& undeformed) {
  std::uint32_t ids = 0;
  for (const std::uint32_t id : undeformed.id) ids = std::max(ids, id + 1);
  by_id_.assign(ids, sph::Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t i = 0; i < undeformed.size(); ++i) by_id_[undeformed.id[i]] = undeformed.position[i];
}

template <int D>
sph::Array<sph::Vec<D>> OriginalLattice<D>::of(const sph::Particles<D>& p) const {
  sph::Array<sph::Vec<D>> original(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.id[i] >= by_id_.size())
      throw std::logic_error("OriginalLattice: particle id " + std::to_string(p.id[i]) + " is not of this target");
    original[i] = by_id_[p.id[i]];
  }
  return original;
}

template <int D>
Measurement measure_end(const scene::Scene& sc, const coupling::World<D>& world, const OriginalLattice<D>& original,
                        double wall_time, const LoopEnd& end) {
  const sph::Particles<D>& p = world.target().particles();
  Measurement m;
  m.erosion = erosion_of(p, sc);
  m.crater = sph::crater_profile(p, m.erosion.attached, original.of(p), sc.target.resolution);
  std::vector<Eigen::Vector3d> initial_velocity;
  for (const auto& s : sc.impactors) initial_velocity.push_back(s.velocity);
  m.summary = summarise(sc, world, initial_velocity, m.erosion, m.crater, wall_time,
                        std::string(name_of(end.end_reason)), end.failure);
  return m;
}

int report_end(std::ostream& err, const LoopEnd& end, const EndPlace& at) {
  if (!end.failure.empty()) {
    err << "grit: " << at.what << " stopped at t = " << at.time << " s" << at.time_note << ", step " << at.step << ": "
        << end.failure << "\n  every frame written so far, and the state reached, are in " << at.result.string()
        << at.written_besides << "\n  last good checkpoint: "
        << (at.checkpoint_state.empty()
                ? std::string("none written yet (output.checkpoint_every_seconds, output.checkpoint_every_steps)")
                : at.checkpoint.string() + " (" + at.checkpoint_state + ")")
        << "\n";
    return kExitFailed;
  }
  if (end.end_reason == EndReason::interrupted) {
    err << "grit: " << at.what << " was interrupted at step " << at.step << "; continue with --restart "
        << at.checkpoint.string() << "\n";
    return kExitInterrupted;
  }
  return 0;
}

template void write_loop_and_world<2>(bytes::ByteWriter&, const LoopState&, const coupling::World<2>&);
template void write_loop_and_world<3>(bytes::ByteWriter&, const LoopState&, const coupling::World<3>&);
template LoopState read_loop_and_world<2>(bytes::ByteReader&, coupling::World<2>&, const std::string&,
                                          const scene::Scene&);
template LoopState read_loop_and_world<3>(bytes::ByteReader&, coupling::World<3>&, const std::string&,
                                          const scene::Scene&);
template sph::Erosion erosion_of<2>(const sph::Particles<2>&, const scene::Scene&);
template sph::Erosion erosion_of<3>(const sph::Particles<3>&, const scene::Scene&);
template class OriginalLattice<2>;
template class OriginalLattice<3>;
template Measurement measure_end<2>(const scene::Scene&, const coupling::World<2>&, const OriginalLattice<2>&, double,
                                    const LoopEnd&);
template Measurement measure_end<3>(const scene::Scene&, const coupling::World<3>&, const OriginalLattice<3>&, double,
                                    const LoopEnd&);

}  // namespace grit::cli
