#include "morphomap/geometry/vtk_export.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include <pugixml.hpp>

#include "morphomap/io/write_atomically.hpp"

namespace morphomap {
namespace {

// Numbers separated by spaces, shortest round-trip form (std::to_chars).
template <class T>
std::string number_list(std::span<const T> values) {
  std::string text;
  text.reserve(values.size() * 8);
  char buffer[48];
  for (const T v : values) {
    text.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
    text.push_back(' ');
  }
  return text;
}

pugi::xml_node add_array(pugi::xml_node parent, const char* type, const std::string& name,
                         unsigned components, const std::string& values) {
  auto array = parent.append_child("DataArray");
  array.append_attribute("type") = type;
  if (!name.empty()) array.append_attribute("Name") = name.c_str();
  if (components != 1) array.append_attribute("NumberOfComponents") = components;
  array.append_attribute("format") = "ascii";
  array.text().set(values.c_str());
  return array;
}

void add_arrays(pugi::xml_node parent, const std::vector<VtkDataArray>& arrays, std::size_t count,
                const char* what) {
  for (const auto& a : arrays) {
    const std::size_t size = std::visit([](auto values) { return values.size(); }, a.values);
    if (size != count * a.components)
      throw std::invalid_argument("VTK " + std::string(what) + " array '" + a.name + "' has " +
                                  std::to_string(size) + " values for " + std::to_string(count) +
                                  " x " + std::to_string(a.components));
    if (const auto* ints = std::get_if<std::span<const std::int64_t>>(&a.values))
      add_array(parent, "Int64", a.name, a.components, number_list(*ints));
    else
      add_array(parent, "Float32", a.name, a.components,
                number_list(std::get<std::span<const float>>(a.values)));
  }
}

pugi::xml_node vtk_file(pugi::xml_document& doc, const char* type) {
  auto root = doc.append_child("VTKFile");
  root.append_attribute("type") = type;
  root.append_attribute("version") = "0.1";
  root.append_attribute("byte_order") = "LittleEndian";
  return root;
}

std::string text_of(const pugi::xml_document& doc) {
  std::ostringstream out;
  doc.save(out, "", pugi::format_raw);
  out << '\n';
  return out.str();
}

}  // namespace

std::string vtu_text(const VtkSurface& surface) {
  const std::size_t points = surface.points.size() / 3;
  if (surface.points.size() % 3 != 0)
    throw std::invalid_argument("VTK points: " + std::to_string(surface.points.size()) +
                                " values is not a multiple of 3");
  if (surface.face_offsets.empty() || surface.face_offsets.front() != 0 ||
      surface.face_offsets.back() != surface.corners.size())
    throw std::invalid_argument("VTK faces: the offsets must run from 0 to the corner count");
  const std::size_t faces = surface.face_offsets.size() - 1;
  std::vector<std::int64_t> ends(surface.face_offsets.begin() + 1, surface.face_offsets.end());
  std::vector<std::int64_t> types(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    const auto valence = surface.face_offsets[f + 1] - surface.face_offsets[f];
    types[f] = valence == 3 ? 5 : valence == 4 ? 9 : 7;  // triangle, quad, polygon
  }

  pugi::xml_document doc;
  auto piece =
      vtk_file(doc, "UnstructuredGrid").append_child("UnstructuredGrid").append_child("Piece");
  piece.append_attribute("NumberOfPoints") = static_cast<unsigned long long>(points);
  piece.append_attribute("NumberOfCells") = static_cast<unsigned long long>(faces);
  add_arrays(piece.append_child("PointData"), surface.point_data, points, "point");
  add_arrays(piece.append_child("CellData"), surface.cell_data, faces, "cell");
  add_array(piece.append_child("Points"), "Float32", "", 3, number_list(surface.points));
  auto cells = piece.append_child("Cells");
  add_array(cells, "Int64", "connectivity", 1, number_list(surface.corners));
  add_array(cells, "Int64", "offsets", 1, number_list(std::span<const std::int64_t>(ends)));
  add_array(cells, "UInt8", "types", 1, number_list(std::span<const std::int64_t>(types)));
  return text_of(doc);
}

void write_vtu(const std::filesystem::path& file, const VtkSurface& surface) {
  write_atomically(file, vtu_text(surface));
}

void write_pvd(const std::filesystem::path& file, std::span<const VtkSeriesEntry> entries) {
  pugi::xml_document doc;
  auto collection = vtk_file(doc, "Collection").append_child("Collection");
  for (const auto& e : entries) {
    auto dataset = collection.append_child("DataSet");
    dataset.append_attribute("timestep") = e.time;
    dataset.append_attribute("group") = "";
    dataset.append_attribute("part") = "0";
    dataset.append_attribute("file") = e.file.c_str();
  }
  write_atomically(file, text_of(doc));
}

}  // namespace morphomap
