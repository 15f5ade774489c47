// The cell-list neighbour search equals a brute-force all-pairs search on random clouds, in 2D
// and 3D, and gives identical lists (same order) on 1 and 2 threads.
#include <gtest/gtest.h>

#include "tests/support/omp_threads.hpp"
#include <omp.h>

#include <algorithm>
#include <random>
#include <vector>

#include "sph/neighbour_grid.hpp"

using namespace grit::sph;

namespace {

template <int D>
Array<Vec<D>> random_cloud(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Array<Vec<D>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) x[i][d] = u(rng);
    if (i % 7 == 0) x[i] *= 0.05;  // a dense cluster, so some cells hold many particles
  }
  x.push_back(x[3]);  // a coincident pair: each is the other's neighbour at distance 0
  return x;
}

template <int D>
std::vector<std::vector<Index>> brute_force(const Array<Vec<D>>& x, double radius) {
  std::vector<std::vector<Index>> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (i != j && (x[i] - x[j]).squaredNorm() < radius * radius) out[i].push_back(static_cast<Index>(j));
  return out;
}

template <int D>
void check_against_brute_force(std::size_t n, double radius) {
  const auto x = random_cloud<D>(n, 42 + D);
  const auto expected = brute_force<D>(x, radius);
  std::vector<std::vector<Index>> lists[2];
  for (int threads : {1, 2}) {
    const grit::testing::ScopedThreads scoped(threads);
    NeighbourGrid<D> grid;
    grid.build(x, radius);
    ASSERT_EQ(grid.size(), x.size());
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      auto nb = grid.neighbours(i);
      std::vector<Index> got(nb.begin(), nb.end());
      lists[threads - 1].push_back(got);
      std::sort(got.begin(), got.end());
      ASSERT_EQ(got, expected[i]) << "particle " << i << ", " << threads << " threads";
      pairs += got.size();
    }
    EXPECT_EQ(grid.pair_count(), pairs);
  }
  EXPECT_EQ(lists[0], lists[1]) << "the neighbour order depends on the thread count";
}

}  // namespace

TEST(NeighbourGrid, EqualsBruteForce2D) { check_against_brute_force<2>(3000, 0.07); }
TEST(NeighbourGrid, EqualsBruteForce3D) { check_against_brute_force<3>(3000, 0.18); }

// Rebuilding after the particles move reuses the grid and still matches brute force.
TEST(NeighbourGrid, RebuildAfterMotion) {
  auto x = random_cloud<2>(1000, 7);
  NeighbourGrid<2> grid;
  grid.build(x, 0.1);
  for (auto& xi : x) xi = 1.7 * xi + Vec<2>(3.0, -2.0);
  grid.build(x, 0.1);
  const auto expected = brute_force<2>(x, 0.1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    auto nb = grid.neighbours(i);
    std::vector<Index> got(nb.begin(), nb.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected[i]);
  }
}

TEST(NeighbourGrid, RejectsNonFinitePositions) {
  Array<Vec<2>> x = {Vec<2>(0, 0), Vec<2>(0.01, 0), Vec<2>(std::nan(""), 0)};
  NeighbourGrid<2> grid;
  EXPECT_THROW(grid.build(x, 0.02), std::runtime_error);
  x[2] = Vec<2>(1e300, 0);
  EXPECT_THROW(grid.build(x, 0.02), std::runtime_error);
  EXPECT_THROW(grid.build(x, 0.0), std::invalid_argument);
}

// Particles far apart (ejecta kilometres away in cell units) cost no memory and stay correct.
TEST(NeighbourGrid, FarFlungParticlesStayCorrectAndSmall) {
  auto x = random_cloud<3>(500, 9);
  for (std::size_t i = 0; i < 20; ++i) x.push_back(Vec<3>(1e3 + 0.01 * static_cast<double>(i), -5e2, 7e2));
  NeighbourGrid<3> grid;
  grid.build(x, 0.2);
  EXPECT_LT(grid.bytes(), 1000u * x.size());
  const auto expected = brute_force<3>(x, 0.2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    auto nb = grid.neighbours(i);
    std::vector<Index> got(nb.begin(), nb.end());
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected[i]);
  }
}

// A box query reports each particle inside the box exactly once, for a small box (walked cell by
// cell) and for one of far more cells than particles (scanned particle by particle: a 2.5 m sphere
// over a 1.6 mm block once walked 1e14 empty cells).
TEST(NeighbourGrid, BoxQueryReportsEachParticleInsideOnceWhateverTheBoxSize) {
  const auto x = random_cloud<3>(2000, 7);
  NeighbourGrid<3> grid;
  grid.build(x, 0.05);
  for (const double half : {0.2, 1e6}) {
    const Vec<3> lo = Vec<3>::Constant(0.5 - half), hi = Vec<3>::Constant(0.5 + half);
    std::vector<Index> got;
    grid.for_each_in_box(lo, hi, [&](Index i) { got.push_back(i); });
    std::vector<Index> expected;
    for (std::size_t i = 0; i < x.size(); ++i)
      if ((x[i].array() >= lo.array()).all() && (x[i].array() <= hi.array()).all()) expected.push_back(static_cast<Index>(i));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, expected) << "box half-width " << half;
  }
}
