#include "perifrac/io/case_reader_static.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <map>

#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {

// A 2D segment [[x, y], [x, y]] with distinct ends.
void get_segment(const CaseContext& ctx, const Entry& e, Vec3& a, Vec3& b) {
  const std::vector<Entry> ends = list_items(ctx, e);
  if (ends.size() != 2)
    ctx.fail(is_null(e) ? e.key : e.value, e.path,
             fmt::format("a face is a segment of two points [[x, y], [x, y]], got {} entries",
                         ends.size()));
  a = get_vector(ctx, ends[0], 2);
  b = get_vector(ctx, ends[1], 2);
  if (a == b) ctx.fail(e.value, e.path, "the face segment has zero length");
}

// A non-zero normal perpendicular to the segment a-b, returned as given (users of it
// normalise it, so the resolved case reproduces the value exactly).
Vec3 get_normal(const CaseContext& ctx, const Entry& e, const Vec3& a, const Vec3& b) {
  const Vec3 n = get_vector(ctx, e, 2);
  if (n.norm() == 0) ctx.fail(e.value, e.path, "normal must be non-zero");
  const double cosine = n.normalized().dot((b - a).normalized());
  // The layer is measured along n; a slanted n would shear the selected strip.
  if (std::abs(cosine) > 1e-6)
    ctx.fail(e.value, e.path,
             fmt::format("normal must be perpendicular to the face (cosine to the face {:.3g})",
                         cosine));
  return n;
}

void only_2d(const CaseContext& ctx, const Entry& e, int dimension, const char* what) {
  if (dimension != 2)
    ctx.fail(e.key, e.path, fmt::format("{} applies only to 2D cases (a face is a segment)", what));
}

}  // namespace

bool read_solver(const CaseContext& ctx, const MapView& time, TimeSpec& spec) {
  const Section<TimeSpec>& params = time_params();
  read_field(ctx, time, params, "solver", spec);
  const bool is_static = spec.solver == SolverKind::static_relaxation;
  const std::vector<std::string> wrong =
      is_static ? std::vector<std::string>{"steps", "end_time", "dt"}
                : std::vector<std::string>{"tolerance", "max_iterations"};
  for (const std::string& key : wrong)
    if (auto e = time.get(key))
      ctx.fail(e->key, e->path,
               is_static ? fmt::format("'{}' does not apply to the static solver (it stops at "
                                       "tolerance or max_iterations)",
                                       key)
                         : fmt::format("'{}' applies only to solver: static", key));
  if (!is_static) return false;
  read_field(ctx, time, params, "tolerance", spec);
  read_field(ctx, time, params, "max_iterations", spec);
  return true;
}

void read_face_pressure(const CaseContext& ctx, const MapView& bc, int dimension,
                        BoundarySpec& spec) {
  const auto found = bc.get("pressure");
  if (!found) return;
  only_2d(ctx, *found, dimension, "pressure");
  for (const char* key : {"region", "fixed", "velocity", "body_force", "no_fail"})
    if (auto e = bc.get(key))
      ctx.fail(e->key, e->path,
               fmt::format("'{}' cannot be combined with pressure (a pressure selects the layer "
                           "of points next to its face; give {} in a boundary condition of its own)",
                           key, key));
  const MapView m(ctx, *found);
  spec.pressure = get_number(ctx, m.require("value"));
  get_segment(ctx, m.require("face"), spec.face_a, spec.face_b);
  spec.face_normal = get_normal(ctx, m.require("normal"), spec.face_a, spec.face_b);
}

void read_apertures(const CaseContext& ctx, const MapView& root, int dimension, CaseSpec& spec) {
  const auto all = root.get("apertures");
  if (!all) return;
  std::map<std::string, std::string> used;  // name -> path of its first use
  const std::vector<Entry> items = list_items(ctx, *all);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MapView m(ctx, items[i]);
    only_2d(ctx, items[i], dimension, "an aperture output");
    ApertureSpec ap;
    const auto name = m.get("name");
    ap.name = name ? get_string(ctx, *name) : fmt::format("aperture{}", i);
    const auto [it, fresh] = used.emplace(ap.name, name ? name->path : items[i].path);
    if (!fresh)
      ctx.fail(name ? name->value : items[i].key, name ? name->path : items[i].path,
               fmt::format("duplicate aperture name '{}' (also used by {})", ap.name, it->second));
    // The name becomes a file name: keep it to a safe alphabet.
    for (const char c : ap.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
        ctx.fail(name->value, name->path,
                 fmt::format("aperture name '{}' may hold only letters, digits, '_' and '-' (it "
                             "names the CSV file)",
                             ap.name));
    get_segment(ctx, m.require("face"), ap.a, ap.b);
    ap.normal = get_normal(ctx, m.require("normal"), ap.a, ap.b);
    read_field(ctx, m, aperture_params(), "symmetric", ap, dimension);
    read_field(ctx, m, aperture_params(), "samples", ap, dimension);
    ap.source = ctx.ref(items[i].key, items[i].path);
    spec.apertures.push_back(std::move(ap));
  }
}

