// The structs a checkpoint carries are written through their field lists (cli/run_loop.hpp
// LoopState::for_each_field, coupling::EnergyBudget::lines, the sequence's SequenceClock and
// SequenceRow): every member survives a round trip,
// and the bytes are exactly the members' own, no padding. A member left out of its list fails the
// size checks.
#include <gtest/gtest.h>

#include <cstddef>

#include "cli/run_loop.hpp"
#include "cli/sequence/table.hpp"

using namespace grit;

// The nine members and their padding: a member added to LoopState changes this and must join its
// field list (and this test's round trip) too.
static_assert(sizeof(cli::LoopState) == 56, "LoopState changed: add the new member to LoopState::for_each_field");

TEST(StateFields, LoopStateRoundTripsMemberByMember) {
  cli::LoopState s;
  s.scene_hash = 0x0123456789abcdefull;
  s.next_frame_time = 1.25e-5;
  s.next_frame_step = 4321;
  s.contact_seen = true;
  s.quiet_steps = 17;
  s.end_time = 6.5e-5;
  s.extra_frame = true;
  s.extra_sample = false;
  s.wall_time = 3.75e3;
  bytes::ByteWriter out;
  s.write(out);
  std::size_t members = 0, listed = 0;
  cli::LoopState::for_each_field(s, [&](const char*, const auto& v) { members += sizeof(v), ++listed; });
  EXPECT_EQ(out.bytes().size(), sizeof(std::uint64_t) + members) << "the layout and the members' bytes only";
  EXPECT_EQ(listed, 9u);
  bytes::ByteReader in(out.bytes());
  const cli::LoopState r = cli::LoopState::read(in);
  EXPECT_TRUE(in.done());
  EXPECT_EQ(r.scene_hash, s.scene_hash);
  EXPECT_EQ(r.next_frame_time, s.next_frame_time);
  EXPECT_EQ(r.next_frame_step, s.next_frame_step);
  EXPECT_EQ(r.contact_seen, s.contact_seen);
  EXPECT_EQ(r.quiet_steps, s.quiet_steps);
  EXPECT_EQ(r.end_time, s.end_time);
  EXPECT_EQ(r.extra_frame, s.extra_frame);
  EXPECT_EQ(r.extra_sample, s.extra_sample);
  EXPECT_EQ(r.wall_time, s.wall_time);
}

TEST(StateFields, EnergyBudgetRoundTripsLineByLine) {
  coupling::EnergyBudget b;
  double v = 1.0;
  for (const auto& l : coupling::EnergyBudget::lines) b.*l.value = (v += 1.0);
  b.initial_total = (v += 1.0);
  b.artificial_stress_apart_at_start = (v += 1.0);
  for (const auto& l : sph::TargetEnergy::lines) b.target.*l.value = (v += 1.0);
  // Every double of the struct holds a distinct value: the lists cover the struct exactly.
  EXPECT_EQ(sizeof(coupling::EnergyBudget),
            sizeof(double) * (std::size(coupling::EnergyBudget::lines) + 2 + std::size(sph::TargetEnergy::lines)));
  bytes::ByteWriter out;
  b.write(out);
  EXPECT_EQ(out.bytes().size(), sizeof(std::uint64_t) + sizeof(coupling::EnergyBudget));
  bytes::ByteReader in(out.bytes());
  const coupling::EnergyBudget r = coupling::EnergyBudget::read(in);
  EXPECT_TRUE(in.done());
  for (const auto& l : coupling::EnergyBudget::lines) EXPECT_EQ(r.*l.value, b.*l.value) << l.name;
  EXPECT_EQ(r.initial_total, b.initial_total);
  EXPECT_EQ(r.artificial_stress_apart_at_start, b.artificial_stress_apart_at_start);
  for (const auto& l : sph::TargetEnergy::lines) EXPECT_EQ(r.target.*l.value, b.target.*l.value) << l.name;
}

