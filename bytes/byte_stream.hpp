#pragma once
// Binary streams for checkpoints and saved states (host byte order): trivially copyable values,
// arrays of them each preceded by its element count, and fixed-size raw runs (a magic word). The
// reader checks every length against what is left, so a truncated or mismatched stream is an
// error (std::runtime_error), never a crash. The one byte-stream code of grit: sph, rigid,
// coupling and cli all write through it.
#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "bytes/fnv1a.hpp"

namespace grit::bytes {

// Values copied as raw bytes: trivially copyable types and Eigen's fixed-size matrices (plain
// arrays of scalars, though Eigen declares its own copy constructors).
template <class T>
struct bitwise : std::is_trivially_copyable<T> {};
template <class S, int R, int C, int O, int MR, int MC>
struct bitwise<Eigen::Matrix<S, R, C, O, MR, MC>> : std::bool_constant<(R > 0 && C > 0)> {};

class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(bitwise<T>::value);
    append(&v, sizeof(T));
  }
  template <class A>
  void array(const A& a) {
    value<std::uint64_t>(a.size());
    raw(a.data(), a.size());
  }
  void text(const std::string& s) { array(s); }
  // count values with no count before them: the reader must know how many (raw(values, count)).
  template <class T>
  void raw(const T* values, std::size_t count) {
    static_assert(bitwise<T>::value);
    append(values, count * sizeof(T));
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  // Not inlined: GCC 12 misreads the inlined growth of a fresh writer's first small writes as an
  // overflow (-Wstringop-overflow); one call per value or array costs nothing beside the copy.
  [[gnu::noinline]] void append(const void* data, std::size_t n) {
    if (n == 0) return;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    std::memcpy(bytes_.data() + at, data, n);
  }
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    static_assert(bitwise<T>::value);
    need(sizeof(T));
    T v;
    std::memcpy(static_cast<void*>(&v), bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <class A>
  void array(A& a) {
    using T = typename A::value_type;
    const auto n = value<std::uint64_t>();
    // Checked before the resize, so that a damaged count cannot allocate.
    if (n > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("checkpoint: truncated array");
    a.resize(n);
    raw(a.data(), n);
  }
  std::string text() {
    std::string s;
    array(s);
    return s;
  }
  template <class T>
  void raw(T* values, std::size_t count) {
    static_assert(bitwise<T>::value);
    if (count > (bytes_.size() - at_) / sizeof(T)) throw std::runtime_error("checkpoint: truncated state");
    if (count == 0) return;  // an empty vector's data() may be null, which memcpy must not see
    std::memcpy(static_cast<void*>(values), bytes_.data() + at_, count * sizeof(T));
    at_ += count * sizeof(T);
  }
  std::span<const std::uint8_t> rest() const { return bytes_.subspan(at_); }
  void skip(std::size_t n) {
    need(n);
    at_ += n;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - at_ < n) throw std::runtime_error("checkpoint: truncated state");
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

// The layout of a member list: FNV-1a over each member's name and size, in order. Stored before the
// members, it versions them by their list: a checkpoint whose list differs from this grit's (a
// member added, removed, renamed or resized) is refused, never misread, with no number to bump.
template <class S>
std::uint64_t layout_of() {
  S s{};
  std::uint64_t hash = fnv1a64_offset_basis;
  S::for_each_field(s, [&](const char* name, const auto& v) {
    const std::uint64_t size = sizeof(v);
    hash = fnv1a64_chars(name, hash);
    hash = fnv1a64_chars({reinterpret_cast<const char*>(&size), sizeof size}, hash);
  });
  return hash;
}

// A struct with a static for_each_field(s, f) that calls f(name, member) for each member, in order:
// its layout, then member by member, so no padding byte is stored and a member added to the list is
// saved with it (LoopState, the energy budget, the sequence's clock and rows). `what` names it in the error of a
// checkpoint written with another list.
template <class S>
void write_members(ByteWriter& out, const S& s) {
  out.value(layout_of<S>());
  S::for_each_field(s, [&](const char*, const auto& v) { out.value(v); });
}
template <class S>
S read_members(ByteReader& in, const std::string& what) {
  if (in.value<std::uint64_t>() != layout_of<S>())
    throw std::runtime_error("checkpoint: " + what +
                             " was written with another member list (by another version of grit): rerun from the start");
  S s;
  S::for_each_field(s, [&](const char*, auto& v) { v = in.value<std::remove_cvref_t<decltype(v)>>(); });
  return s;
}

}  // namespace grit::bytes
