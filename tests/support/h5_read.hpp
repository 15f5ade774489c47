#pragma once
// Test-side reading of result.h5 with the plain HDF5 C API: what a user's own program would do.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace grit::output::testing {

// Read-only file; closes on destruction. Throws std::runtime_error if it cannot be opened.
class H5Reader {
 public:
  explicit H5Reader(const std::filesystem::path& file);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;
  hid_t id() const { return file_; }

  bool exists(const std::string& path) const;  // every component of the path exists
  bool is_dataset(const std::string& path) const;
  std::vector<hsize_t> dims(const std::string& dataset) const;
  std::vector<double> doubles(const std::string& dataset) const;
  std::vector<std::string> strings(const std::string& dataset) const;  // variable-length UTF-8
  std::vector<std::string> links(const std::string& group) const;  // sorted by name

  // Attributes of the object at `path` ("/" for the root).
  bool has_attribute(const std::string& path, const std::string& name) const;
  std::string string_attribute(const std::string& path, const std::string& name) const;
  std::vector<std::string> string_array_attribute(const std::string& path, const std::string& name) const;
  double double_attribute(const std::string& path, const std::string& name) const;
  std::vector<double> doubles_attribute(const std::string& path, const std::string& name) const;
  std::int64_t int_attribute(const std::string& path, const std::string& name) const;

 private:
  hid_t file_ = -1;
};

}  // namespace grit::output::testing
