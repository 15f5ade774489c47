// The schema is the one source: docs/scenes.md's key reference is generated from it, and its
// defaults are those of the library structs they fill.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "cli/scene/schema.hpp"
#include "sph/constitutive/materials.hpp"
#include "sph/effects.hpp"
#include "sph/lattice.hpp"
#include "sph/particles.hpp"
#include "sph/target.hpp"
#include "scene_test_helpers.hpp"

namespace grit::scene::testing {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(SceneReference, DocumentEqualsTheGeneratedReference) {
  const std::string document = read_text(source_dir() / "docs" / "scenes.md");
  ASSERT_FALSE(document.empty()) << "docs/scenes.md is missing";
  EXPECT_EQ(with_generated_reference(document), document)
      << "docs/scenes.md is out of date: build grit_scene_doc and run grit_scene_doc docs/scenes.md";
}

TEST(SceneReference, DocumentNamesEveryKey) {
  const std::string document = read_text(source_dir() / "docs" / "scenes.md");
  for (const KeySpec& spec : scene_schema()) {
    // As the section tables show it: relative to its section ([numerics] cfl, material flow.A).
    const std::string& path = spec.path;
    const std::size_t dot = path.rfind("material.", 0) == 0 ? 8 : path.find('.');
    const std::string shown = dot == std::string::npos ? path : path.substr(dot + 1);
    EXPECT_CONTAINS(document, "| `" + shown + "` |");
  }
}

TEST(SceneSchema, EveryKeyHasADescriptionAndEveryNumberAUnit) {
  for (const KeySpec& spec : scene_schema()) {
    EXPECT_FALSE(spec.description.empty()) << spec.path;
    const bool number = spec.type == ValueType::real || spec.type == ValueType::reals ||
                        spec.type == ValueType::angular_velocity || spec.type == ValueType::length_unit;
    if (number) {
      EXPECT_FALSE(spec.unit.empty()) << spec.path;
    }
  }
}

TEST(SceneSchema, KeyPathsAreUnique) {
  const auto& schema = scene_schema();
  for (std::size_t i = 0; i < schema.size(); ++i)
    for (std::size_t j = i + 1; j < schema.size(); ++j) EXPECT_NE(schema[i].path, schema[j].path);
}

TEST(SceneSchema, DefaultsAreThoseOfSphNumericsAndContactModel) {
  const Scene s = load(good_dir() / "minimal_2d.toml");  // no [numerics], no [contact]
  const sph::Numerics a = s.target.model.numerics, b{};
  EXPECT_EQ(a.kernel, b.kernel);
  EXPECT_EQ(a.smoothing_ratio, b.smoothing_ratio);
  EXPECT_EQ(a.cfl, b.cfl);
  EXPECT_EQ(a.acceleration_factor, b.acceleration_factor);
  EXPECT_EQ(a.viscosity_alpha, b.viscosity_alpha);
  EXPECT_EQ(a.viscosity_beta, b.viscosity_beta);
  EXPECT_EQ(a.xsph_epsilon, b.xsph_epsilon);
  EXPECT_EQ(a.artificial_stress_epsilon, b.artificial_stress_epsilon);
  EXPECT_EQ(a.artificial_stress_exponent, b.artificial_stress_exponent);
  EXPECT_EQ(a.mls_interval, b.mls_interval);
  EXPECT_EQ(a.neighbour_skin_ratio, b.neighbour_skin_ratio);
  EXPECT_EQ(a.kgc_min_conditioning, b.kgc_min_conditioning);
  EXPECT_EQ(a.kgc_min_fill, b.kgc_min_fill);
  EXPECT_EQ(a.kgc_min_direction_fill, b.kgc_min_direction_fill);
  const coupling::ContactModel c = s.contact, d{};
  EXPECT_EQ(c.distance_ratio, d.distance_ratio);
  EXPECT_EQ(c.stiffness_factor, d.stiffness_factor);
  EXPECT_EQ(c.damping_ratio, d.damping_ratio);
  EXPECT_EQ(c.friction_coefficient, d.friction_coefficient);
  EXPECT_EQ(c.tangential_stiffness_ratio, d.tangential_stiffness_ratio);
  EXPECT_EQ(c.time_step_factor, d.time_step_factor);
}

TEST(SceneSchema, OutputFieldsAreTheParticleFields) {
  std::vector<std::string> particle_fields;
  sph::Particles<2>{}.for_each_field(
      [&](const sph::FieldInfo& f, const auto&) { particle_fields.emplace_back(f.name); });
  std::vector<std::string> accepted;
  for (const OutputField& f : output_fields()) accepted.emplace_back(f.name);
  EXPECT_EQ(particle_fields, accepted);
}

// The fields' one declaration (sph::Particles::visit_fields, each field's owner) drives both the
// schema's output fields and the target's allocation: a field listed with effect X exists once X
// (and what X needs) is on, none listed with an effect exists when every effect is off, and the
// fields listed with none always exist.
TEST(SceneSchema, OutputFieldsExistExactlyWithTheirEffect) {
  using Vec = sph::Vec<2>;
  auto target_with = [](std::string_view effect, sph::ViscositySwitch viscosity_switch) {
    sph::TargetModel m;
    m.material = sph::al6061_t6();
    m.numerics.particle_spacing = 1e-4;
    m.numerics.viscosity_switch = viscosity_switch;
    m.effects.elasticity = m.effects.artificial_viscosity = false;
    for (const sph::EffectInfo* e = effect.empty() ? nullptr : sph::find_effect(effect); e;
         e = e->needs.empty() ? nullptr : sph::find_effect(e->needs))
      if (e->flag) m.effects.*e->flag = true;
    return sph::Target<2>(m, sph::lattice_block<2>(Vec::Zero(), Vec(8e-4, 8e-4), 1e-4, 2700.0));
  };
  auto allocated = [](const sph::Target<2>& t, std::string_view field) {
    bool has = false;
    t.particles().for_each_field([&](const sph::FieldInfo& f, const auto& a) {
      if (field == f.name) has = !a.empty();
    });
    return has;
  };
  const sph::Target<2> bare = target_with("", sph::ViscositySwitch::balsara);
  for (const OutputField& f : output_fields()) {
    SCOPED_TRACE(std::string(f.name));
    if (f.effect.empty()) {
      EXPECT_TRUE(allocated(bare, f.name));
      continue;
    }
    EXPECT_FALSE(allocated(bare, f.name));
    const auto viscosity_switch =
        f.name == "viscosity_gradient" ? sph::ViscositySwitch::reconstruction : sph::ViscositySwitch::balsara;
    EXPECT_TRUE(allocated(target_with(f.effect, viscosity_switch), f.name));
  }
}

TEST(SceneSchema, RangeTextsReadAsInequalities) {
  EXPECT_EQ(find_key("numerics.cfl")->accepted_text(), "0 < cfl <= 1");
  EXPECT_EQ(find_key("material.poisson_ratio")->accepted_text(), "-1 < poisson_ratio < 0.5");
  EXPECT_EQ(find_key("target.resolution")->accepted_text(), "resolution > 0");
  EXPECT_EQ(find_key("rigid.backend")->accepted_text(), "one of: bullet, ode, reference");
  EXPECT_EQ(find_key("material.damage.triaxiality_cutoff")->accepted_text(), "any finite value, or -inf");
}

}  // namespace
}  // namespace grit::scene::testing
