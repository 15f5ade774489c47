#include "cli/output/xdmf.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

#include "cli/output/atomic_file.hpp"

namespace grit::output {
namespace {

// Names reach the XML as attribute values and element text: escape what XML reserves.
void append_xml(std::string& out, std::string_view text) {
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
}

std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);  // shortest round trip
  return std::string(text, static_cast<std::size_t>(result.ptr - text));
}

// <DataItem> referencing FILE:PATH (PATH from the file's root, "/..."), inside a Topology, Geometry or Attribute.
void append_data_item(std::string& out, const std::string& dimensions, const char* number_type, std::string_view file,
                      std::string_view path) {
  out += "          <DataItem Dimensions=\"" + dimensions + "\" NumberType=\"" + number_type +
         "\" Precision=\"8\" Format=\"HDF\">";
  append_xml(out, file);
  out += ':';
  append_xml(out, path);
  out += "</DataItem>\n";
}

void append_field_item(std::string& out, const XdmfFrame& frame, const XdmfField& field) {
  std::string dimensions = std::to_string(frame.particle_count);
  if (field.components > 1) {
    dimensions += ' ';
    dimensions += std::to_string(field.components);
  }
  append_data_item(out, dimensions, "Float", frame.file, "/" + field.name);
}

}  // namespace

std::string polyvertex_dataset(std::size_t particle_count) { return "/vertices_" + std::to_string(particle_count); }

const char* xdmf_attribute_type(std::size_t components) {
  switch (components) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 9: return "Tensor";
    default: return "Matrix";
  }
}

namespace {

void append_reference(std::string& out, const XdmfFrame& frame, const XdmfSurface& surface, const char* dataset,
                      const std::string& dimensions, const char* number_type) {
  append_data_item(out, dimensions, number_type, frame.file, "/" + surface.group + "/" + dataset);
}

// One temporal collection per body: its surface (a polygon in 2D, triangles in 3D) at each frame
// that holds it, with the rigid motion's velocity and the angular velocity at the vertices.
void append_surfaces(std::string& out, int dimension, const std::vector<XdmfFrame>& frames) {
  std::vector<std::size_t> bodies;
  for (const XdmfFrame& frame : frames)
    for (const XdmfSurface& s : frame.surfaces)
      if (std::find(bodies.begin(), bodies.end(), s.index) == bodies.end()) bodies.push_back(s.index);
  std::sort(bodies.begin(), bodies.end());
  const std::string d = std::to_string(dimension);
  for (const std::size_t body : bodies) {
    bool opened = false;
    for (const XdmfFrame& frame : frames) {
      for (const XdmfSurface& s : frame.surfaces) {
        if (s.index != body) continue;
        if (!opened) {
          // impactor_K: a name ParaView's block selectors take (no spaces); the body's own name beside it.
          out += "    <Grid Name=\"impactor_" + std::to_string(body) + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
          out += "      <Information Name=\"name\" Value=\"";
          append_xml(out, s.name);
          out += "\"/>\n";
          opened = true;
        }
        const std::string m = std::to_string(s.vertex_count), c = std::to_string(s.cell_count);
        out += "      <Grid Name=\"";
        append_xml(out, frame.name);
        out += "\" GridType=\"Uniform\">\n";
        out += "        <Time Value=\"" + number(frame.time) + "\"/>\n";
        if (dimension == 2) {
          out += "        <Topology TopologyType=\"Polygon\" NumberOfElements=\"" + c + "\" NodesPerElement=\"" + m + "\">\n";
          append_reference(out, frame, s, "cells", c + " " + m, "Int");
        } else {
          out += "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" + c + "\" NodesPerElement=\"3\">\n";
          append_reference(out, frame, s, "cells", c + " 3", "Int");
        }
        out += "        </Topology>\n";
        out += dimension == 2 ? "        <Geometry GeometryType=\"XY\">\n" : "        <Geometry GeometryType=\"XYZ\">\n";
        append_reference(out, frame, s, "vertices", m + " " + d, "Float");
        out += "        </Geometry>\n";
        out += "        <Attribute Name=\"velocity\" AttributeType=\"";
        out += xdmf_attribute_type(static_cast<std::size_t>(dimension));
        out += "\" Center=\"Node\">\n";
        append_reference(out, frame, s, "velocity", m + " " + d, "Float");
        out += "        </Attribute>\n";
        out += "        <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
        append_reference(out, frame, s, "angular_velocity", m + " 3", "Float");
        out += "        </Attribute>\n";
        out += "      </Grid>\n";
      }
    }
    out += "    </Grid>\n";
  }
}

}  // namespace

std::string xdmf_document(int dimension, const std::vector<XdmfFrame>& frames) {
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  out += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  out += "  <Domain>\n";
  out += "    <Grid Name=\"target\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const XdmfFrame& frame : frames) {
    const std::string n = std::to_string(frame.particle_count);
    out += "      <Grid Name=\"";
    append_xml(out, frame.name);
    out += "\" GridType=\"Uniform\">\n";
    out += "        <Time Value=\"" + number(frame.time) + "\"/>\n";
    out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\">\n";
    append_data_item(out, n, "Int", polyvertex_file, polyvertex_dataset(frame.particle_count));
    out += "        </Topology>\n";
    for (const XdmfField& field : frame.fields) {
      if (field.name != "position") continue;
      out += dimension == 2 ? "        <Geometry GeometryType=\"XY\">\n" : "        <Geometry GeometryType=\"XYZ\">\n";
      append_field_item(out, frame, field);
      out += "        </Geometry>\n";
    }
    for (const XdmfField& field : frame.fields) {
      if (field.name == "position") continue;  // ParaView shows the geometry as its Points
      out += "        <Attribute Name=\"";
      append_xml(out, field.name);
      out += "\" AttributeType=\"";
      out += xdmf_attribute_type(field.components);
      out += "\" Center=\"Node\">\n";
      append_field_item(out, frame, field);
      out += "        </Attribute>\n";
    }
    out += "      </Grid>\n";
  }
  out += "    </Grid>\n";
  append_surfaces(out, dimension, frames);
  out += "  </Domain>\n";
  out += "</Xdmf>\n";
  return out;
}

void write_xdmf(const std::filesystem::path& path, int dimension, const std::vector<XdmfFrame>& frames) {
  write_file_atomically(path, xdmf_document(dimension, frames), Durability::process_kill);
}

}  // namespace grit::output
