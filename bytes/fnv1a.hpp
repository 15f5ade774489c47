#pragma once
// FNV-1a, 64 bit: the one hash behind scene hashes and checkpoint checksums.
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>

namespace grit::bytes {

inline constexpr std::uint64_t fnv1a64_offset_basis = 0xcbf29ce484222325ULL;

constexpr std::uint64_t fnv1a64_chars(std::string_view bytes, std::uint64_t seed = fnv1a64_offset_basis) noexcept {
  std::uint64_t hash = seed;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;  // FNV prime
  }
  return hash;
}

inline std::uint64_t fnv1a64_bytes(std::span<const std::byte> bytes, std::uint64_t seed = fnv1a64_offset_basis) noexcept {
  return fnv1a64_chars({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, seed);
}

// A hash as people read it: 16 lower-case hex digits.
inline std::string hex64(std::uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace grit::bytes
