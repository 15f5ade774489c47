// Erosion and crater measures on constructed states with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sph/erosion.hpp"
#include "sph/lattice.hpp"

using namespace grit::sph;

namespace {

Particles<2> slab() {
  const double dx = 1e-4;
  return lattice_block<2>(Vec<2>(0, -2e-3), Vec<2>(4e-3, 0), dx, 2700.0,
                          [&](const Vec<2>& x) { return x[1] < -2e-3 + 3 * dx ? Motion::clamped : Motion::free; });
}

}  // namespace

// A chunk lifted off the surface is eroded mass; the rest stays attached; a failed layer on the
// surface stays attached while a cloud of failed particles in flight is debris.
TEST(Erosion, DetachedChunkAndFailedCloudAreEroded) {
  Particles<2> p = slab();
  const double dx = 1e-4;
  p.damage.assign(p.size(), 0.0);
  double chunk_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> x = p.position[i];
    if (x[0] > 1e-3 && x[0] < 1.5e-3 && x[1] > -3e-4) {  // a 5 x 3 particle chunk, lifted 1 mm
      p.position[i][1] += 1e-3;
      chunk_mass += p.mass[i];
    }
    if (x[0] > 3e-3 && x[1] > -dx) p.damage[i] = 1.0;  // failed top layer, still lying in place
  }
  // A failed particle flying alone above the surface.
  p.add(Vec<2>(2e-3, 5e-3), Vec<2>::Zero(), p.mass[0], 2700.0);
  p.damage.push_back(1.0);
  const Erosion e = find_erosion(p, 1.5 * dx);
  EXPECT_DOUBLE_EQ(e.eroded_mass, chunk_mass + p.mass[0]);
  EXPECT_EQ(e.eroded_particles, 16u);
}

// Removal under the fracture-energy law: a chip is eroded only when the band around it has failed
// (D = 1); while the band is still softening (D < 1) it carries stress, (1 - D) of it, and the chip
// stays attached. The chip's own damage does not matter, and the failed band, lying against the bulk,
// stays attached: the eroded mass is the chip's, to the particle.
TEST(Erosion, AChipLeavesWhenItsSofteningBandHasFailed) {
  Particles<2> p = slab();
  const double dx = 1e-4;
  p.damage.assign(p.size(), 0.0);
  std::vector<std::size_t> chip, band;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2> x = p.position[i];
    const bool in_chip = x[0] > 1.0e-3 && x[0] < 1.6e-3 && x[1] > -3 * dx;  // 6 x 3 particles
    const bool in_band = !in_chip && x[0] > 0.9e-3 && x[0] < 1.7e-3 && x[1] > -4 * dx;
    if (in_chip) chip.push_back(i);
    if (in_band) band.push_back(i);
  }
  ASSERT_EQ(chip.size(), 18u);
  ASSERT_EQ(band.size(), 14u);  // the two side columns, 4 deep, and the 6 under the chip
  for (std::size_t i : chip) p.damage[i] = 0.5;
  double chip_mass = 0.0;
  for (std::size_t i : chip) chip_mass += p.mass[i];

  for (std::size_t i : band) p.damage[i] = 0.95;  // softening: 5 % of the strength left
  EXPECT_EQ(find_erosion(p, 1.5 * dx).eroded_particles, 0u);

  for (std::size_t i : band) p.damage[i] = 1.0;  // failed
  const Erosion e = find_erosion(p, 1.5 * dx);
  EXPECT_EQ(e.eroded_particles, chip.size());
  EXPECT_DOUBLE_EQ(e.eroded_mass, chip_mass);
  for (std::size_t i : band) EXPECT_TRUE(e.attached[i]) << "a failed particle against the bulk is not debris";
}

// A flat-bottomed pit 3 bins wide and 2 spacings deep with a one-spacing lip beside it.
TEST(Crater, ProfileDepthLengthAndLip) {
  Particles<2> p = slab();
  const double dx = 1e-4;
  const Array<Vec<2>> original = p.position;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.position[i][0];
    if (x > 2e-3 && x < 2.3e-3 && p.position[i][1] > -2 * dx) p.position[i][1] -= 2 * dx;  // pushed down
    if (x > 2.3e-3 && x < 2.4e-3 && p.position[i][1] > -dx) p.position[i][1] += dx;         // lip
  }
  const Erosion e = find_erosion(p, 3.0 * dx);
  const CraterProfile c = crater_profile(p, e.attached, original, dx);
  EXPECT_NEAR(c.depth, 2 * dx, 1e-12);
  EXPECT_NEAR(c.length, 3 * dx, 1e-12);
  EXPECT_NEAR(c.lip_height, dx, 1e-12);
  EXPECT_NEAR(c.original_surface, -0.5 * dx, 1e-12);
  EXPECT_NEAR(c.area, 3 * dx * 2 * dx, 1e-18);  // three bins, each sunk 2 dx; the lip adds nothing
  EXPECT_EQ(c.volume, c.area);                   // 2D: the volume per metre of thickness
}

