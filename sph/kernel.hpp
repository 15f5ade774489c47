#pragma once
// Smoothing kernels with compact support 2h, normalised in 2D and 3D.
// value(r, h) is W, derivative(r, h) is dW/dr (<= 0); the gradient is derivative * x_ij / r.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

namespace grit::sph {

inline constexpr double support_factor = 2.0;  // kernel support radius = 2 h for both kernels

// Monaghan's cubic B-spline M4.
template <int D>
struct CubicSpline {
  static constexpr double norm() {
    return D == 2 ? 10.0 / (7.0 * std::numbers::pi) : 1.0 / std::numbers::pi;
  }
  static double value(double r, double h) {
    const double q = r / h;
    const double sigma = norm() / (D == 2 ? h * h : h * h * h);
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma * 0.25 * t * t * t;
    }
    return 0.0;
  }
  static double derivative(double r, double h) {
    const double q = r / h;
    const double sigma = norm() / (D == 2 ? h * h * h : h * h * h * h);
    if (q < 1.0) return sigma * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -sigma * 0.75 * t * t;
    }
    return 0.0;
  }
};

// Wendland C2 (Wendland 1995; Dehnen & Aly 2012 scaling to support 2h): free of pairing instability.
template <int D>
struct WendlandC2 {
  static constexpr double norm() {
    return D == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);
  }
  static double value(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return norm() / (D == 2 ? h * h : h * h * h) * t2 * t2 * (2.0 * q + 1.0);
  }
  static double derivative(double r, double h) {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * q * norm() / (D == 2 ? h * h * h : h * h * h * h) * t * t * t;
  }
};

// W'(r)/r from the squared distance r2: 0 for coincident particles (no direction) and at r >= 2h
// (outside the support, e.g. pairs in the Verlet skin). Every pair pass uses this one definition,
// so a factor cached by one pass and one recomputed by another agree to the bit.
template <class K>
[[gnu::always_inline]] inline double gradient_factor(double r2, double h) {
  const double support = support_factor * h;
  if (r2 == 0.0 || r2 >= support * support) return 0.0;
  const double r = std::sqrt(r2);
  return K::derivative(r, h) / r;
}

enum class KernelType { cubic_spline, wendland_c2 };

inline KernelType parse_kernel(std::string_view name) {
  if (name == "cubic_spline") return KernelType::cubic_spline;
  if (name == "wendland_c2") return KernelType::wendland_c2;
  throw std::invalid_argument("unknown kernel '" + std::string(name) +
                              "': accepted are cubic_spline, wendland_c2");
}

inline std::string_view kernel_name(KernelType type) {
  return type == KernelType::cubic_spline ? "cubic_spline" : "wendland_c2";
}

// Calls f(Kernel{}) with the kernel type chosen at run time, so that hot loops are compiled per kernel.
template <int D, class F>
decltype(auto) with_kernel(KernelType type, F&& f) {
  if (type == KernelType::cubic_spline) return f(CubicSpline<D>{});
  return f(WendlandC2<D>{});
}

}  // namespace grit::sph
