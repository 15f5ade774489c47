#pragma once
// The particles as one block of state, for the target's checkpoint and a sequence's carried target:
// the count, then every field (Particles::for_each_field) by name and contents; and the sums over
// particles the ledgers compare, in a fixed order whatever the thread count (sph/reduce.hpp).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "bytes/byte_stream.hpp"
#include "sph/particles.hpp"
#include "sph/reduce.hpp"

namespace grit::sph {

template <int D>
void write_fields(bytes::ByteWriter& out, const Particles<D>& p) {
  out.value<std::uint64_t>(p.size());
  p.for_each_field([&](const FieldInfo& f, const auto& field) {
    out.text(f.name);
    out.array(field);
  });
}

// Reads what write_fields wrote. Into particles already made (a target restored from its
// checkpoint) the count and the set of allocated fields must be theirs; into empty ones every
// stored field is taken, and each must hold one entry per particle. Errors start with `origin`.
template <int D>
void read_fields(bytes::ByteReader& in, Particles<D>& p, const std::string& origin) {
  const bool made = p.size() > 0;
  const auto n = in.value<std::uint64_t>();
  if (made && n != p.size())
    throw std::runtime_error(origin + ": it holds " + std::to_string(n) + " particles, the scene makes " +
                             std::to_string(p.size()));
  p.for_each_field([&](const FieldInfo& f, auto& field) {
    const char* name = f.name;
    const std::string stored = in.text();
    if (stored != name) throw std::runtime_error(origin + ": field '" + stored + "' where '" + name + "' was expected");
    const bool allocated = !field.empty();
    in.array(field);
    if (made && allocated != !field.empty())
      throw std::runtime_error(origin + ": field '" + std::string(name) + "' belongs to another set of effects");
    if (!field.empty() && field.size() != n)
      throw std::runtime_error(origin + ": field '" + std::string(name) + "' has " + std::to_string(field.size()) +
                               " entries for " + std::to_string(n) + " particles");
  });
}

// kg (kg/m in 2D).
template <int D>
double total_mass(const Particles<D>& p, std::vector<double>& scratch) {
  return deterministic_sum<double>(p.size(), [&](std::size_t i) { return p.mass[i]; }, 0.0, scratch);
}

// J (J/m in 2D): sum m w_p, 0 without plasticity.
template <int D>
double total_plastic_work(const Particles<D>& p, std::vector<double>& scratch) {
  if (p.plastic_work.empty()) return 0.0;
  return deterministic_sum<double>(p.size(), [&](std::size_t i) { return p.mass[i] * p.plastic_work[i]; }, 0.0,
                                   scratch);
}

}  // namespace grit::sph
