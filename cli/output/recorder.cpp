#include "cli/output/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>

#include "cli/output/atomic_file.hpp"
#include "cli/output/directory_lock.hpp"
#include "cli/output/error.hpp"
#include "cli/output/hdf5_handle.hpp"
#include "cli/output/result_store.hpp"
#include "cli/output/xdmf.hpp"

// Kill safety (docs/output.md, section 4): nothing a reader can reach is modified in place. Each
// frame is its own file, written under a temporary name and renamed when complete; the frame
// list and the time series are committed through ResultStore (two copies, result.h5 names the
// complete one).

namespace grit::output {
namespace fs = std::filesystem;
using h5::AttributeValue;
using h5::check;
using h5::close_file;
using h5::create_file;
using h5::extent;
using h5::Handle;
using h5::link_names;
using h5::open_file;

namespace {

constexpr const char* h5_name = "result.h5";
constexpr const char* xdmf_name = "result.xdmf";
constexpr hsize_t field_chunk_rows = 65536;  // compressed frames only

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

void check_field_name(std::string_view name, const fs::path& file) {
  if (name.empty() || !std::all_of(name.begin(), name.end(), is_word_char))
    throw std::invalid_argument(file.string() + ": field name \"" + std::string(name) +
                                "\" must be letters, digits and _");
}

// Segments start with a letter, digit or _, so "." and ".." never reach HDF5 as path parts.
void check_series_name(std::string_view name, const fs::path& file) {
  bool ok = !name.empty();
  std::size_t start = 0;
  while (ok && start <= name.size()) {
    const std::size_t end = std::min(name.find('/', start), name.size());
    const std::string_view segment = name.substr(start, end - start);
    ok = !segment.empty() && is_word_char(segment[0]) &&
         std::all_of(segment.begin(), segment.end(), [](char c) { return is_word_char(c) || c == '.' || c == '-'; });
    start = end + 1;
  }
  if (!ok)
    throw std::invalid_argument(file.string() + ": series name \"" + std::string(name) +
                                "\" must be segments of letters, digits, _ . - separated by /");
}

// "a/b" may not be both a series and a group holding another series.
bool nests(std::string_view a, std::string_view b) {
  const auto inside = [](std::string_view outer, std::string_view inner) {
    return inner.size() > outer.size() && inner.substr(0, outer.size()) == outer && inner[outer.size()] == '/';
  };
  return inside(a, b) || inside(b, a);
}

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g s", t);
  return text;
}

std::string frame_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

void rename_file(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw OutputError(to.string() + ": cannot rename " + from.string() + " to it: " + error.message());
}

// Index of a frame file name "NNNNNN.h5" or "NNNNNN.h5.tmp", or -1.
long frame_file_index(const std::string& name) {
  const auto dot = name.find('.');
  if (dot == 0 || dot == std::string::npos || dot > 18) return -1;
  const std::string rest = name.substr(dot);
  if (rest != ".h5" && rest != ".h5.tmp") return -1;
  if (!std::all_of(name.begin(), name.begin() + static_cast<long>(dot), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stol(name.substr(0, dot));
}

// Removes the frame files of an old run from index `first` on (only files named like ours).
void remove_frame_files(const fs::path& frames, std::size_t first) {
  std::error_code error;
  std::vector<fs::path> doomed;  // collected first: no removal while the folder is being read
  for (const auto& entry : fs::directory_iterator(frames, error)) {
    const long index = frame_file_index(entry.path().filename().string());
    if (index >= 0 && static_cast<std::size_t>(index) >= first) doomed.push_back(entry.path());
  }
  for (const fs::path& path : doomed) fs::remove(path, error);
}

// One dataset of doubles or int64s, shape `dims` (rank 1 or 2), without compression.
template <class T>
void write_array(hid_t location, const std::string& name, std::span<const T> values, std::vector<hsize_t> dims,
                 const fs::path& file) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const hid_t file_type = std::is_same_v<T, double> ? H5T_IEEE_F64LE : H5T_STD_I64LE;
  const hid_t memory_type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
  Handle dataset(check(H5Dcreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       file, "cannot create " + name),
                 H5Dclose);
  if (!values.empty() && H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    h5::fail(file, "cannot write " + name);
}

// Writes DIR/frames/polyvertex.h5 (replaced atomically) with the vertex list 0 .. n-1 for every
// particle count n the frames have, unless `written` already holds exactly those counts.
void write_polyvertex(const fs::path& directory, const std::vector<XdmfFrame>& frames, std::vector<std::size_t>& written) {
  std::vector<std::size_t> counts;
  for (const XdmfFrame& f : frames) counts.push_back(f.particle_count);
  std::sort(counts.begin(), counts.end());
  counts.erase(std::unique(counts.begin(), counts.end()), counts.end());
  if (counts == written || counts.empty()) return;
  const fs::path path = directory / polyvertex_file, tmp = temporary_path(path);
  Handle file = create_file(tmp);
  std::vector<std::int64_t> index;
  for (const std::size_t n : counts) {
    index.resize(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = static_cast<std::int64_t>(i);
    write_array<std::int64_t>(file.get(), polyvertex_dataset(n), index, {n}, tmp);
  }
  close_file(file, tmp);
  rename_file(tmp, path);
  written = std::move(counts);
}

struct PendingRow {
  std::string name;
  std::vector<double> values;
  std::string unit;
};

// Refuses a folder that holds files no grit run wrote: grit replaces result.h5, summary.json and the
// frames of a folder it writes into, so it must only ever do that in its own. Its own folders carry
// kOwnerMark (or store/lock, which every grit output folder has held).
void claim_output_folder(const fs::path& directory) {
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_directory(directory, error))
    throw OutputError(directory.string() + ": not a folder: --out takes a folder (new, empty or written by grit)");
  const bool empty = !fs::exists(directory, error) || fs::is_empty(directory, error);
  if (!empty && !fs::exists(directory / kOwnerMark, error) && !fs::exists(directory / "store" / "lock", error))
    throw OutputError(directory.string() + ": holds files that no grit run wrote (there is no " + kOwnerMark +
                      "); grit replaces the result files of a folder it writes into, so it writes only into a new "
                      "or empty folder or one a grit run wrote");
  fs::create_directories(directory, error);
  if (error) throw OutputError(directory.string() + ": cannot create the output folder: " + error.message());
  if (!fs::exists(directory / kOwnerMark, error)) {
    std::ofstream mark(directory / kOwnerMark);
    mark << "This folder is a grit output folder: a later `grit run` into it replaces its result files.\n";
    if (!mark) throw OutputError((directory / kOwnerMark).string() + ": cannot write the output folder's mark");
  }
}

}  // namespace

std::string frame_group_name(std::size_t index) { return "/frames/" + frame_name(index); }
std::string frame_file_name(std::size_t index) { return "frames/" + frame_name(index) + ".h5"; }

struct Recorder::State {
  fs::path directory, h5, xdmf;
  int dimension = 0;
  RecorderOptions options;
  bool open = false;
  DirectoryLock lock;  // taken before anything in DIR is touched
  ResultStore store;

  std::vector<XdmfFrame> frames;  // committed
  std::vector<std::size_t> polyvertex_counts;  // particle counts frames/polyvertex.h5 holds
  SeriesMap series;               // committed samples
  std::size_t samples = 0;

  bool in_frame = false;
  Handle frame_file;
  fs::path frame_path, frame_tmp;
  XdmfFrame current;

  bool in_sample = false;
  double sample_time = 0.0;
  std::vector<PendingRow> pending;

  static std::unique_ptr<State> make(const fs::path& directory, int dimension, RecorderOptions options) {
    auto s = std::make_unique<State>();
    s->directory = directory;
    s->h5 = directory / h5_name;
    s->xdmf = directory / xdmf_name;
    s->dimension = dimension;
    s->options = options;
    if (dimension != 2 && dimension != 3)
      throw std::invalid_argument(s->h5.string() + ": dimension " + std::to_string(dimension) + " (accepted: 2, 3)");
    if (options.compression_level < 0 || options.compression_level > 9)
      throw std::invalid_argument(s->h5.string() + ": compression_level " + std::to_string(options.compression_level) +
                                  " (accepted: 0 to 9)");
    return s;
  }

  void require_open() const {
    if (!open) throw std::logic_error(h5.string() + ": the recorder is closed");
  }

  void set_attribute(std::string_view name, AttributeValue value) {
    require_open();
    if (name.empty() || std::find(std::begin(reserved_attributes), std::end(reserved_attributes), name) !=
                            std::end(reserved_attributes))
      throw std::invalid_argument(h5.string() + ": attribute name \"" + std::string(name) + "\" is empty or reserved");
    h5::QuietErrors quiet;
    Metadata metadata = store.metadata();
    auto it = std::find_if(metadata.begin(), metadata.end(), [&](const auto& a) { return a.first == name; });
    if (it != metadata.end()) it->second = std::move(value);
    else metadata.emplace_back(std::string(name), std::move(value));
    store.set_metadata(std::move(metadata));
  }

  void discard_frame() {
    frame_file.reset();
    std::error_code error;
    fs::remove(frame_tmp, error);
    in_frame = false;
  }
};

Recorder::Recorder(std::unique_ptr<State> state) : state_(std::move(state)) {}
Recorder::Recorder(Recorder&&) noexcept = default;
Recorder& Recorder::operator=(Recorder&&) noexcept = default;

Recorder::~Recorder() {
  try {
    close();
  } catch (...) {
    // A destructor cannot report; close() explicitly to see errors.
  }
}

Recorder Recorder::create(const fs::path& directory, int dimension, RecorderOptions options) {
  claim_output_folder(directory);
  auto s = State::make(directory, dimension, options);
  h5::QuietErrors quiet;
  std::error_code error;
  for (const fs::path& folder : {directory / "frames", directory / "store"}) {
    fs::create_directories(folder, error);
    if (error) throw OutputError(folder.string() + ": cannot create the output folder: " + error.message());
  }
  s->lock = DirectoryLock(directory / "store" / "lock");
  // What an earlier run left would be mixed with this one.
  for (const fs::path& old : {s->xdmf, s->h5, temporary_path(s->h5), temporary_path(s->xdmf)}) fs::remove(old, error);
  remove_frame_files(directory / "frames", 0);
  s->store = ResultStore(directory, dimension, -1, {});
  s->open = true;
  s->store.commit(s->frames, s->series);
  return Recorder(std::move(s));
}

Recorder Recorder::resume(const fs::path& directory, int dimension, double resume_time, RecorderOptions options) {
  return resume(directory, dimension, ResumePoint{resume_time}, options);
}

Recorder Recorder::resume(const fs::path& directory, int dimension, ResumePoint at, RecorderOptions options) {
  const double resume_time = at.time;
  auto s = State::make(directory, dimension, options);
  h5::QuietErrors quiet;
  if (!fs::exists(s->h5)) throw OutputError(s->h5.string() + ": cannot resume: the file does not exist");
  s->lock = DirectoryLock(directory / "store" / "lock");  // before reading: no writer may be at work
  StoredResult stored = read_stored_result(directory, dimension);
  s->series = std::move(stored.series);

  // Keep the samples and frames up to resume_time.
  if (auto time = s->series.find("time"); time != s->series.end()) {
    const auto& t = time->second.values;
    s->samples = static_cast<std::size_t>(
        std::find_if(t.begin(), t.end(), [&](double v) { return v > resume_time || (!at.keep_sample && v == resume_time); }) -
        t.begin());
    for (auto& [name, series] : s->series) series.values.resize(std::min(series.values.size(), s->samples * series.components));
  }
  for (std::size_t i = 0; i < stored.frames; ++i) {
    const fs::path path = directory / frame_file_name(i);
    Handle file = open_file(path);
    XdmfFrame frame{frame_name(i), frame_file_name(i), h5::read_double_attribute(file.get(), "time", path),
                    static_cast<std::size_t>(h5::read_int_attribute(file.get(), "particle_count", path)), {}, {}};
    if (frame.time > resume_time || (!at.keep_frame && frame.time == resume_time)) break;
    for (const std::string& field : link_names(file.get(), path)) {
      if (field == "impactors") continue;  // the surfaces, read below
      Handle dataset(check(H5Dopen2(file.get(), field.c_str(), H5P_DEFAULT), path, "cannot open " + field), H5Dclose);
      const auto dims = extent(dataset.get());
      frame.fields.push_back({field, dims.size() == 2 ? dims[1] : 1});
    }
    if (H5Lexists(file.get(), "impactors", H5P_DEFAULT) > 0) {
      Handle bodies(check(H5Gopen2(file.get(), "impactors", H5P_DEFAULT), path, "cannot open impactors"), H5Gclose);
      for (const std::string& index : link_names(bodies.get(), path)) {
        const std::string group = "impactors/" + index;
        Handle g(check(H5Gopen2(file.get(), group.c_str(), H5P_DEFAULT), path, "cannot open " + group), H5Gclose);
        Handle v(check(H5Dopen2(g.get(), "vertices", H5P_DEFAULT), path, "cannot open " + group + "/vertices"), H5Dclose);
        Handle c(check(H5Dopen2(g.get(), "cells", H5P_DEFAULT), path, "cannot open " + group + "/cells"), H5Dclose);
        frame.surfaces.push_back({static_cast<std::size_t>(std::stoul(index)),
                                  h5::read_string_attribute(g.get(), "name", path), group, extent(v.get())[0],
                                  extent(c.get())[0]});
      }
    }
    s->frames.push_back(std::move(frame));
  }
  // The other copy is rebuilt and named first; only then is the old named copy rewritten, and
  // only once neither result.h5 nor the sidecar reaches the later frames are their files removed.
  s->store = ResultStore(directory, dimension, stored.named, std::move(stored.metadata));
  s->open = true;
  s->store.commit(s->frames, s->series);
  std::error_code error;
  if (s->frames.empty()) fs::remove(s->xdmf, error);
  else write_polyvertex(directory, s->frames, s->polyvertex_counts), write_xdmf(s->xdmf, dimension, s->frames);
  remove_frame_files(directory / "frames", s->frames.size());
  return Recorder(std::move(s));
}

void Recorder::set_attribute(std::string_view name, std::string_view value) { state_->set_attribute(name, std::string(value)); }
void Recorder::set_attribute(std::string_view name, double value) { state_->set_attribute(name, value); }
void Recorder::set_attribute(std::string_view name, std::int64_t value) { state_->set_attribute(name, value); }
void Recorder::set_attribute(std::string_view name, std::span<const double> values) {
  state_->set_attribute(name, std::vector<double>(values.begin(), values.end()));
}
void Recorder::set_attribute(std::string_view name, std::span<const std::string> values) {
  state_->set_attribute(name, std::vector<std::string>(values.begin(), values.end()));
}

void Recorder::begin_frame(double time, std::int64_t step, std::size_t particle_count) {
  State& s = *state_;
  s.require_open();
  if (s.in_frame) throw std::logic_error(s.h5.string() + ": begin_frame while frame " + s.current.name + " is open");
  if (!std::isfinite(time) || (!s.frames.empty() && time < s.frames.back().time))
    throw std::invalid_argument(s.h5.string() + ": frame time " + seconds(time) + " is not finite or before the last frame's " +
                                (s.frames.empty() ? "" : seconds(s.frames.back().time)));
  h5::QuietErrors quiet;
  const std::size_t index = s.frames.size();
  s.current = XdmfFrame{frame_name(index), frame_file_name(index), time, particle_count, {}, {}};
  s.frame_path = s.directory / s.current.file;
  s.frame_tmp = temporary_path(s.frame_path);
  s.frame_file = create_file(s.frame_tmp);
  s.in_frame = true;
  h5::write_attribute(s.frame_file.get(), "time", time, s.frame_tmp);
  h5::write_attribute(s.frame_file.get(), "step", step, s.frame_tmp);
  h5::write_attribute(s.frame_file.get(), "particle_count", static_cast<std::int64_t>(particle_count), s.frame_tmp);
}

void Recorder::write_field(std::string_view name, std::span<const double> values, std::size_t components,
                           std::string_view unit) {
  State& s = *state_;
  s.require_open();
  if (!s.in_frame) throw std::logic_error(s.h5.string() + ": write_field(\"" + std::string(name) + "\") outside a frame");
  check_field_name(name, s.h5);
  const std::string where = s.frame_path.string() + ": " + std::string(name);
  const std::size_t n = s.current.particle_count;
  if (components == 0 || values.size() != n * components)
    throw std::invalid_argument(where + ": " + std::to_string(values.size()) + " values for " + std::to_string(n) +
                                " particles x " + std::to_string(components) + " components");
  for (const XdmfField& f : s.current.fields)
    if (f.name == name) throw std::invalid_argument(where + " written twice");

  h5::QuietErrors quiet;
  const int rank = components == 1 ? 1 : 2;
  const hsize_t dims[2] = {n, components};
  Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (s.options.compression_level > 0 && n > 0) {
    const hsize_t chunk[2] = {std::min<hsize_t>(n, field_chunk_rows), components};
    H5Pset_chunk(dcpl.get(), rank, chunk);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), static_cast<unsigned>(s.options.compression_level));
  }
  const std::string dataset_name(name);
  Handle dataset(check(H5Dcreate2(s.frame_file.get(), dataset_name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                  dcpl.get(), H5P_DEFAULT),
                       s.frame_tmp, "cannot create " + dataset_name),
                 H5Dclose);
  if (n > 0 && H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    h5::fail(s.frame_tmp, "cannot write " + dataset_name);
  h5::write_attribute(dataset.get(), "unit", unit, s.frame_tmp);
  s.current.fields.push_back({dataset_name, components});
}

namespace {

std::string surface_group(std::size_t index) {
  std::string digits = std::to_string(index);
  if (digits.size() < 2) digits.insert(0, 2 - digits.size(), '0');
  return "impactors/" + digits;
}

}  // namespace

void Recorder::write_surface(std::size_t index, std::string_view name, std::span<const double> vertices,
                             std::span<const std::int64_t> cells, std::span<const double> velocity,
                             std::span<const double> angular_velocity) {
  State& s = *state_;
  s.require_open();
  const std::string group = surface_group(index);
  const std::string where = s.frame_path.string() + ": " + group;
  if (!s.in_frame) throw std::logic_error(s.h5.string() + ": write_surface(" + group + ") outside a frame");
  const std::size_t d = static_cast<std::size_t>(s.dimension);
  const std::size_t m = vertices.size() / d;
  const std::size_t per_cell = s.dimension == 2 ? m : 3;
  if (m == 0 || vertices.size() != m * d || velocity.size() != m * d || angular_velocity.size() != 3 ||
      cells.empty() || cells.size() % per_cell != 0)
    throw std::invalid_argument(where + ": " + std::to_string(vertices.size()) + " vertex values, " +
                                std::to_string(cells.size()) + " cell indices, " + std::to_string(velocity.size()) +
                                " velocity values: accepted M x D vertices and velocities, 3 angular velocities, and " +
                                (s.dimension == 2 ? "one polygon of M indices" : "triangles of 3 indices"));
  for (const std::int64_t c : cells)
    if (c < 0 || static_cast<std::size_t>(c) >= m)
      throw std::invalid_argument(where + ": cell index " + std::to_string(c) + " outside 0.." + std::to_string(m - 1));
  for (const XdmfSurface& other : s.current.surfaces)
    if (other.index == index) throw std::invalid_argument(where + " written twice");
  h5::QuietErrors quiet;
  if (s.current.surfaces.empty())
    Handle(check(H5Gcreate2(s.frame_file.get(), "impactors", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), s.frame_tmp,
                 "cannot create group impactors"),
           H5Gclose);
  Handle g(check(H5Gcreate2(s.frame_file.get(), group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), s.frame_tmp,
                 "cannot create group " + group),
           H5Gclose);
  h5::write_attribute(g.get(), "name", name, s.frame_tmp);
  write_array<double>(g.get(), "vertices", vertices, {m, d}, s.frame_tmp);
  write_array<std::int64_t>(g.get(), "cells", cells, {cells.size() / per_cell, per_cell}, s.frame_tmp);
  write_array<double>(g.get(), "velocity", velocity, {m, d}, s.frame_tmp);
  std::vector<double> omega(3 * m);
  for (std::size_t i = 0; i < m; ++i) std::copy(angular_velocity.begin(), angular_velocity.end(), omega.begin() + 3 * i);
  write_array<double>(g.get(), "angular_velocity", std::span<const double>(omega), {m, 3}, s.frame_tmp);
  s.current.surfaces.push_back({index, std::string(name), group, m, cells.size() / per_cell});
}

void Recorder::end_frame() {
  State& s = *state_;
  s.require_open();
  if (!s.in_frame) throw std::logic_error(s.h5.string() + ": end_frame without begin_frame");
  const bool has_position = std::any_of(s.current.fields.begin(), s.current.fields.end(), [&](const XdmfField& f) {
    return f.name == "position" && f.components == static_cast<std::size_t>(s.dimension);
  });
  h5::QuietErrors quiet;
  if (!has_position) {
    s.discard_frame();
    throw std::logic_error(s.h5.string() + ": frame " + s.current.name + " has no \"position\" field with " +
                           std::to_string(s.dimension) + " components; the frame was discarded");
  }
  close_file(s.frame_file, s.frame_tmp);
  s.in_frame = false;
  rename_file(s.frame_tmp, s.frame_path);  // the frame file is complete or absent
  // Fields by name, the order a resumed run reads them back in (HDF5 lists links by name): a resumed
  // run's sidecar is then byte-identical to an uninterrupted one's.
  std::sort(s.current.fields.begin(), s.current.fields.end(),
            [](const XdmfField& a, const XdmfField& b) { return a.name < b.name; });
  s.frames.push_back(std::move(s.current));
  s.store.commit(s.frames, s.series);
  write_polyvertex(s.directory, s.frames, s.polyvertex_counts);  // before the sidecar that names it
  write_xdmf(s.xdmf, s.dimension, s.frames);
}

void Recorder::begin_sample(double time) {
  State& s = *state_;
  s.require_open();
  if (s.in_sample) throw std::logic_error(s.h5.string() + ": begin_sample while a sample is open");
  const auto t = s.series.find("time");
  if (!std::isfinite(time) || (t != s.series.end() && !t->second.values.empty() && time < t->second.values.back()))
    throw std::invalid_argument(s.h5.string() + ": sample time " + seconds(time) +
                                " is not finite or before the last sample's");
  s.in_sample = true;
  s.sample_time = time;
  s.pending.clear();
}

void Recorder::append_series(std::string_view name, std::span<const double> values, std::string_view unit) {
  State& s = *state_;
  s.require_open();
  const std::string where = s.h5.string() + ": series " + std::string(name);
  if (!s.in_sample) throw std::logic_error(where + ": append_series outside begin_sample/end_sample");
  check_series_name(name, s.h5);
  if (name == "time") throw std::invalid_argument(where + ": \"time\" is written by begin_sample");
  if (values.empty()) throw std::invalid_argument(where + ": no values");
  for (const PendingRow& row : s.pending) {
    if (row.name == name) throw std::invalid_argument(where + ": appended twice in one sample");
    if (nests(row.name, name)) throw std::invalid_argument(where + " and " + row.name + " cannot both be series");
  }
  if (auto it = s.series.find(name); it != s.series.end()) {
    if (it->second.components != values.size() || it->second.unit != unit)
      throw std::invalid_argument(where + " holds " + std::to_string(it->second.components) + " value(s) per row in " +
                                  it->second.unit + "; this append gives " + std::to_string(values.size()) + " in " +
                                  std::string(unit));
  } else {
    for (const auto& [other, series] : s.series)
      if (nests(other, name)) throw std::invalid_argument(where + " and " + other + " cannot both be series");
  }
  s.pending.push_back({std::string(name), std::vector<double>(values.begin(), values.end()), std::string(unit)});
}

void Recorder::end_sample() {
  State& s = *state_;
  s.require_open();
  if (!s.in_sample) throw std::logic_error(s.h5.string() + ": end_sample without begin_sample");
  constexpr double missing = std::numeric_limits<double>::quiet_NaN();
  s.pending.push_back({"time", {s.sample_time}, "s"});
  for (PendingRow& row : s.pending) {
    auto it = s.series.find(row.name);
    if (it == s.series.end()) {  // new: NaN for the samples before it existed
      SeriesData series{row.unit, row.values.size(), std::vector<double>(s.samples * row.values.size(), missing)};
      it = s.series.emplace(row.name, std::move(series)).first;
    }
    it->second.values.insert(it->second.values.end(), row.values.begin(), row.values.end());
  }
  for (auto& [name, series] : s.series)
    if (series.rows() == s.samples) series.values.insert(series.values.end(), series.components, missing);
  ++s.samples;
  s.pending.clear();
  s.in_sample = false;
  h5::QuietErrors quiet;
  s.store.commit(s.frames, s.series);
}

std::size_t Recorder::frame_count() const { return state_->frames.size(); }
std::size_t Recorder::sample_count() const { return state_->samples; }
int Recorder::dimension() const { return state_->dimension; }
const fs::path& Recorder::h5_path() const { return state_->h5; }
const fs::path& Recorder::xdmf_path() const { return state_->xdmf; }

void Recorder::close() {
  if (!state_ || !state_->open) return;
  State& s = *state_;
  s.open = false;
  h5::QuietErrors quiet;
  if (s.in_frame) s.discard_frame();
  s.in_sample = false;
  s.pending.clear();
  s.store.close(s.frames, s.series);  // both copies equal: either can be named after a restart
  s.lock = DirectoryLock();
}

}  // namespace grit::output
