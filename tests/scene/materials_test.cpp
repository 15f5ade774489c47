// cases/materials.toml holds the presets of sph/constitutive/materials.cpp exactly; inline material
// tables override or define every field; missing and inconsistent values are errors.
#include <gtest/gtest.h>

#include "scene_test_helpers.hpp"
#include "sph/constitutive/materials.hpp"

namespace grit::scene::testing {
namespace {

const std::filesystem::path kMaterials = cases_dir() / "materials.toml";
const std::filesystem::path kMinimal = good_dir() / "minimal_2d.toml";

void expect_same_material(const sph::Material& a, const sph::Material& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.elastic.density, b.elastic.density);
  EXPECT_EQ(a.elastic.youngs_modulus, b.elastic.youngs_modulus);
  EXPECT_EQ(a.elastic.poisson_ratio, b.elastic.poisson_ratio);
  const auto& ea = std::get<sph::MieGruneisenEos>(a.eos);
  const auto& eb = std::get<sph::MieGruneisenEos>(b.eos);
  EXPECT_EQ(ea.reference_density, eb.reference_density);
  EXPECT_EQ(ea.bulk_sound_speed, eb.bulk_sound_speed);
  EXPECT_EQ(ea.hugoniot_slope, eb.hugoniot_slope);
  EXPECT_EQ(ea.gruneisen_gamma, eb.gruneisen_gamma);
  EXPECT_EQ(a.flow.A, b.flow.A);
  EXPECT_EQ(a.flow.B, b.flow.B);
  EXPECT_EQ(a.flow.n, b.flow.n);
  EXPECT_EQ(a.flow.C, b.flow.C);
  EXPECT_EQ(a.flow.m, b.flow.m);
  EXPECT_EQ(a.flow.reference_strain_rate, b.flow.reference_strain_rate);
  EXPECT_EQ(a.flow.room_temperature, b.flow.room_temperature);
  EXPECT_EQ(a.flow.melt_temperature, b.flow.melt_temperature);
  EXPECT_EQ(a.flow.strain_hardening, b.flow.strain_hardening);
  EXPECT_EQ(a.flow.rate_law, b.flow.rate_law);
  EXPECT_EQ(a.flow.rate_measure, b.flow.rate_measure);
  EXPECT_EQ(a.flow.cowper_symonds_D, b.flow.cowper_symonds_D);
  EXPECT_EQ(a.flow.cowper_symonds_q, b.flow.cowper_symonds_q);
  EXPECT_EQ(a.damage.evolution, b.damage.evolution);
  EXPECT_EQ(a.damage.fracture_energy, b.damage.fracture_energy);
  EXPECT_EQ(a.damage.nonlocal_radius, b.damage.nonlocal_radius);
  EXPECT_EQ(a.damage.D1, b.damage.D1);
  EXPECT_EQ(a.damage.D2, b.damage.D2);
  EXPECT_EQ(a.damage.D3, b.damage.D3);
  EXPECT_EQ(a.damage.D4, b.damage.D4);
  EXPECT_EQ(a.damage.D5, b.damage.D5);
  EXPECT_EQ(a.damage.reference_strain_rate, b.damage.reference_strain_rate);
  EXPECT_EQ(a.damage.room_temperature, b.damage.room_temperature);
  EXPECT_EQ(a.damage.melt_temperature, b.damage.melt_temperature);
  EXPECT_EQ(a.damage.minimum_failure_strain, b.damage.minimum_failure_strain);
  EXPECT_EQ(a.damage.triaxiality_cutoff, b.damage.triaxiality_cutoff);
  EXPECT_EQ(a.specific_heat, b.specific_heat);
  EXPECT_EQ(a.taylor_quinney, b.taylor_quinney);
  EXPECT_EQ(a.initial_temperature, b.initial_temperature);
}

TEST(SceneMaterials, ShippedAl6061T6EqualsThePreset) {
  sph::Material preset = sph::al6061_t6();
  preset.flow.thermal_softening = true;  // load_material checks every effect, thermal softening included
  expect_same_material(load_material(kMaterials, "al6061_t6"), preset);
}

TEST(SceneMaterials, ShippedCopperEqualsThePreset) {
  sph::Material preset = sph::ofhc_copper();
  preset.flow.thermal_softening = true;
  expect_same_material(load_material(kMaterials, "ofhc_copper"), preset);
}

TEST(SceneMaterials, UnknownNameListsTheAcceptedOnes) {
  try {
    (void)load_material(kMaterials, "copper");
    FAIL();
  } catch (const SceneError& error) {
    EXPECT_CONTAINS(error.what(), "no material 'copper'");
    EXPECT_CONTAINS(error.what(), "accepted: al6061_t6, ofhc_copper");
  }
}

TEST(SceneMaterials, InlineTableOverridesItsBase) {
  const Scene s = load(kMinimal, {"target.material={ base = \"al6061_t6\", youngs_modulus = 70e9, flow = { n = 0.5 } }"});
  const sph::Material& m = s.target.model.material;
  EXPECT_EQ(m.name, "Al6061-T6 (modified)");
  EXPECT_EQ(m.elastic.youngs_modulus, 70e9);
  EXPECT_EQ(m.flow.n, 0.5);
  EXPECT_EQ(m.flow.A, 324e6);
  EXPECT_EQ(m.elastic.density, 2700.0);
}

TEST(SceneMaterials, InlineTableWithoutBaseMustGiveWhatTheEffectsNeed) {
  const std::string message = scene_error(
      kMinimal, {"target.material={ density = 2700.0, youngs_modulus = 70e9, poisson_ratio = 0.33, eos = \"linear\" }"});
  // minimal_2d lists plasticity: the flow constants are needed.
  EXPECT_CONTAINS(message, "material target.material lacks key 'flow.A' (float, Pa), needed by effect 'plasticity'");
  EXPECT_CONTAINS(message, "lacks key 'flow.n'");
}

TEST(SceneMaterials, MieGrueneisenNeedsItsTable) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"effects=[\"elasticity\"]",
                                         "target.material={ density = 2700.0, youngs_modulus = 70e9, poisson_ratio = 0.33 }"}),
                  "lacks key 'mie_grueneisen.bulk_sound_speed' (float, m/s), needed with eos = \"mie_grueneisen\"");
}

