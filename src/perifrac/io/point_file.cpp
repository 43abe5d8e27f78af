#include "perifrac/io/point_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac {

namespace {

using case_detail::join;
using case_detail::suggestion;

struct Cell {
  std::string text;  // trimmed
  int column;        // 1-based, where the field starts in its line
};

std::vector<Cell> split_line(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && std::isspace(static_cast<unsigned char>(line[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(line[b - 1]))) --b;
    cells.push_back({line.substr(a, b - a), static_cast<int>(a) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// A line that holds no point: blank, or a comment (#).
bool skipped(const std::string& line) {
  for (char c : line) {
    if (c == '#') return true;
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

}  // namespace

PointFile read_point_csv(const std::string& resolved, const std::string& given, int dimension,
                         const std::vector<std::string>& materials, const std::string& key) {
  std::ifstream in(resolved);
  if (!in) throw InputError(resolved, 1, 1, key, "cannot open the point file");
  auto fail = [&](int line, int column, const std::string& what) {
    throw InputError(resolved, line, column, key, what);
  };
  PointFile out;
  out.path = given;
  out.resolved = resolved;

  std::vector<std::string> axes = {"x", "y"};
  if (dimension == 3) axes.push_back("z");
  std::vector<std::string> known = axes;
  known.push_back("volume");
  known.push_back("material");
  const std::string expected = fmt::format("{}, volume and optionally material", join(axes, ", "));

  std::string text;
  int line = 0;
  std::map<std::string, std::size_t> column_of;  // header name -> index of the field
  std::size_t fields = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();  // a file written on Windows
    if (skipped(text)) continue;
    const std::vector<Cell> cells = split_line(text);
    if (column_of.empty()) {  // the header
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string& name = cells[c].text;
        if (name == "z" && dimension == 2)
          fail(line, cells[c].column, "column 'z' in a 2D case: expected the columns " + expected);
        if (std::find(known.begin(), known.end(), name) == known.end())
          fail(line, cells[c].column,
               fmt::format("unknown column '{}' (expected the columns {}){}", name, expected,
                           suggestion(name, known)));
        if (column_of.count(name)) fail(line, cells[c].column, fmt::format("column '{}' twice", name));
        column_of[name] = c;
      }
      for (const std::string& name : known)
        if (name != "material" && !column_of.count(name))
          fail(line, 1, fmt::format("missing column '{}': expected the columns {}", name, expected));
      fields = cells.size();
      continue;
    }
    if (cells.size() != fields)
      fail(line, cells.size() < fields ? static_cast<int>(text.size()) + 1 : cells[fields].column,
           fmt::format("{} fields, the header names {}", cells.size(), fields));
    auto number = [&](const std::string& name) {
      const Cell& cell = cells[column_of.at(name)];
      double value = 0;
      const char* first = cell.text.data();
      const char* last = first + cell.text.size();
      const auto [end, error] = std::from_chars(first, last, value);
      if (cell.text.empty() || error != std::errc() || end != last || !std::isfinite(value))
        fail(line, cell.column,
             fmt::format("{} must be a finite number, got '{}'", name, cell.text));
      return value;
    };
    Vec3 x = Vec3::Zero();
    for (int d = 0; d < dimension; ++d) x[d] = number(axes[static_cast<std::size_t>(d)]);
    const double volume = number("volume");
    if (!(volume > 0))
      fail(line, cells[column_of.at("volume")].column,
           fmt::format("volume must be > 0, got {}", cells[column_of.at("volume")].text));
    out.position.push_back(x);
    out.volume.push_back(volume);
    if (auto m = column_of.find("material"); m != column_of.end()) {
      const Cell& cell = cells[m->second];
      int index = -1;  // an empty field: the body's material
      if (!cell.text.empty()) {
        if (std::find(materials.begin(), materials.end(), cell.text) == materials.end())
          fail(line, cell.column,
               fmt::format("unknown material '{}'{}", cell.text,
                           suggestion(cell.text, materials).empty()
                               ? fmt::format(" (materials defines: {})", join(materials, ", "))
                               : suggestion(cell.text, materials)));
        auto found = std::find(out.material_names.begin(), out.material_names.end(), cell.text);
        if (found == out.material_names.end()) {
          out.material_names.push_back(cell.text);
          found = out.material_names.end() - 1;
        }
        index = static_cast<int>(found - out.material_names.begin());
      }
      out.material.push_back(index);
    }
  }
  if (column_of.empty()) fail(std::max(line, 1), 1, "no header line: expected the columns " + expected);
  if (out.position.empty()) fail(line, 1, "the point file holds no point");
  return out;
}

}  // namespace perifrac
