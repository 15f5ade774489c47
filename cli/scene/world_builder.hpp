#pragma once
// The coupled world of a scene: its target particles, its impactors on the scene's rigid backend,
// and its contact and substeps. The one place that turns a Scene into a coupling::World, for the run
// loop and for tests that step a scene themselves.
#include <memory>
#include <span>

#include "cli/scene/scene.hpp"
#include "coupling/world.hpp"

namespace grit::scene {

// D must equal scene.dimension (std::invalid_argument otherwise).
template <int D>
std::unique_ptr<coupling::World<D>> build_world(const Scene& scene);

// The same world from given target particles and impactors (a sequence's next impact: the carried
// target, the impactor re-launched): the scene's model, contact, substeps and rigid backend.
template <int D>
std::unique_ptr<coupling::World<D>> build_world(const Scene& scene, sph::Particles<D> particles,
                                                std::span<const ImpactorSpec> impactors);

extern template std::unique_ptr<coupling::World<2>> build_world<2>(const Scene&);
extern template std::unique_ptr<coupling::World<3>> build_world<3>(const Scene&);
extern template std::unique_ptr<coupling::World<2>> build_world<2>(const Scene&, sph::Particles<2>,
                                                                   std::span<const ImpactorSpec>);
extern template std::unique_ptr<coupling::World<3>> build_world<3>(const Scene&, sph::Particles<3>,
                                                                   std::span<const ImpactorSpec>);

}  // namespace grit::scene
