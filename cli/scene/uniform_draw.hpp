#pragma once
// uniform(low, high) from one output of std::mt19937_64, the same on every compiler and standard
// library: the top 53 bits as a fraction u in [0, 1), then low + (high - low) u, kept below high.
// std::uniform_real_distribution is not used because each library chooses its own algorithm;
// std::mt19937_64 itself is fully specified by the standard. Shared by `grit sweep` (random
// --vary values) and [sequence] (drawn impact positions and orientations).
#include <cmath>
#include <cstdint>

namespace grit::scene {

inline double uniform_draw(std::uint64_t bits, double low, double high) {
  const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;  // exact: 53 bits fit a double
  const double x = low + (high - low) * u;
  return x < high ? x : std::nextafter(high, low);  // low + (high - low) u may round up to high
}

}  // namespace grit::scene
