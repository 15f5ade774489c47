#pragma once
// Sets the OpenMP thread count for a scope and restores the one before: a test that compares thread
// counts must not leave its last count to the tests that run after it in the same binary.
#include <omp.h>

namespace grit::testing {

class ScopedThreads {
 public:
  explicit ScopedThreads(int threads) : before_(omp_get_max_threads()) { omp_set_num_threads(threads); }
  ~ScopedThreads() { omp_set_num_threads(before_); }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;

 private:
  int before_;
};

}  // namespace grit::testing
