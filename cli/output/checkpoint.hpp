#pragma once
// Checkpoints: an opaque payload (the caller serialises the state) in a small self-checking
// envelope, written atomically so that a crash while writing keeps the previous checkpoint.
//
// Layout (all integers little-endian), 32-byte header then the payload:
//   0  char[8]  magic "GRITCKPT"
//   8  u32      format version (3; it changes whenever the payload's layout does)
//   12 u32      header size in bytes (32)
//   16 u64      payload size in bytes
//   24 u64      FNV-1a 64 checksum of the payload (bytes/fnv1a.hpp: it detects truncation and
//               accidental corruption, all a checkpoint needs; no defence against tampering)
//   32 ...      payload
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace grit::output {

// 2: the particle fields gained viscosity_gradient (the reconstruction viscosity); 3: and
// density_reset_heat (mls_density's ledger line), and the rigid state its collision record; 4: the
// structs inside are versioned by their member lists' layouts (bytes::layout_of), which refuse a
// changed list by themselves from now on. An older checkpoint is refused with its version named,
// not misread. 5: the target's coolest particle (sph::Target::coolest).
inline constexpr std::uint32_t checkpoint_format_version = 5;
inline constexpr std::size_t checkpoint_header_bytes = 32;

// Writes PATH.tmp, fsyncs it and renames it over PATH. Throws OutputError naming the file; on
// failure an existing PATH is left as it was.
void write_checkpoint(const std::filesystem::path& path, std::span<const std::byte> payload);

// Returns the payload. Throws CheckpointError naming the file and what is wrong (missing, shorter
// than its header says, wrong magic or version, checksum mismatch).
std::vector<std::byte> read_checkpoint(const std::filesystem::path& path);

}  // namespace grit::output
