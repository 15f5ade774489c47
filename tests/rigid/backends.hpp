#pragma once
// Run a test once per registered backend.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rigid/registry.hpp"

namespace grit::rigid::testing {

inline std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (auto name : solver_names()) names.emplace_back(name);
  return names;
}

// The rigid engines, every backend but the reference: what is compared with the reference (the
// reference against itself could not fail).
inline std::vector<std::string> engine_names() {
  std::vector<std::string> names;
  for (auto name : solver_names())
    if (name != "reference") names.emplace_back(name);
  return names;
}

// Bullet and ODE step by semi-implicit Euler (v += a dt, then x += v dt): one
// order below the reference integrator, which is exact for constant loads.
inline bool is_first_order(const std::string& backend) { return backend != "reference"; }

struct BackendName {
  std::string operator()(const ::testing::TestParamInfo<std::string>& info) const { return info.param; }
};

}  // namespace grit::rigid::testing

#define GRIT_FOR_EACH_ENGINE(suite)                                                                   \
  INSTANTIATE_TEST_SUITE_P(Engines, suite, ::testing::ValuesIn(::grit::rigid::testing::engine_names()), \
                           ::grit::rigid::testing::BackendName())

#define GRIT_FOR_EACH_BACKEND(suite) \
  INSTANTIATE_TEST_SUITE_P(Backends, suite, ::testing::ValuesIn(::grit::rigid::testing::backend_names()), \
                           ::grit::rigid::testing::BackendName())
