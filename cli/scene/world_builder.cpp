#include "cli/scene/world_builder.hpp"

#include <stdexcept>
#include <string>

#include "cli/scene/target_builder.hpp"

namespace grit::scene {

template <int D>
std::unique_ptr<coupling::World<D>> build_world(const Scene& sc, sph::Particles<D> particles,
                                                std::span<const ImpactorSpec> specs) {
  if (sc.dimension != D)
    throw std::invalid_argument("build_world<" + std::to_string(D) + ">: the scene is " + std::to_string(sc.dimension) + "D");
  std::vector<coupling::ImpactorSetup> impactors;
  for (const ImpactorSpec& s : specs)
    impactors.push_back({s.name, *s.shape, s.density, s.pose(), s.velocity, s.angular_velocity, s.fixed});
  coupling::CouplingOptions options;
  options.contact = sc.contact;
  options.sph_substeps = sc.substeps;
  options.collisions = sc.collisions;
  return std::make_unique<coupling::World<D>>(sc.target.model, std::move(particles), sc.rigid_backend,
                                              std::move(impactors), options);
}

template <int D>
std::unique_ptr<coupling::World<D>> build_world(const Scene& sc) {
  return build_world<D>(sc, build_target_particles<D>(sc), sc.impactors);
}

template std::unique_ptr<coupling::World<2>> build_world<2>(const Scene&);
template std::unique_ptr<coupling::World<3>> build_world<3>(const Scene&);
template std::unique_ptr<coupling::World<2>> build_world<2>(const Scene&, sph::Particles<2>, std::span<const ImpactorSpec>);
template std::unique_ptr<coupling::World<3>> build_world<3>(const Scene&, sph::Particles<3>, std::span<const ImpactorSpec>);

}  // namespace grit::scene
