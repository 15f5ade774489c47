#include "tests/support/h5_read.hpp"

#include <stdexcept>

namespace grit::output::testing {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("h5 test reader: " + what);
}

// Open the object, then its attribute: H5Aopen_by_name through an external link reads
// variable-length strings from the wrong file's heap in HDF5 1.10.8 (h5py opens objects first too).
hid_t open_attribute(hid_t file, const std::string& path, const std::string& name) {
  const hid_t object = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  if (object < 0) return -1;
  const hid_t attribute = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  H5Oclose(object);  // the attribute keeps what it needs open
  return attribute;
}

hid_t vlen_string() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

}  // namespace

H5Reader::H5Reader(const std::filesystem::path& file) {
  file_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  require(file_ >= 0, "cannot open " + file.string());
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5Reader::exists(const std::string& path) const {
  if (path == "/") return true;
  std::size_t end = 0;
  while (end != std::string::npos) {
    end = path.find('/', end + 1);
    if (H5Lexists(file_, path.substr(0, end).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Oexists_by_name(file_, path.c_str(), H5P_DEFAULT) > 0;
}

bool H5Reader::is_dataset(const std::string& path) const {
  if (!exists(path)) return false;
  const hid_t object = H5Oopen(file_, path.c_str(), H5P_DEFAULT);
  if (object < 0) return false;
  const bool dataset = H5Iget_type(object) == H5I_DATASET;
  H5Oclose(object);
  return dataset;
}

std::vector<hsize_t> H5Reader::dims(const std::string& dataset) const {
  const hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  require(d >= 0, "cannot open dataset " + dataset);
  const hid_t space = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> out(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, out.data(), nullptr);
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

std::vector<double> H5Reader::doubles(const std::string& dataset) const {
  std::size_t count = 1;
  for (hsize_t n : dims(dataset)) count *= n;
  std::vector<double> out(count);
  const hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  require(d >= 0, "cannot open dataset " + dataset);
  const herr_t rc = count ? H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Dclose(d);
  require(rc >= 0, "cannot read dataset " + dataset);
  return out;
}

std::vector<std::string> H5Reader::strings(const std::string& dataset) const {
  std::size_t count = 1;
  for (hsize_t n : dims(dataset)) count *= n;
  std::vector<char*> pointers(count, nullptr);
  const hid_t d = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  require(d >= 0, "cannot open dataset " + dataset);
  const hid_t type = vlen_string();
  const herr_t rc = count ? H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) : 0;
  H5Tclose(type);
  H5Dclose(d);
  require(rc >= 0, "cannot read dataset " + dataset);
  std::vector<std::string> out;
  for (char* p : pointers) out.emplace_back(p ? p : ""), H5free_memory(p);
  return out;
}

std::vector<std::string> H5Reader::links(const std::string& group) const {
  const hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
  require(g >= 0, "cannot open group " + group);
  H5G_info_t info;
  H5Gget_info(g, &info);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name, H5P_DEFAULT);
    out.emplace_back(name);
  }
  H5Gclose(g);
  return out;
}

bool H5Reader::has_attribute(const std::string& path, const std::string& name) const {
  const hid_t attribute = open_attribute(file_, path, name);
  if (attribute < 0) return false;
  H5Aclose(attribute);
  return true;
}

std::string H5Reader::string_attribute(const std::string& path, const std::string& name) const {
  const hid_t a = open_attribute(file_, path, name);
  require(a >= 0, "no attribute " + name + " on " + path);
  const hid_t type = vlen_string();
  char* text = nullptr;
  const herr_t rc = H5Aread(a, type, &text);
  H5Tclose(type);
  H5Aclose(a);
  require(rc >= 0, "cannot read string attribute " + name + " on " + path);
  std::string out = text ? text : "";
  H5free_memory(text);
  return out;
}

std::vector<std::string> H5Reader::string_array_attribute(const std::string& path, const std::string& name) const {
  const hid_t a = open_attribute(file_, path, name);
  require(a >= 0, "no attribute " + name + " on " + path);
  const hid_t space = H5Aget_space(a);
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  H5Sclose(space);
  std::vector<char*> texts(n, nullptr);
  const hid_t type = vlen_string();
  const herr_t rc = n ? H5Aread(a, type, texts.data()) : 0;
  H5Tclose(type);
  H5Aclose(a);
  require(rc >= 0, "cannot read string array attribute " + name);
  std::vector<std::string> out;
  for (char* t : texts) {
    out.emplace_back(t ? t : "");
    H5free_memory(t);
  }
  return out;
}

std::vector<double> H5Reader::doubles_attribute(const std::string& path, const std::string& name) const {
  const hid_t a = open_attribute(file_, path, name);
  require(a >= 0, "no attribute " + name + " on " + path);
  const hid_t space = H5Aget_space(a);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Sclose(space);
  const herr_t rc = out.empty() ? 0 : H5Aread(a, H5T_NATIVE_DOUBLE, out.data());
  H5Aclose(a);
  require(rc >= 0, "cannot read attribute " + name);
  return out;
}

double H5Reader::double_attribute(const std::string& path, const std::string& name) const {
  const auto values = doubles_attribute(path, name);
  require(values.size() == 1, "attribute " + name + " is not a scalar");
  return values[0];
}

std::int64_t H5Reader::int_attribute(const std::string& path, const std::string& name) const {
  const hid_t a = open_attribute(file_, path, name);
  require(a >= 0, "no attribute " + name + " on " + path);
  const hid_t type = H5Aget_type(a);
  const bool integer = H5Tget_class(type) == H5T_INTEGER;
  H5Tclose(type);
  std::int64_t value = 0;
  const herr_t rc = H5Aread(a, H5T_NATIVE_INT64, &value);
  H5Aclose(a);
  require(integer && rc >= 0, "attribute " + name + " is not an integer");
  return value;
}

}  // namespace grit::output::testing
