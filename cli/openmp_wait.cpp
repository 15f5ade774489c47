#include "cli/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace grit::cli {

void bound_openmp_spinning(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("GOMP_SPINCOUNT", kSpinCount, 0) != 0) return;
  execv("/proc/self/exe", argv);
}

}  // namespace grit::cli
