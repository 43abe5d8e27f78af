// write_pvtu (pvtu_writer.hpp).
#include "perifrac/io/pvtu_writer.hpp"

#include <fmt/format.h>

#include "perifrac/io/atomic_file.hpp"

namespace perifrac {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

void write_pvtu(const std::string& path, const std::vector<std::string>& pieces,
                const FieldRegistry& registry) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n";
  out += "  <PUnstructuredGrid GhostLevel=\"0\">\n";
  out += "    <PPointData>\n";
  for (const OutputField& field : registry.fields)  // the types write_vtu gives them
    out += fmt::format("      <PDataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n",
                       field.integer ? "Int32" : "Float64", escaped(field.name), field.components);
  out += "    </PPointData>\n";
  out += "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
         "    </PPoints>\n";
  for (const std::string& piece : pieces) out += fmt::format("    <Piece Source=\"{}\"/>\n", escaped(piece));
  out += "  </PUnstructuredGrid>\n";
  out += "</VTKFile>\n";
  write_file_atomically(path, out);
}

}  // namespace perifrac
