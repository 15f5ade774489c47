#pragma once
// The XDMF sidecar that lets ParaView read result.h5: a temporal collection with one Polyvertex
// grid per frame whose geometry and attributes point at the frame's HDF5 datasets.
// The Polyvertex topology lists its vertices explicitly (0 .. N-1, in polyvertex_file): the Xdmf2
// reader makes one vertex cell per particle without them, ParaView's default Xdmf3 readers make no
// cell at all, and nothing is drawn. The list lives beside the frames, not in them, so that a frame
// holds the particles' fields only.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grit::output {

struct XdmfField {
  std::string name;     // dataset name in the frame file
  std::size_t components = 1;
};

// A rigid body's surface in a frame (Recorder::write_surface): datasets GROUP/vertices, /cells,
// /velocity, /angular_velocity of the frame's file.
struct XdmfSurface {
  std::size_t index = 0;     // the body's index: one temporal collection per index
  std::string name;          // the body's name
  std::string group;         // e.g. "impactors/00"
  std::size_t vertex_count = 0;
  std::size_t cell_count = 0;  // 2D: 1 polygon of vertex_count nodes; 3D: triangles
};

struct XdmfFrame {
  std::string name;     // grid name, e.g. "000003"
  std::string file;     // the frame's HDF5 file relative to the XDMF file, e.g. "frames/000003.h5"
  double time = 0.0;    // s
  std::size_t particle_count = 0;
  std::vector<XdmfField> fields;  // must contain "position" with `dimension` components
  std::vector<XdmfSurface> surfaces;  // the impactors drawn with the frame
};

// The connectivity file, relative to the XDMF file, and its dataset for frames of n particles.
inline constexpr const char* polyvertex_file = "frames/polyvertex.h5";
std::string polyvertex_dataset(std::size_t particle_count);

// XDMF attribute type for a field of `components` values per particle: Scalar (1), Vector (3),
// Tensor (9, row-major), otherwise Matrix (2D vectors and 2x2 tensors: XDMF's Vector and Tensor
// mean 3 and 9 values, so a 2-component field is declared honestly as a Matrix).
const char* xdmf_attribute_type(std::size_t components);

// The XML document: each frame's datasets are referenced as FILE:/FIELD. The target's temporal
// collection comes first; then one per body index that has surfaces, its grids at the frames that hold it.
std::string xdmf_document(int dimension, const std::vector<XdmfFrame>& frames);

// Replaces `path` atomically, so that it always references datasets that exist.
void write_xdmf(const std::filesystem::path& path, int dimension, const std::vector<XdmfFrame>& frames);

}  // namespace grit::output
