// Checkpoints: the payload round-trips; truncated, foreign and corrupted files are rejected with
// the file's name; a failed write leaves the previous checkpoint intact.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "cli/output/atomic_file.hpp"
#include "cli/output/checkpoint.hpp"
#include "bytes/fnv1a.hpp"
#include "cli/output/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace grit::output {
namespace {
using testing::TempDir;

std::vector<std::byte> payload_of(std::size_t size, unsigned seed) {
  std::vector<std::byte> p(size);
  for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::byte>((i * 131u + seed * 7u + (i >> 8)) & 0xffu);
  return p;
}

std::vector<char> file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The message of the CheckpointError that reading `path` throws ("" if it does not throw).
std::string read_error(const std::filesystem::path& path) {
  try {
    read_checkpoint(path);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, RoundTripIsBitExact) {
  TempDir dir;
  for (std::size_t size : {0u, 1u, 31u, 100000u}) {
    const auto payload = payload_of(size, 1);
    write_checkpoint(dir / "state.ckpt", payload);
    EXPECT_EQ(read_checkpoint(dir / "state.ckpt"), payload) << size;
    EXPECT_EQ(std::filesystem::file_size(dir / "state.ckpt"), checkpoint_header_bytes + size);
    EXPECT_FALSE(std::filesystem::exists(dir / "state.ckpt.tmp"));
  }
  const auto bytes = file_bytes(dir / "state.ckpt");
  EXPECT_EQ(std::string(bytes.data(), 8), "GRITCKPT");
}

TEST(Checkpoint, Fnv1aMatchesPublishedValues) {
  EXPECT_EQ(bytes::fnv1a64_bytes({}), 0xcbf29ce484222325ull);
  const std::string a = "a", foobar = "foobar";
  EXPECT_EQ(bytes::fnv1a64_bytes(std::as_bytes(std::span(a))), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(bytes::fnv1a64_bytes(std::as_bytes(std::span(foobar))), 0x85944171f73967e8ull);
}

TEST(Checkpoint, TruncatedFileIsRejectedNamingTheFile) {
  TempDir dir;
  write_checkpoint(dir / "state.ckpt", payload_of(1000, 2));
  auto bytes = file_bytes(dir / "state.ckpt");
  for (std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{20}, bytes.size() - 1}) {
    write_bytes(dir / "cut.ckpt", std::vector<char>(bytes.begin(), bytes.begin() + static_cast<long>(keep)));
    const std::string message = read_error(dir / "cut.ckpt");
    EXPECT_NE(message.find((dir / "cut.ckpt").string()), std::string::npos) << keep << ": " << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << keep << ": " << message;
  }
}

TEST(Checkpoint, WrongMagicIsRejected) {
  TempDir dir;
  write_checkpoint(dir / "state.ckpt", payload_of(64, 3));
  auto bytes = file_bytes(dir / "state.ckpt");
  bytes[0] = 'X';
  write_bytes(dir / "foreign.ckpt", bytes);
  const std::string message = read_error(dir / "foreign.ckpt");
  EXPECT_NE(message.find("not a grit checkpoint"), std::string::npos) << message;
  EXPECT_NE(message.find("foreign.ckpt"), std::string::npos) << message;
}

TEST(Checkpoint, FlippedPayloadByteVersionOrExtraBytesAreRejected) {
  TempDir dir;
  write_checkpoint(dir / "state.ckpt", payload_of(64, 4));
  const auto good = file_bytes(dir / "state.ckpt");
  auto flipped = good;
  flipped[checkpoint_header_bytes + 10] ^= 0x01;
  write_bytes(dir / "bad.ckpt", flipped);
  EXPECT_NE(read_error(dir / "bad.ckpt").find("checksum"), std::string::npos) << read_error(dir / "bad.ckpt");
  // A checkpoint of another format version (here the one before this grit's) is refused, naming both.
  auto version = good;
  version[8] = static_cast<std::uint8_t>(checkpoint_format_version - 1);
  write_bytes(dir / "bad.ckpt", version);
  const std::string refused = read_error(dir / "bad.ckpt");
  EXPECT_NE(refused.find("version " + std::to_string(checkpoint_format_version - 1)), std::string::npos) << refused;
  EXPECT_NE(refused.find("reads version " + std::to_string(checkpoint_format_version)), std::string::npos) << refused;
  auto longer = good;
  longer.push_back(0);
  write_bytes(dir / "bad.ckpt", longer);
  EXPECT_NE(read_error(dir / "bad.ckpt").find("corrupted"), std::string::npos) << read_error(dir / "bad.ckpt");
}

TEST(Checkpoint, MissingFileIsAnErrorNamingIt) {
  TempDir dir;
  const std::string message = read_error(dir / "nowhere.ckpt");
  EXPECT_NE(message.find("nowhere.ckpt"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

TEST(Checkpoint, OldCheckpointSurvivesAWriteThatCannotStart) {
  TempDir dir;
  const auto old_payload = payload_of(500, 5);
  write_checkpoint(dir / "state.ckpt", old_payload);
  // A folder where the temporary file must go: the write fails before touching the checkpoint
  // (permissions would not stop root, this does).
  std::filesystem::create_directory(temporary_path(dir / "state.ckpt"));
  try {
    write_checkpoint(dir / "state.ckpt", payload_of(800, 6));
    FAIL() << "the write succeeded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.ckpt.tmp"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_checkpoint(dir / "state.ckpt"), old_payload);
}

TEST(Checkpoint, OldCheckpointSurvivesAWriteThatRunsOutOfSpace) {
  TempDir dir;
  const auto old_payload = payload_of(10000, 7);
  write_checkpoint(dir / "state.ckpt", old_payload);
  // In a child limited to 64 KiB files, a 1 MiB checkpoint fails half-way (EFBIG), like a full disk.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    rlimit limit{65536, 65536};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      write_checkpoint(dir / "state.ckpt", payload_of(1 << 20, 8));
    } catch (const OutputError&) {
      ::_exit(std::filesystem::exists(temporary_path(dir / "state.ckpt")) ? 3 : 0);
    }
    ::_exit(1);  // the write should have failed
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: the write did not fail, 3: it left the temporary file";
  EXPECT_EQ(read_checkpoint(dir / "state.ckpt"), old_payload);
}

}  // namespace
}  // namespace grit::output