void check_static_case(const CaseContext& ctx, const MapView& root, const CaseSpec& spec) {
  if (spec.time.solver != SolverKind::static_relaxation) return;
  if (spec.coupling.crack_flow == CouplingSpec::CrackFlow::lubrication) {
    const MapView coupling(ctx, root.require("coupling"));
    if (spec.coupling.crack_injection_rate) {
      const Entry e = *coupling.get("crack_injection_rate");
      ctx.fail(e.key, e.path, "crack_injection_rate needs the dynamic solver (a static solve has no "
                              "time to inject over): hold the inlet at crack_inlet_pressure");
    }
    if (spec.coupling.crack_feed == CouplingSpec::CrackFeed::points) {
      const Entry e = *coupling.get("crack_feed");
      ctx.fail(e.key, e.path, "crack_feed: points needs the dynamic solver (the points' mass moves into "
                              "the crack over time): use crack_inlet_pressure with the static solver");
    }
    if (spec.fluids.empty() || !(spec.fluids[0].viscosity > 0)) {
      const Entry e = *coupling.get("crack_flow");
      ctx.fail(e.key, e.path, "the static crack flow solves the steady lubrication equation: give the "
                              "first fluid a viscosity > 0");
    }
  }
  const Entry solver = *MapView(ctx, root.require("time")).get("solver");
  // A fluid takes part in a static solve only when held at a pressure (hold_pressure): it
  // then loads the solids through the coupling while they relax; a free fluid has no
  // static state the relaxation could find.
  for (const FluidSpec& f : spec.fluids)
    if (f.region && !f.hold_pressure)
      ctx.fail(solver.value, solver.path,
               fmt::format("solver: static needs every fluid held at a pressure: fluid '{}' has "
                           "no hold_pressure (run a free fluid with the dynamic solver)",
                           f.name));
  if (auto all = root.get("boundary_conditions")) {
    for (const Entry& item : list_items(ctx, *all)) {
      const MapView bc(ctx, item);
      if (auto e = bc.get("velocity"); e && !is_null(*e) && e->value.size() > 0)
        ctx.fail(e->key, e->path,
                 "a prescribed velocity has no meaning in a static solve: hold the component "
                 "with fixed and impose the displacement with initial_displacement_gradient");
      if (auto e = bc.get("ramp_steps"); e && get_integer(ctx, *e) != 0)
        ctx.fail(e->key, e->path, "ramp_steps does not apply to the static solver (it solves for "
                                  "the full load)");
    }
  }
  if (auto e = root.get("damping"); e && spec.damping > 0)
    ctx.fail(e->key, e->path,
             "damping does not apply to the static solver (adaptive dynamic relaxation chooses "
             "its own)");
}

std::string apertures_yaml(const CaseSpec& spec) {
  const auto vec = [](const Vec3& v) { return yaml_vector(v, 2); };
  std::string out = spec.apertures.empty() ? "apertures: []\n" : "apertures:\n";
  for (const ApertureSpec& ap : spec.apertures) {
    out += fmt::format("  - name: {}\n", yaml_string(ap.name));
    out += fmt::format("    face: [{}, {}]\n", vec(ap.a), vec(ap.b));
    out += fmt::format("    normal: {}\n", vec(ap.normal));
    for (const char* key : {"symmetric", "samples"})
      out += "    " + field_line(aperture_params(), key, ap, 2) + "\n";
  }
  return out;
}

std::string face_pressure_yaml(const BoundarySpec& bc, int dimension) {
  return fmt::format("    pressure: {{value: {}, face: [{}, {}], normal: {}}}\n",
                     yaml_number(*bc.pressure), yaml_vector(bc.face_a, dimension),
                     yaml_vector(bc.face_b, dimension), yaml_vector(bc.face_normal, dimension));
}

}  // namespace perifrac::case_detail
