#pragma once
// The run's output, read with h5py through DIR/result.h5 and with ParaView through
// DIR/result.xdmf. Layout and kill-safety strategy: docs/output.md.
//
//   auto rec = Recorder::create(dir, 2);
//   rec.set_attribute("scene_hash", hash);
//   rec.begin_frame(t, step, n);                  // /frames/NNNNNN
//   rec.write_field("position", x, 2, "m");       // required in every frame
//   rec.write_field("pressure", p, 1, "Pa");
//   rec.end_frame();                              // committed: survives a SIGKILL from here on
//   rec.begin_sample(t);                          // one row of /time_series/time
//   rec.append_series("impactor_0/position", pose, "m");
//   rec.append_series("energy/kinetic_target", ek, "J");
//   rec.end_sample();                             // committed
//
// Every series has exactly one row per sample: row i belongs to /time_series/time[i]. A series
// not appended in a sample gets a NaN row there, and one that first appears late is NaN before.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace grit::output {

// The file that marks a folder as a grit output folder (written by Recorder::create).
inline constexpr const char* kOwnerMark = ".grit-output";

struct RecorderOptions {
  // 0: frame datasets stored contiguous (fastest). 1-9: chunked with shuffle + deflate at that
  // level (smaller files; h5py and ParaView read them transparently).
  int compression_level = 0;
};

class Recorder {
 public:
  // Creates DIR (and parents) and a new result, replacing any old one in DIR. dimension: 2 or 3.
  // DIR must be new, empty, or a grit output folder (marked by kOwnerMark): OutputError otherwise,
  // so that no file grit did not write is ever replaced or removed.
  static Recorder create(const std::filesystem::path& directory, int dimension, RecorderOptions options = {});

  // Continues the result in DIR after a restart from a checkpoint taken at `resume_time`:
  // frames and samples later than resume_time are removed, numbering continues after the rest.
  static Recorder resume(const std::filesystem::path& directory, int dimension, double resume_time,
                         RecorderOptions options = {});
  // The same, dropping the frame and the sample at resume_time where they were written off schedule
  // (at a stop), so that a resumed run's output equals an uninterrupted one's.
  struct ResumePoint {
    double time = 0.0;         // s: the checkpoint's time
    bool keep_frame = true;    // the frame at `time`, if there is one
    bool keep_sample = true;   // the time-series row at `time`, if there is one
  };
  static Recorder resume(const std::filesystem::path& directory, int dimension, ResumePoint at,
                         RecorderOptions options = {});

  Recorder(Recorder&&) noexcept;
  Recorder& operator=(Recorder&&) noexcept;
  ~Recorder();  // close(); errors are swallowed: call close() to see them

  // --- root attributes of result.h5 (metadata); setting a name again replaces it; committed at once ---
  void set_attribute(std::string_view name, std::string_view value);
  void set_attribute(std::string_view name, const char* value) { set_attribute(name, std::string_view(value)); }
  void set_attribute(std::string_view name, double value);
  void set_attribute(std::string_view name, std::int64_t value);
  void set_attribute(std::string_view name, int value) { set_attribute(name, std::int64_t{value}); }
  void set_attribute(std::string_view name, std::span<const double> values);
  void set_attribute(std::string_view name, std::span<const std::string> values);  // string array

  // --- frames: /frames/NNNNNN, one particle snapshot each ---
  // time in s (not decreasing); step the step count; particle_count the N of this frame's fields.
  void begin_frame(double time, std::int64_t step, std::size_t particle_count);
  // values: particle_count * components doubles, particle-major (row i = particle i); vectors have
  // components = D, tensors D*D in row-major order (pack.hpp). name: letters, digits and _.
  void write_field(std::string_view name, std::span<const double> values, std::size_t components,
                   std::string_view unit);
  // A rigid body's surface at the frame's instant, in the frame's /impactors/KK group (KK the
  // body's index, two digits or more) and in result.xdmf as a grid of its own: vertices in the world
  // (vertex_count * D doubles, m); cells: in 2D the outline, one polygon of vertex_count indices
  // in order; in 3D triangles, 3 indices each; the rigid motion's velocity at each vertex (m/s,
  // vertex_count * D) and the body's angular velocity (3 values, rad/s).
  void write_surface(std::size_t index, std::string_view name, std::span<const double> vertices,
                     std::span<const std::int64_t> cells, std::span<const double> velocity,
                     std::span<const double> angular_velocity);
  // Requires a "position" field of D components. Commits the frame, then rewrites result.xdmf.
  void end_frame();

  // --- time series: /time_series/NAME, one row per sample ---
  void begin_sample(double time);  // s, not decreasing; becomes the sample's row of "time"
  // name: segments of letters, digits, _ . - separated by '/' (groups); "time" is taken. The
  // first append fixes the values per row (1: shape (rows,), k > 1: (rows, k)) and the unit.
  void append_series(std::string_view name, std::span<const double> values, std::string_view unit);
  void append_series(std::string_view name, double value, std::string_view unit) {
    append_series(name, std::span<const double>(&value, 1), unit);
  }
  void end_sample();  // commits the sample's rows

  std::size_t frame_count() const;   // committed frames
  std::size_t sample_count() const;  // committed samples
  int dimension() const;
  const std::filesystem::path& h5_path() const;    // DIR/result.h5
  const std::filesystem::path& xdmf_path() const;  // DIR/result.xdmf

  // Discards a frame or sample still open, brings both store copies up to date and closes them.
  // Throws OutputError on failure.
  void close();

 private:
  struct State;
  explicit Recorder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Path of frame `index` inside result.h5: "/frames/000042".
std::string frame_group_name(std::size_t index);
// The frame's own file, relative to DIR: "frames/000042.h5".
std::string frame_file_name(std::size_t index);

}  // namespace grit::output
