// The flat parameter table (parameter_table.hpp): the sections of parameter_table_*.cpp
// and the region forms in one list, its bounds checks, and `perifrac keys`' formats.
#include "perifrac/io/parameter_table.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "perifrac/io/parameter_fields.hpp"

namespace perifrac {

namespace case_detail {

namespace {

using T = ParamType;

// Regions are read by case_regions.cpp (their values build geometry, not CaseSpec
// members); these rows declare their keys for the schema, `perifrac keys` and the docs.
struct RegionKeys {};

const Section<RegionKeys>& region_params() {
  const auto row = [](std::string key, ParamType type, std::string doc,
                      std::string default_text = "required") {
    return Field<RegionKeys>{.key = std::move(key), .type = type, .access = {}, .bounds = {},
                             .doc = std::move(doc), .default_text = std::move(default_text)};
  };
  static const Section<RegionKeys> s{
      "Regions", "REGION",
      {
          row("box.min", T::vector, "the lower corner"),
          row("box.max", T::vector, "the upper corner, >= min in every component"),
          row("cylinder.center", T::vector, "2D: a disc; 3D: a point of the axis"),
          row("cylinder.radius", T::number, "> 0"),
          row("cylinder.axis", T::vector, "3D only: any non-zero vector", "[0, 0, 1]"),
          row("cylinder.length_min", T::number, "3D only: axial coordinate from center",
              "required in 3D"),
          row("cylinder.length_max", T::number, "3D only: >= length_min", "required in 3D"),
          row("annulus.center", T::vector, "2D only"),
          row("annulus.inner_radius", T::number, ">= 0, below outer_radius"),
          row("annulus.outer_radius", T::number, "> 0"),
          row("tube.center", T::vector, "3D only: a point of the axis"),
          row("tube.inner_radius", T::number, ">= 0, below outer_radius"),
          row("tube.outer_radius", T::number, "> 0"),
          row("tube.axis", T::vector, "any non-zero vector", "[0, 0, 1]"),
          row("tube.length_min", T::number, "axial coordinate from center"),
          row("tube.length_max", T::number, ">= length_min"),
          row("polygon", T::vertices, "2D only: >= 3 vertices, non-zero area (even-odd rule)"),
          row("union", T::region_list, "at least one part"),
          row("difference.base", T::region, "the region to cut from"),
          row("difference.minus", T::region_list, "the parts removed (their boundaries too)"),
          row("everywhere", T::empty_map, "every point: {}"),
      }};
  return s;
}

std::vector<ParamInfo> all_parameters() {
  std::vector<ParamInfo> out;
  const auto add = [&out](std::vector<ParamInfo> rows) {
    out.insert(out.end(), rows.begin(), rows.end());
  };
  add(section_info(top_params()));
  add(section_info(discretization_params()));
  add(section_info(material_params()));
  ParamInfo named;
  named.path = "regions.NAME";
  named.section = "Top level";
  named.key = "regions";
  named.type = T::region;
  named.default_text = "none";
  named.doc = "named regions, referenced by name; every entry is validated, used or not";
  out.push_back(named);
  add(section_info(body_params()));
  add(section_info(precrack_params()));
  add(section_info(boundary_params()));
  add(section_info(symmetry_params()));
  add(section_info(load_params()));
  add(section_info(probe_params()));
  add(section_info(aperture_params()));
  add(section_info(fluid_params()));
  add(section_info(inflow_params(), "inflow"));
  add(section_info(coupling_params()));
  add(section_info(contact_params()));
  add(section_info(in_situ_params()));
  add(section_info(time_params()));
  add(section_info(output_params()));
  add(section_info(region_params()));
  return out;
}

[[noreturn]] void out_of_bounds(const CaseContext& ctx, const Entry& e, const ParamBounds& b,
                                const std::string& standard, const std::string& value) {
  const std::string what = b.message.empty()
                               ? fmt::format("{} must be {}, got {}", leaf_name(e.path), standard, value)
                               : fmt::format(fmt::runtime(b.message), value);
  ctx.fail(e.value, e.path, what);
}

}  // namespace

std::vector<std::string> choice_words(const char* choices) {
  std::vector<std::string> words;
  if (!*choices) return words;
  const std::string all = choices;
  for (std::size_t start = 0;;) {
    const std::size_t bar = all.find('|', start);
    words.push_back(all.substr(start, bar - start));
    if (bar == std::string::npos) return words;
    start = bar + 1;
  }
}

std::string bounds_text(const ParamBounds& bounds) {
  if (!bounds.text.empty()) return bounds.text;
  switch (bounds.kind) {
    case ParamBounds::Kind::any: return "";
    case ParamBounds::Kind::positive: return "> 0";
    case ParamBounds::Kind::non_negative: return ">= 0";
    case ParamBounds::Kind::at_least_one: return ">= 1";
    case ParamBounds::Kind::unit: return "in (0, 1]";
    case ParamBounds::Kind::open_unit: return "in (0, 1)";
  }
  return "";
}

double read_number(const CaseContext& ctx, const Entry& e, const ParamBounds& b) {
  using K = ParamBounds::Kind;
  switch (b.kind) {
    case K::any: return get_number(ctx, e);
    case K::positive: return get_positive(ctx, e);
    case K::non_negative: return get_non_negative(ctx, e);
    case K::at_least_one: {
      const double v = get_number(ctx, e);
      if (!(v >= 1)) out_of_bounds(ctx, e, b, ">= 1", fmt::format("{}", v));
      return v;
    }
    case K::unit: {
      const double v = get_number(ctx, e);
      if (!(v > 0 && v <= 1)) out_of_bounds(ctx, e, b, "in (0, 1]", fmt::format("{}", v));
      return v;
    }
    case K::open_unit: {
      // > 0 first, with get_positive's message; then below 1.
      const double v = get_positive(ctx, e);
      if (!(v < 1)) out_of_bounds(ctx, e, b, "in (0, 1)", fmt::format("{}", v));
      return v;
    }
  }
  return get_number(ctx, e);
}

long read_integer(const CaseContext& ctx, const Entry& e, const ParamBounds& b) {
  using K = ParamBounds::Kind;
  const long v = get_integer(ctx, e);
  const std::string text = fmt::format("{}", v);
  switch (b.kind) {
    case K::any: break;
    case K::positive:
      if (v <= 0) out_of_bounds(ctx, e, b, "> 0", text);
      break;
    case K::non_negative:
      if (v < 0) out_of_bounds(ctx, e, b, ">= 0", text);
      break;
    case K::at_least_one:
      if (v < 1) out_of_bounds(ctx, e, b, ">= 1", text);
      break;
    case K::unit:
    case K::open_unit:
      throw std::logic_error(fmt::format("parameter '{}': no such bound for an integer", e.path));
  }
  return v;
}

}  // namespace case_detail

const char* param_type_name(ParamType type) {
  using T = ParamType;
  switch (type) {
    case T::integer: return "integer";
    case T::number: return "number";
    case T::boolean: return "bool";
    case T::string: return "string";
    case T::choice: return "choice";
    case T::vector: return "vector";
    case T::matrix: return "matrix";
    case T::segment: return "segment";
    case T::vertices: return "list of points";
    case T::components: return "list of x, y, z";
    case T::strings: return "list of strings";
    case T::region: return "region";
    case T::region_list: return "list of regions";
    case T::empty_map: return "{}";
  }
  return "?";
}

const std::vector<ParamInfo>& parameter_list() {
  static const std::vector<ParamInfo> list = case_detail::all_parameters();
  return list;
}

namespace {

// A choice shows its words: `lps | pmb | correspondence`.
std::string shown_type(const ParamInfo& p) {
  return p.type == ParamType::choice ? case_detail::join(p.choices, " | ") : param_type_name(p.type);
}

std::string rule(const ParamInfo& p) {
  return p.bounds_text.empty() ? p.doc : p.bounds_text + "; " + p.doc;
}

}  // namespace

std::string parameters_text() {
  std::size_t width = 0;
  for (const ParamInfo& p : parameter_list()) width = std::max(width, p.path.size());
  std::string out;
  for (const ParamInfo& p : parameter_list())
    out += fmt::format("{:<{}}  {}, default {}{}\n{:<{}}  {}\n", p.path, width, shown_type(p),
                       p.default_text, p.bounds_text.empty() ? "" : ", " + p.bounds_text, "",
                       width, p.doc);
  return out;
}

std::string parameters_json() {
  nlohmann::ordered_json keys = nlohmann::ordered_json::array();  // fields in this order
  for (const ParamInfo& p : parameter_list()) {
    nlohmann::ordered_json k;
    k["path"] = p.path;
    k["section"] = p.section;
    k["key"] = p.key;
    k["type"] = param_type_name(p.type);
    if (!p.choices.empty()) k["choices"] = p.choices;
    k["default"] = p.default_text;
    k["bounds"] = p.bounds_text;
    k["doc"] = p.doc;
    keys.push_back(std::move(k));
  }
  return keys.dump(2) + "\n";
}

std::string parameters_markdown() {
  // One table per docs section, in the order the sections first appear (the top level's
  // keys are spread through the schema's order).
  std::vector<std::string> headings;
  for (const ParamInfo& p : parameter_list())
    if (std::find(headings.begin(), headings.end(), p.section) == headings.end())
      headings.push_back(p.section);
  std::string out;
  for (const std::string& heading : headings) {
    out += fmt::format("{}### {}\n\n| key | type | default | rule |\n|---|---|---|---|\n",
                       out.empty() ? "" : "\n", heading);
    for (const ParamInfo& p : parameter_list()) {
      if (p.section != heading) continue;
      std::string type = shown_type(p);
      std::string doc = rule(p);
      for (std::string* cell : {&type, &doc}) {  // a | inside a cell would end it
        std::string escaped;
        for (char c : *cell) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
        *cell = escaped;
      }
      out += fmt::format("| `{}` | {} | {} | {} |\n", p.key, type, p.default_text, doc);
    }
  }
  return out;
}

}  // namespace perifrac
