#include "tests/output/xdmf_check.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "tests/support/h5_read.hpp"
#include "tests/output/xml.hpp"

namespace grit::output::testing {
namespace {

std::vector<unsigned long long> parse_dimensions(const std::string& text) {
  std::istringstream in(text);
  std::vector<unsigned long long> dims;
  unsigned long long n;
  while (in >> n) dims.push_back(n);
  return dims;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r");
  const auto e = s.find_last_not_of(" \t\n\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

XdmfReport check_xdmf(const std::filesystem::path& xdmf, int dimension) {
  XdmfReport report;
  auto problem = [&](const std::string& p) { report.problems.push_back(p); };
  std::ifstream in(xdmf);
  if (!in) {
    problem("cannot open " + xdmf.string());
    return report;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  XmlElement root;
  try {
    root = parse_xml(buffer.str());
  } catch (const std::exception& e) {
    problem(e.what());
    return report;
  }
  if (root.name != "Xdmf") problem("root element is <" + root.name + ">, not <Xdmf>");
  const XmlElement* domain = root.child("Domain");
  const XmlElement* collection = domain ? domain->child("Grid") : nullptr;
  if (!collection || collection->attribute("GridType") != "Collection" ||
      collection->attribute("CollectionType") != "Temporal") {
    problem("no temporal collection Xdmf/Domain/Grid");
    return report;
  }
  std::map<std::string, std::unique_ptr<H5Reader>> files;
  // Returns the referenced dataset's values when `values` is set and the reference is sound.
  auto check_item = [&](const XmlElement& item, unsigned long long particles, const std::string& where,
                        const std::string& number_type = "Float", std::vector<double>* values = nullptr) {
    ++report.data_items;
    if (item.attribute("Format") != "HDF") return problem(where + ": DataItem Format is not HDF");
    if (item.attribute("NumberType") != number_type || item.attribute("Precision") != "8")
      problem(where + ": DataItem is not " + number_type + " Precision 8");
    const std::string reference = trim(item.text);
    const auto colon = reference.find(':');
    if (colon == std::string::npos) return problem(where + ": reference \"" + reference + "\" has no file:path");
    const std::string file = reference.substr(0, colon), path = reference.substr(colon + 1);
    auto& reader = files[file];
    try {
      if (!reader) reader = std::make_unique<H5Reader>(xdmf.parent_path() / file);
    } catch (const std::exception& e) {
      return problem(where + ": " + e.what());
    }
    if (!reader->is_dataset(path)) return problem(where + ": " + reference + " is not a dataset in the file");
    const auto declared = parse_dimensions(item.attribute("Dimensions"));
    const auto actual = reader->dims(path);
    if (declared != std::vector<unsigned long long>(actual.begin(), actual.end()))
      problem(where + ": " + reference + " declared Dimensions \"" + item.attribute("Dimensions") +
              "\" differ from the dataset's shape");
    if (declared.empty() || declared[0] != particles) problem(where + ": first dimension is not NumberOfElements");
    if (values) *values = reader->doubles(path);
  };
  auto check_vertices = [&](const XmlElement& item, unsigned long long particles, const std::string& where) {
    std::vector<double> index;
    check_item(item, particles, where, "Int", &index);
    if (parse_dimensions(item.attribute("Dimensions")).size() != 1) problem(where + ": the vertex list is not 1-D");
    for (std::size_t i = 0; i < index.size(); ++i)
      if (index[i] != static_cast<double>(i)) return problem(where + ": vertex " + std::to_string(i) + " is not particle " + std::to_string(i));
  };
  for (const XmlElement* grid : collection->all("Grid")) {
    const std::string where = "grid " + grid->attribute("Name");
    ++report.grids;
    const XmlElement* time = grid->child("Time");
    if (!time) problem(where + ": no <Time>");
    else report.times.push_back(std::stod(time->attribute("Value")));
    const XmlElement* topology = grid->child("Topology");
    if (!topology || topology->attribute("TopologyType") != "Polyvertex") {
      problem(where + ": no Polyvertex topology");
      continue;
    }
    const unsigned long long particles = std::stoull(topology->attribute("NumberOfElements"));
    // ParaView's default (Xdmf3) readers make no cells from a Polyvertex without its vertex list.
    if (const XmlElement* vertices = topology->child("DataItem"); !vertices) {
      problem(where + ": the Polyvertex topology lists no vertices (Xdmf3 readers draw nothing)");
    } else {
      check_vertices(*vertices, particles, where + " topology");
    }
    const XmlElement* geometry = grid->child("Geometry");
    const std::string expected_geometry = dimension == 2 ? "XY" : "XYZ";
    if (!geometry || geometry->attribute("GeometryType") != expected_geometry || !geometry->child("DataItem")) {
      problem(where + ": no " + expected_geometry + " geometry with a DataItem");
    } else {
      check_item(*geometry->child("DataItem"), particles, where + " geometry");
      if (parse_dimensions(geometry->child("DataItem")->attribute("Dimensions")) !=
          std::vector<unsigned long long>{particles, static_cast<unsigned long long>(dimension)})
        problem(where + ": geometry is not N x D");
    }
    for (const XmlElement* attribute : grid->all("Attribute")) {
      const std::string at = where + " attribute " + attribute->attribute("Name");
      if (attribute->attribute("Center") != "Node") problem(at + ": Center is not Node");
      const XmlElement* item = attribute->child("DataItem");
      if (!item) {
        problem(at + ": no DataItem");
        continue;
      }
      check_item(*item, particles, at);
      const auto dims = parse_dimensions(item->attribute("Dimensions"));
      const unsigned long long k = dims.size() == 2 ? dims[1] : 1;
      const std::string type = attribute->attribute("AttributeType");
      const std::string expected = k == 1 ? "Scalar" : k == 3 ? "Vector" : k == 9 ? "Tensor" : "Matrix";
      if (type != expected) problem(at + ": AttributeType " + type + " for " + std::to_string(k) + " components");
    }
  }
  return report;
}

}  // namespace grit::output::testing
