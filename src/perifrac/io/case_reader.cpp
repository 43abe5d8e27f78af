#include "perifrac/io/case_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_reader_contact.hpp"
#include "perifrac/io/case_reader_fluid.hpp"
#include "perifrac/io/case_reader_in_situ.hpp"
#include "perifrac/io/case_reader_sections.hpp"
#include "perifrac/io/case_reader_static.hpp"
#include "perifrac/io/case_schema.hpp"
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac {

namespace {

using namespace case_detail;

// Reads the sections in an order where each finds what it refers to already read (the
// materials before the bodies, the fluids before the probes); the section readers are
// in case_reader_*.cpp.
class Reader {
 public:
  Reader(const CaseContext& ctx, const Entry& root) : ctx_(ctx), root_(ctx, root) {}

  CaseSpec read() {
    spec_.file = ctx_.file();
    read_dimension();
    read_discretization();
    read_materials(ctx_, root_, spec_);
    RegionReader regions(ctx_, dim_, root_.get("regions"));
    read_bodies(ctx_, root_, regions, body_names_, spec_);
    read_precracks(ctx_, root_, spec_);
    read_boundaries(ctx_, root_, regions, body_names_, spec_);
    read_symmetry_planes(ctx_, root_, regions, spec_);
    read_field(ctx_, root_, load_params(), "gravity", spec_, dim_);
    read_field(ctx_, root_, load_params(), "damping", spec_, dim_);
    read_fluids(ctx_, root_, regions, dim_, body_names_.names(), spec_);
    read_contact(ctx_, root_, spec_);
    read_probes(ctx_, root_, spec_);
    read_apertures(ctx_, root_, dim_, spec_);
    read_time();
    read_in_situ(ctx_, root_, spec_);
    read_output();
    check_static_case(ctx_, root_, spec_);
    return spec_;
  }

 private:
  void only_2d(const MapView& m, std::string_view key) {
    if (dim_ == 2) return;
    if (auto e = m.get(key))
      ctx_.fail(e->key, e->path, fmt::format("'{}' applies only to 2D cases", key));
  }

  void read_dimension() {
    const Entry e = root_.require("dimension");
    const long d = get_integer(ctx_, e);
    if (d != 2 && d != 3) ctx_.fail(e.value, e.path, fmt::format("dimension must be 2 or 3, got {}", d));
    dim_ = spec_.dimension = static_cast<int>(d);
    only_2d(root_, "thickness");
    read_field(ctx_, root_, top_params(), "thickness", spec_, dim_);
  }

  void read_discretization() {
    const Section<CaseSpec>& params = discretization_params();
    const MapView m(ctx_, root_.require("discretization"));
    read_field(ctx_, m, params, "spacing", spec_, dim_);
    read_field(ctx_, m, params, "horizon", spec_, dim_);
    only_2d(m, "lattice_angle");
    read_field(ctx_, m, params, "lattice_angle", spec_, dim_);
    read_field(ctx_, m, params, "lattice_origin", spec_, dim_);
    read_field(ctx_, m, params, "partial_volumes", spec_, dim_);
  }

  void read_time() {
    const Section<TimeSpec>& params = time_params();
    const MapView m(ctx_, root_.require("time"));
    const bool is_static = read_solver(ctx_, m, spec_.time);
    read_field(ctx_, m, params, "safety_factor", spec_.time);
    if (is_static) return;  // the static solver stops on its residual, not on a clock
    const std::vector<Entry> stop = present(m, {"steps", "end_time"});
    if (stop.empty())
      ctx_.fail(m.self().key, m.self().path, "missing steps or end_time (give exactly one)");
    if (stop.size() > 1)
      ctx_.fail(stop[1].key, stop[1].path, "give exactly one of steps and end_time, not both");
    // steps: 0 is allowed: the run evaluates and writes the initial state only.
    if (leaf_name(stop[0].path) == "steps")
      spec_.time.steps = read_integer(ctx_, stop[0], params.field("steps").bounds);
    else {
      spec_.time.end_time = read_number(ctx_, stop[0], params.field("end_time").bounds);
      spec_.time.end_time_source = ctx_.ref(stop[0].value, stop[0].path);
    }
    read_field(ctx_, m, params, "dt", spec_.time);
    if (const auto dt = m.get("dt")) spec_.time.dt_source = ctx_.ref(dt->value, dt->path);
  }

  void read_output() {
    const auto section = root_.get("output");
    if (!section) return;
    const MapView m(ctx_, *section);
    OutputSpec& out = spec_.output;
    read_field(ctx_, m, output_params(), "frame_every", out);
    read_field(ctx_, m, output_params(), "series_every", out);
    read_field(ctx_, m, output_params(), "checkpoint_every", out);
    read_field(ctx_, m, output_params(), "checkpoint_wall_seconds", out);
    // Unset (0) series interval follows the frames; with both 0 it stays 0 and
    // the run picks the interval (documented in docs/case-file.md).
    if (out.series_every == 0) out.series_every = out.frame_every;
    if (auto e = m.get("fields")) {
      for (const Entry& f : list_items(ctx_, *e)) {
        const std::string name = get_string(ctx_, f);
        if (std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end())
          ctx_.fail(f.value, f.path, fmt::format("field '{}' is listed twice", name));
        out.fields.push_back(name);
        out.field_sources.push_back(ctx_.ref(f.value, f.path));
      }
    }
  }

  const CaseContext& ctx_;
  MapView root_;
  CaseSpec spec_;
  int dim_ = 2;
  NameSet body_names_{ctx_, "body"};
};

}  // namespace

namespace {

// YAML aliases share nodes, so a few lines can stand for a tree of billions (an alias bomb):
// the readers would walk every path. A case file holds thousands of nodes; the expanded tree
// of each top-level key is counted up to a budget and refused beyond it.
constexpr long kMaxCaseNodes = 1000000;

long count_nodes(const YAML::Node& node, long budget) {
  long count = 1;
  if (node.IsSequence() || node.IsMap())
    for (const auto& item : node) {
      if (count > budget) break;
      if (node.IsMap()) {
        count += count_nodes(item.first, budget - count);
        count += count_nodes(item.second, budget - count);
      } else {
        count += count_nodes(item, budget - count);
      }
    }
  return count;
}

void limit_tree_size(const case_detail::CaseContext& ctx, const YAML::Node& root) {
  long total = 0;
  for (const auto& entry : root) {
    total += count_nodes(entry.second, kMaxCaseNodes - total);
    if (total > kMaxCaseNodes)
      ctx.fail(entry.first, entry.first.Scalar(),
               fmt::format("the case expands to more than {} YAML nodes (aliases of aliases?); "
                           "a case file holds thousands",
                           kMaxCaseNodes));
  }
}

}  // namespace

CaseSpec read_case_text(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides,
                        const std::vector<std::string>& unsets) {
  CaseContext ctx(name);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& ex) {
    throw InputError(name, ex.mark.line + 1, ex.mark.column + 1, "",
                     fmt::format("invalid YAML: {}", ex.msg));
  }
  if (docs.size() > 1) ctx.fail(docs[1], "", "the case file holds more than one YAML document");
  if (docs.empty() || docs[0].IsNull()) throw InputError(name, 1, 1, "", "the case file is empty");
  YAML::Node root = docs[0];
  if (!root.IsMap())
    ctx.fail(root, "", "expected a map of top-level keys (dimension, discretization, ...)");
  for (const std::string& path : unsets) apply_unset(root, path);  // before the sets
  for (const std::string& assignment : overrides) apply_override(ctx, root, assignment);
  const Entry top{root, root, ""};
  try {
    limit_tree_size(ctx, root);
    check_tree(ctx, top);
    return Reader(ctx, top).read();
  } catch (const YAML::Exception& ex) {
    // The readers convert every value themselves; this is a safety net so that
    // no yaml-cpp exception escapes as anything but an InputError.
    throw InputError(name, ex.mark.line + 1, ex.mark.column + 1, "", ex.msg);
  }
}

CaseSpec read_case(const std::string& path, const std::vector<std::string>& overrides,
                   const std::vector<std::string>& unsets) {
  // A directory opens as a stream on Linux and then fails to read: rule it out first.
  std::error_code ec;
  std::ifstream in;
  if (std::filesystem::is_regular_file(path, ec)) in.open(path, std::ios::binary);
  if (!in.is_open()) throw InputError(path, 0, 0, "", "cannot open");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(path, 0, 0, "", "cannot open");
  return read_case_text(text, path, overrides, unsets);
}

}  // namespace perifrac
