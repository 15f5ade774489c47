#pragma once
// A table of named columns with units (one row per run of a sweep), written as CSV and as HDF5.
// Both files are replaced atomically, so a reader (or a sweep killed while writing) sees the old
// table or the new one.
//
// HDF5 layout: one 1-D dataset per column at the root, in the order given by the root attribute
// `columns`; each dataset has the string attributes `unit` and `description`. Reals are float64,
// integers int64, texts variable-length UTF-8 strings (h5py: `f[name].asstr()[...]`).
// CSV: a header line of the column names, then one line per row; reals in their shortest
// round-trip form (they read back bit-identical), NaN as "nan"; texts quoted (RFC 4180) when they
// hold a comma, a quote or a line break.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace grit::output {

struct TableColumn {
  std::string name, unit, description;  // unit "1" for plain numbers, "" for texts
  std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::string>> values;
  std::size_t rows() const;
};

using TableAttribute = std::pair<std::string, std::variant<std::string, double, std::int64_t, std::vector<std::string>>>;

// A 2-D array of reals beside the columns (the surface profiles of a sequence): rows x cols, row-major;
// `path` may name groups ("profiles/surface"), made as needed. cols = 0 writes a 1-D dataset of `rows`.
struct TableArray {
  std::string path, unit, description;
  std::size_t rows = 0, cols = 0;
  std::vector<double> values;
};

// Both throw std::invalid_argument when the columns differ in length or a name repeats, and
// OutputError naming the file when it cannot be written. units_in_header: the header names a
// column with a unit "name [unit]" (the sequence table), else just "name" (the sweep table).
void write_table_csv(const std::filesystem::path& path, std::span<const TableColumn> columns,
                     bool units_in_header = false);
void write_table_hdf5(const std::filesystem::path& path, std::span<const TableColumn> columns,
                      std::span<const TableAttribute> root_attributes, std::span<const TableArray> arrays = {});

// A real as the CSV writes it: the shortest text that reads back as the same double.
std::string table_number_text(double x);

}  // namespace grit::output
