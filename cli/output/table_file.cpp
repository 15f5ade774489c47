#include "cli/output/table_file.hpp"

#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "cli/output/atomic_file.hpp"
#include "cli/output/hdf5_handle.hpp"

namespace grit::output {
using h5::check;
using h5::Handle;

std::size_t TableColumn::rows() const {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

namespace {

void check_shape(const std::filesystem::path& path, std::span<const TableColumn> columns) {
  std::set<std::string> names;
  for (const TableColumn& c : columns) {
    if (!names.insert(c.name).second)
      throw std::invalid_argument(path.string() + ": column '" + c.name + "' appears twice");
    if (c.rows() != columns.front().rows())
      throw std::invalid_argument(path.string() + ": column '" + c.name + "' has " + std::to_string(c.rows()) +
                                  " rows, column '" + columns.front().name + "' " +
                                  std::to_string(columns.front().rows()));
  }
}

std::string csv_text(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

Handle string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

void write_column(hid_t file, const TableColumn& c, const std::filesystem::path& path) {
  const hsize_t rows = c.rows();
  Handle space(H5Screate_simple(1, &rows, nullptr), H5Sclose);
  static const double nothing = 0.0;  // HDF5 refuses a null buffer even for zero rows
  auto write = [&](hid_t file_type, hid_t memory_type, const void* data) {
    Handle dataset(check(H5Dcreate2(file, c.name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         path, "cannot create column " + c.name),
                   H5Dclose);
    if (H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows ? data : &nothing) < 0)
      h5::fail(path, "cannot write column " + c.name);
    h5::write_attribute(dataset.get(), "unit", std::string_view(c.unit), path);
    h5::write_attribute(dataset.get(), "description", std::string_view(c.description), path);
  };
  if (const auto* reals = std::get_if<std::vector<double>>(&c.values)) {
    write(H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, reals->data());
  } else if (const auto* integers = std::get_if<std::vector<std::int64_t>>(&c.values)) {
    write(H5T_STD_I64LE, H5T_NATIVE_INT64, integers->data());
  } else {
    const auto& texts = std::get<std::vector<std::string>>(c.values);
    std::vector<const char*> pointers;
    for (const std::string& t : texts) pointers.push_back(t.c_str());
    Handle type = string_type();
    write(type.get(), type.get(), pointers.data());
  }
}

void write_array(hid_t file, const TableArray& a, const std::filesystem::path& path) {
  const std::size_t count = a.cols == 0 ? a.rows : a.rows * a.cols;
  if (a.values.size() != count)
    throw std::invalid_argument(path.string() + ": array '" + a.path + "' has " + std::to_string(a.values.size()) +
                                " values for " + std::to_string(a.rows) + " x " + std::to_string(a.cols));
  const hsize_t dims[2] = {a.rows, a.cols};
  Handle space(H5Screate_simple(a.cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle dataset(check(H5Dcreate2(file, a.path.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(), H5P_DEFAULT,
                                  H5P_DEFAULT),
                       path, "cannot create array " + a.path),
                 H5Dclose);
  static const double nothing = 0.0;
  if (H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, count ? a.values.data() : &nothing) < 0)
    h5::fail(path, "cannot write array " + a.path);
  h5::write_attribute(dataset.get(), "unit", std::string_view(a.unit), path);
  h5::write_attribute(dataset.get(), "description", std::string_view(a.description), path);
}

}  // namespace

std::string table_number_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

void write_table_csv(const std::filesystem::path& path, std::span<const TableColumn> columns, bool units_in_header) {
  check_shape(path, columns);
  std::string out;
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (j) out += ',';
    const TableColumn& c = columns[j];
    out += csv_text(units_in_header && !c.unit.empty() ? c.name + " [" + c.unit + "]" : c.name);
  }
  out += "\n";
  const std::size_t rows = columns.empty() ? 0 : columns.front().rows();
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) out += ",";
      const auto& v = columns[j].values;
      if (const auto* reals = std::get_if<std::vector<double>>(&v)) out += table_number_text((*reals)[i]);
      else if (const auto* integers = std::get_if<std::vector<std::int64_t>>(&v)) out += std::to_string((*integers)[i]);
      else out += csv_text(std::get<std::vector<std::string>>(v)[i]);
    }
    out += "\n";
  }
  write_file_atomically(path, out);
}

void write_table_hdf5(const std::filesystem::path& path, std::span<const TableColumn> columns,
                      std::span<const TableAttribute> root_attributes, std::span<const TableArray> arrays) {
  check_shape(path, columns);
  h5::QuietErrors quiet;
  // Built in memory (HDF5's core driver), then written in one piece through a rename: a table is
  // small (kilobytes per hundred runs), and no reader ever sees a half-written file.
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), path, "cannot create a file access list"), H5Pclose);
  check(H5Pset_fapl_core(fapl.get(), 64 * 1024, 0), path, "cannot set up an in-memory file");
  Handle file(check(H5Fcreate("table-in-memory.h5", H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), path, "cannot create"),
              H5Fclose);
  std::vector<std::string> names;
  for (const TableColumn& c : columns) names.push_back(c.name);
  h5::write_attribute(file.get(), "columns", std::span<const std::string>(names), path);
  for (const auto& [name, value] : root_attributes)
    std::visit([&](const auto& v) { h5::write_attribute(file.get(), name, h5::AttributeValue(v), path); }, value);
  for (const TableColumn& c : columns) write_column(file.get(), c, path);
  for (const TableArray& a : arrays) write_array(file.get(), a, path);
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush");
  const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
  if (size <= 0) h5::fail(path, "cannot size the file image");
  std::vector<std::byte> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file.get(), image.data(), image.size()) != size) h5::fail(path, "cannot copy the file image");
  write_file_atomically(path, image);
}

}  // namespace grit::output
