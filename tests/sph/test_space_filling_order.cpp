// sph/space_filling_order.hpp: the Morton order of a lattice visits each 2x2 (2x2x2) block of cells
// before the next, and reorder() moves every field of a particle together, its id included.
#include <gtest/gtest.h>

#include <set>

#include "sph/lattice.hpp"
#include "sph/space_filling_order.hpp"

using namespace grit::sph;

TEST(SpaceFillingOrder, MortonVisitsEachBlockBeforeTheNext) {
  const double dx = 1e-4;
  const Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>(4 * dx, 4 * dx), dx, 1000.0);
  ASSERT_EQ(p.size(), 16u);
  const std::vector<std::uint32_t> order = morton_order(p.position, dx);
  // Cell coordinates in Z order: (0,0) (1,0) (0,1) (1,1), then the block to the right, ...
  const int expected[16][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {3, 0}, {2, 1}, {3, 1},
                               {0, 2}, {1, 2}, {0, 3}, {1, 3}, {2, 2}, {3, 2}, {2, 3}, {3, 3}};
  for (std::size_t k = 0; k < 16; ++k) {
    const Vec<2> cell = (p.position[order[k]] - p.position[0]) / dx;
    EXPECT_NEAR(cell[0], expected[k][0], 1e-9) << k;
    EXPECT_NEAR(cell[1], expected[k][1], 1e-9) << k;
  }
  // 3D: the first eight are the first 2x2x2 block.
  const Particles<3> q = lattice_block<3>(Vec<3>::Zero(), Vec<3>::Constant(4 * dx), dx, 1000.0);
  const std::vector<std::uint32_t> order3 = morton_order(q.position, dx);
  for (std::size_t k = 0; k < 8; ++k) {
    const Vec<3> cell = (q.position[order3[k]] - q.position[0]) / dx;
    EXPECT_LT(cell.maxCoeff(), 1.5) << k;
  }
  EXPECT_EQ(std::set<std::uint32_t>(order3.begin(), order3.end()).size(), q.size());
}

TEST(SpaceFillingOrder, ReorderMovesEveryFieldWithItsParticle) {
  const double dx = 1e-4;
  Particles<2> p = lattice_block<2>(Vec<2>::Zero(), Vec<2>(3 * dx, 2 * dx), dx, 1000.0);
  p.plastic_strain.assign(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) p.plastic_strain[i] = p.density[i] = 10.0 * static_cast<double>(i);
  const Particles<2> before = p;
  const std::vector<std::uint32_t> order = {5, 3, 1, 0, 2, 4};
  reorder(p, order);
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(p.id[k], before.id[order[k]]);
    EXPECT_EQ(p.position[k], before.position[order[k]]);
    EXPECT_EQ(p.density[k], before.density[order[k]]);
    EXPECT_EQ(p.plastic_strain[k], before.plastic_strain[order[k]]);
  }
  EXPECT_TRUE(p.temperature.empty());  // unallocated fields stay so
}
