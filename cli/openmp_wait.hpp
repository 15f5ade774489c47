#pragma once
// How long grit's OpenMP threads spin before they sleep (docs/performance.md, threads on a busy
// machine). libgomp spins up to 300 000 iterations (GOMP_SPINCOUNT's default) at every barrier of
// the step's parallel regions: on a machine whose cores other processes keep busy, a spinning thread
// takes the core its partner needs, and 2 threads ran 1.8 times slower than 1. Spinning at most
// kSpinCount iterations (some microseconds) keeps the idle machine's speed and gives the core back
// under load. libgomp reads its environment once, when it is loaded, before main, so grit sets the
// variable and starts itself again; a user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is left alone.
namespace grit::cli {

inline constexpr const char* kSpinCount = "10000";

// Returns when the variable is the user's or already set; otherwise replaces the process by itself
// with GOMP_SPINCOUNT set, and returns only if that fails (grit then runs with the runtime's default).
void bound_openmp_spinning(char** argv);

}  // namespace grit::cli