namespace {

// Gives every member listed by S::for_each_field a distinct value (each element of an array its own),
// writes and reads s member by member, and checks that the bytes are the members' own and that each
// member came back. Returns the listed members' total size.
template <class S>
std::size_t round_trip_members(std::size_t expected_members) {
  S s;
  double next = 0.5;
  std::size_t members = 0, listed = 0;
  S::for_each_field(s, [&](const char*, auto& v) {
    using T = std::remove_cvref_t<decltype(v)>;
    if constexpr (std::is_arithmetic_v<T>) {
      v = static_cast<T>(next += 1.0);
    } else {
      for (auto& x : v) x = (next += 1.0);
    }
    members += sizeof(v), ++listed;
  });
  EXPECT_EQ(listed, expected_members);
  bytes::ByteWriter out;
  bytes::write_members(out, s);
  EXPECT_EQ(out.bytes().size(), sizeof(std::uint64_t) + members) << "the layout and the members' bytes, no padding";
  bytes::ByteReader in(out.bytes());
  S r = bytes::read_members<S>(in, "s");
  EXPECT_TRUE(in.done());
  bytes::ByteWriter again;
  bytes::write_members(again, r);
  EXPECT_EQ(again.bytes(), out.bytes()) << "every member back";
  return members;
}

}  // namespace

// Their members and padding: a member added to either changes these and must join its field list.
static_assert(sizeof(cli::SequenceClock) == 96, "SequenceClock changed: add the new member to its for_each_field");
static_assert(sizeof(cli::SequenceRow) == 328, "SequenceRow changed: add the new member to its for_each_field");

TEST(StateFields, SequenceClockRoundTripsMemberByMember) {
  EXPECT_EQ(round_trip_members<cli::SequenceClock>(12), sizeof(cli::SequenceClock));
}

TEST(StateFields, SequenceRowRoundTripsMemberByMember) {
  // 4 bytes of padding after end_code (int32) are not stored.
  EXPECT_EQ(round_trip_members<cli::SequenceRow>(34), sizeof(cli::SequenceRow) - 4);
}

// The layout versions a member list: bytes written with one list are refused by a reader with
// another (a member renamed, or resized), and the energy budget's lines likewise.
namespace {
struct Before {
  std::int32_t count = 0;
  double value = 0.0;
  template <class S, class F>
  static void for_each_field(S& s, F&& f) {
    f("count", s.count);
    f("value", s.value);
  }
};
struct Renamed {
  std::int32_t count = 0;
  double speed = 0.0;
  template <class S, class F>
  static void for_each_field(S& s, F&& f) {
    f("count", s.count);
    f("speed", s.speed);
  }
};
struct Resized {
  std::int64_t count = 0;
  double value = 0.0;
  template <class S, class F>
  static void for_each_field(S& s, F&& f) {
    f("count", s.count);
    f("value", s.value);
  }
};
}  // namespace

TEST(StateFields, AnotherMemberListIsRefusedByItsLayout) {
  bytes::ByteWriter out;
  bytes::write_members(out, Before{3, 2.5});
  EXPECT_NE(bytes::layout_of<Before>(), bytes::layout_of<Renamed>());
  EXPECT_NE(bytes::layout_of<Before>(), bytes::layout_of<Resized>());
  for (int k = 0; k < 2; ++k) {
    bytes::ByteReader in(out.bytes());
    try {
      if (k == 0) bytes::read_members<Renamed>(in, "the test state");
      else bytes::read_members<Resized>(in, "the test state");
      ADD_FAILURE() << "read with another list";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("the test state was written with another member list"), std::string::npos)
          << e.what();
    }
  }
  bytes::ByteReader in(out.bytes());
  const Before back = bytes::read_members<Before>(in, "the test state");
  EXPECT_EQ(back.count, 3);
  EXPECT_EQ(back.value, 2.5);
  // The energy budget: its first word is its lines' layout.
  bytes::ByteWriter budget;
  coupling::EnergyBudget{}.write(budget);
  bytes::ByteReader head(budget.bytes());
  EXPECT_EQ(head.value<std::uint64_t>(), bytes::layout_of<coupling::EnergyBudget>());
  std::vector<std::uint8_t> other = budget.bytes();
  other[0] ^= 1;
  bytes::ByteReader damaged(other);
  EXPECT_THROW(coupling::EnergyBudget::read(damaged), std::runtime_error);
}
