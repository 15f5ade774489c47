#include "cli/scene/world_builder.hpp"

#include "cli/scene/target_builder.hpp"

namespace grit::scene {

template <int D>
std::unique_ptr<coupling::World<D>> build_world(const Scene& sc) {
  auto particles = build_target_particles<D>(sc);
  std::vector<coupling::ImpactorSetup> impactors;
  for (const ImpactorSpec& s : sc.impactors)
    impactors.push_back({s.name, *s.shape, s.density, s.pose(), s.velocity, s.angular_velocity, s.fixed});
  coupling::CouplingOptions options;
  options.contact = sc.contact;
  options.sph_substeps = sc.substeps;
  options.collisions = sc.collisions;
  return std::make_unique<coupling::World<D>>(sc.target.model, std::move(particles), sc.rigid_backend,
                                              std::move(impactors), options);
}

template std::unique_ptr<coupling::World<2>> build_world<2>(const Scene&);
template std::unique_ptr<coupling::World<3>> build_world<3>(const Scene&);

}  // namespace grit::scene