// In 3D a pit narrower than the target is found in its own columns, not hidden by the untouched
// material beside it along z.
TEST(Crater, NarrowPitIn3D) {
  const double dx = 1e-4;
  Particles<3> p = lattice_block<3>(Vec<3>(0, -1e-3, 0), Vec<3>(2e-3, 0, 2e-3), dx, 2700.0,
                                    [&](const Vec<3>& x) { return x[1] < -1e-3 + 3 * dx ? Motion::clamped : Motion::free; });
  const Array<Vec<3>> original = p.position;
  for (auto& x : p.position)
    if (x[0] > 1e-3 && x[0] < 1.2e-3 && x[2] > 1e-3 && x[2] < 1.2e-3 && x[1] > -3 * dx) x[1] -= 3 * dx;
  const Erosion e = find_erosion(p, 3.0 * dx);
  const CraterProfile c = crater_profile(p, e.attached, original, dx);
  EXPECT_NEAR(c.depth, 3 * dx, 1e-12);
  EXPECT_NEAR(c.length, 2 * dx, 1e-12);
  EXPECT_NEAR(c.area, 2 * dx * 3 * dx, 1e-18);  // the deepest section: two bins sunk 3 dx
  EXPECT_NEAR(c.volume, 2 * 2 * dx * dx * 3 * dx, 1e-24);  // 2 x 2 columns, each sunk 3 dx
}

// A free target of two bodies (nothing clamped): each body's largest cluster is bulk, so two
// separate bodies are both attached; without the body sizes only the larger one is.
TEST(Erosion, EachBodyOfAFreeTargetIsBulk) {
  const double dx = 1e-4;
  Particles<2> p = lattice_block<2>(Vec<2>(0, 0), Vec<2>(2e-3, 1e-3), dx, 2700.0);  // 200
  const Particles<2> q = lattice_block<2>(Vec<2>(5e-3, 0), Vec<2>(6e-3, 1e-3), dx, 2700.0);  // 100
  for (std::size_t i = 0; i < q.size(); ++i) p.add(q.position[i], Vec<2>::Zero(), q.mass[i], 2700.0);
  const std::size_t sizes[] = {200, 100};
  EXPECT_EQ(find_erosion(p, 1.5 * dx, sizes).eroded_particles, 0u);
  EXPECT_EQ(find_erosion(p, 1.5 * dx).eroded_particles, 100u);
  // A chunk torn off the second body is still debris.
  for (std::size_t i = 200; i < 210; ++i) p.position[i][1] += 5e-3;
  EXPECT_EQ(find_erosion(p, 1.5 * dx, sizes).eroded_particles, 10u);
}

// Removing particles (a sequence takes the eroded ones out between impacts): every allocated field
// loses the same entries, in order; ids keep the lattice's numbering; unallocated fields stay empty.
TEST(Particles, KeepOnlyCompactsEveryAllocatedFieldInOrder) {
  Particles<2> p = slab();
  const std::size_t n = p.size();
  p.damage.assign(n, 0.0);
  p.plastic_strain.assign(n, 0.0);
  p.deviatoric_stress.assign(n, Mat<2>::Zero());
  std::vector<bool> keep(n);
  for (std::size_t i = 0; i < n; ++i) {
    keep[i] = i % 3 != 1;
    p.damage[i] = 0.001 * static_cast<double>(i);
    p.plastic_strain[i] = static_cast<double>(i);
    p.deviatoric_stress[i] = Mat<2>::Constant(static_cast<double>(i));
    p.velocity[i] = Vec<2>(static_cast<double>(i), -1.0);
  }
  const Particles<2> before = p;
  const std::size_t removed = p.keep_only(keep);
  EXPECT_EQ(removed, static_cast<std::size_t>(std::count(keep.begin(), keep.end(), false)));
  ASSERT_EQ(p.size(), n - removed);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    EXPECT_EQ(p.id[k], before.id[i]);
    EXPECT_EQ(p.position[k], before.position[i]);
    EXPECT_EQ(p.velocity[k], before.velocity[i]);
    EXPECT_EQ(p.mass[k], before.mass[i]);
    EXPECT_EQ(p.motion[k], before.motion[i]);
    EXPECT_EQ(p.damage[k], before.damage[i]);
    EXPECT_EQ(p.plastic_strain[k], before.plastic_strain[i]);
    EXPECT_EQ(p.deviatoric_stress[k], before.deviatoric_stress[i]);
    ++k;
  }
  p.for_each_field([&](const FieldInfo& f, const auto& field) {
    EXPECT_TRUE(field.empty() || field.size() == p.size()) << f.name;
  });
  EXPECT_TRUE(p.temperature.empty());
  EXPECT_THROW(p.keep_only(std::vector<bool>(3, true)), std::invalid_argument);
}
