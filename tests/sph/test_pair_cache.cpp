// The pair cache changes the cost of a step, never its result: with numerics.pair_cache on, the
// momentum and rates passes reuse the gradient factors and pair forces of the step's first passes;
// off, every pass recomputes them with the same arithmetic on the same inputs. So every field of
// every particle must agree to the last bit after many steps, for every combination of the terms
// the pair passes assemble (KGC, viscosity, artificial stress, XSPH, both kernels, 2D and 3D).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "models.hpp"

using namespace grit::sph;

namespace {

struct Terms {
  bool kgc, artificial_stress, xsph;
  KernelType kernel;
  ViscositySwitch viscosity_switch = ViscositySwitch::none;
  KgcSurface kgc_surface = KgcSurface::full;
  double limiter_mach = 0.0;
};

template <int D>
Target<D> compressed_sheared_block(const Terms& t, bool cache) {
  const double dx = 1e-4;
  auto model = test_models::elastic_model(2700.0, 68.9e9, 0.33, dx);
  model.effects.artificial_viscosity = true;
  model.effects.kernel_gradient_correction = t.kgc;
  model.effects.artificial_stress = t.artificial_stress;
  model.effects.xsph = t.xsph;
  model.numerics.viscosity_switch = t.viscosity_switch;
  model.numerics.kgc_surface = t.kgc_surface;
  model.numerics.viscosity_limiter_mach = t.limiter_mach;
  model.numerics.kernel = t.kernel;
  model.numerics.pair_cache = cache;
  const int cells = D == 2 ? 16 : 7;
  auto p = lattice_block<D>(Vec<D>::Zero(), Vec<D>::Constant(cells * dx), dx, 2700.0);
  // Shear plus a compression in x: viscosity acts on the approaching pairs, and the free sides
  // go into tension, where artificial stress acts.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = Vec<D>::Zero();
    p.velocity[i][0] = 150.0 * p.position[i][1] / (cells * dx) - 80.0 * p.position[i][0] / (cells * dx);
    p.velocity[i][1] = 20.0;
  }
  return Target<D>(model, std::move(p));
}

// Name and raw bytes of every allocated field.
template <int D>
std::vector<std::pair<std::string, std::vector<char>>> field_bytes(const Particles<D>& p) {
  std::vector<std::pair<std::string, std::vector<char>>> out;
  p.for_each_field([&](const FieldInfo& f, const auto& field) {
    const char* name = f.name;
    const char* data = reinterpret_cast<const char*>(field.data());
    const std::size_t bytes = field.size() * sizeof(typename std::decay_t<decltype(field)>::value_type);
    out.emplace_back(name, std::vector<char>(data, data + bytes));
  });
  return out;
}

template <int D>
void expect_bit_identical(const Terms& t) {
  Target<D> cached = compressed_sheared_block<D>(t, true), plain = compressed_sheared_block<D>(t, false);
  for (int s = 0; s < 60; ++s) {
    const double dt = plain.step();
    cached.compute_forces();
    cached.advance(dt);
  }
  // Something happened: the block moved and deformed.
  ASSERT_GT(plain.kinetic_energy(), 0.0);
  ASSERT_GT(plain.internal_energy(), 0.0);
  const auto a = field_bytes(cached.particles()), b = field_bytes(plain.particles());
  ASSERT_EQ(a.size(), b.size());
  std::size_t compared = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].first, b[k].first);
    EXPECT_TRUE(a[k].second == b[k].second) << "field " << a[k].first << " differs";
    compared += a[k].second.size();
  }
  EXPECT_GT(compared, 0u);
  // The cache really was in use: it holds (D + 1) doubles per listed pair.
  EXPECT_GE(cached.bytes(), plain.bytes() + (D + 1) * sizeof(double) * cached.grid().pair_count());
}

}  // namespace

TEST(PairCache, BitIdenticalWithKgcAndViscosity2D) { expect_bit_identical<2>({true, false, false, KernelType::cubic_spline}); }
TEST(PairCache, BitIdenticalWithoutKgc2D) { expect_bit_identical<2>({false, false, false, KernelType::cubic_spline}); }
TEST(PairCache, BitIdenticalWithArtificialStressAndXsph2D) {
  expect_bit_identical<2>({true, true, true, KernelType::cubic_spline});
}
TEST(PairCache, BitIdenticalWithViscositySwitches2D) {
  expect_bit_identical<2>({true, false, false, KernelType::cubic_spline, ViscositySwitch::balsara});
  expect_bit_identical<2>({false, true, false, KernelType::cubic_spline, ViscositySwitch::morris_monaghan});
  expect_bit_identical<2>({true, false, false, KernelType::cubic_spline, ViscositySwitch::reconstruction});
  expect_bit_identical<3>({false, false, false, KernelType::cubic_spline, ViscositySwitch::reconstruction});
}
TEST(PairCache, BitIdenticalWithWendland2D) { expect_bit_identical<2>({true, true, false, KernelType::wendland_c2}); }
TEST(PairCache, BitIdenticalWithKgcAndViscosity3D) { expect_bit_identical<3>({true, false, false, KernelType::cubic_spline}); }
TEST(PairCache, BitIdenticalWithTangentialKgc) {
  expect_bit_identical<2>({true, false, false, KernelType::cubic_spline, ViscositySwitch::balsara, KgcSurface::tangential});
  expect_bit_identical<3>({true, true, false, KernelType::cubic_spline, ViscositySwitch::balsara, KgcSurface::tangential});
}
// The limiter's Mach number well above the block's approach speeds, so that it scales every pair.
TEST(PairCache, BitIdenticalWithTheViscosityLimiter) {
  expect_bit_identical<2>({true, false, false, KernelType::cubic_spline, ViscositySwitch::balsara, KgcSurface::full, 0.5});
  expect_bit_identical<3>({true, true, false, KernelType::cubic_spline, ViscositySwitch::none, KgcSurface::full, 0.5});
}
TEST(PairCache, BitIdenticalWithArtificialStressAndXsph3D) {
  expect_bit_identical<3>({false, true, true, KernelType::wendland_c2});
}