TEST(SceneMaterials, CowperSymondsNeedsDAndQ) {
  const std::string message = scene_error(
      kMinimal, {"target.material={ base = \"ofhc_copper\", flow = { rate_law = \"cowper_symonds\" } }"});
  EXPECT_CONTAINS(message, "lacks key 'flow.cowper_symonds_D' (float, 1/s), needed with rate_law = \"cowper_symonds\"");
  const Scene s = load(kMinimal, {"target.material={ base = \"al6061_t6\", flow = { rate_law = \"cowper_symonds\" } }"});
  EXPECT_EQ(s.target.model.material.flow.rate_law, sph::JohnsonCookFlow::RateLaw::cowper_symonds);
  EXPECT_EQ(s.target.model.material.flow.cowper_symonds_D, 6500.0);
}

TEST(SceneMaterials, RateMeasureDefaultsToTheTotalRateAndTakesThePlasticOne) {
  EXPECT_EQ(load(kMinimal).target.model.material.flow.rate_measure, sph::JohnsonCookFlow::RateMeasure::total);
  const Scene s = load(kMinimal, {"target.material.flow.rate_measure=\"plastic\""});
  EXPECT_EQ(s.target.model.material.flow.rate_measure, sph::JohnsonCookFlow::RateMeasure::plastic);
  EXPECT_CONTAINS(scene_error(kMinimal, {"target.material.flow.rate_measure=\"elastic\""}),
                  "target.material.flow.rate_measure");
}

TEST(SceneMaterials, MeltBelowRoomTemperatureIsAnErrorWhereUsed) {
  const std::string message =
      scene_error(kMinimal, {"effects=[\"elasticity\", \"plasticity\", \"thermal_softening\"]",
                             "target.material={ base = \"al6061_t6\", melt_temperature = 250.0 }"});
  EXPECT_CONTAINS(message, "key 'target.material.melt_temperature' = 250 is out of range: accepted melt_temperature > "
                           "room_temperature = 293");
}

TEST(SceneMaterials, BadValueInAMaterialNamesTheMaterialKey) {
  EXPECT_CONTAINS(scene_error(kMinimal, {"target.material.poisson_ratio=0.5"}),
                  "key 'target.material.poisson_ratio' = 0.5 is out of range: accepted -1 < poisson_ratio < 0.5");
  EXPECT_CONTAINS(scene_error(kMinimal, {"target.material.flow.Q=1"}),
                  "unknown key 'target.material.flow.Q'");
}

TEST(SceneMaterials, NonlocalRadiusBelongsToTheFractureEnergyLaw) {
  const std::string fx = "effects=[\"elasticity\", \"plasticity\", \"damage\"]";
  EXPECT_EQ(load(kMinimal, {fx}).target.model.material.damage.nonlocal_radius, 0.0) << "local by default";
  const Scene s = load(kMinimal, {fx, "target.material={ base = \"al6061_t6\", damage = { nonlocal_radius = 150e-6 } }"});
  EXPECT_EQ(s.target.model.material.damage.nonlocal_radius, 150e-6);
  EXPECT_CONTAINS(scene_error(kMinimal, {fx, "target.material={ base = \"al6061_t6\", damage = { nonlocal_radius = "
                                             "150e-6, evolution = \"instant\" } }"}),
                  "nonlocal_radius");
  EXPECT_CONTAINS(scene_error(kMinimal, {fx, "target.material.damage.nonlocal_radius=-1.0"}),
                  "key 'target.material.damage.nonlocal_radius' = -1 is out of range");
}

TEST(SceneMaterials, InitialTemperatureDefaultsToRoomTemperature) {
  EXPECT_EQ(load(kMinimal).target.model.material.initial_temperature, 293.0);
  const Scene s = load(kMinimal, {"target.initial_temperature=400.0"});
  EXPECT_EQ(s.target.initial_temperature, 400.0);
  EXPECT_EQ(s.target.model.material.initial_temperature, 400.0);
}

}  // namespace
}  // namespace grit::scene::testing
