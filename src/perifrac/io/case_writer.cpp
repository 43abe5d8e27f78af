// resolved_case_yaml: the CaseSpec written back as a case file with every
// default explicit. Written by hand rather than with YAML::Emitter so that the
// layout is stable and numbers use the shortest exact form.
#include <fmt/format.h>
#include <filesystem>

#include <iterator>
#include <stdexcept>

#include "perifrac/io/case_reader.hpp"
#include "perifrac/io/case_reader_contact.hpp"
#include "perifrac/io/case_reader_in_situ.hpp"
#include "perifrac/io/case_reader_fluid.hpp"
#include "perifrac/io/case_reader_static.hpp"
#include "perifrac/io/case_regions.hpp"
#include "perifrac/io/case_yaml_util.hpp"
#include "perifrac/io/parameter_fields.hpp"
#include "perifrac/solid/material_law.hpp"

namespace perifrac {

namespace {

using namespace case_detail;

std::string region_text(const RegionPtr& region, int dimension, const std::string& what) {
  if (!region) throw std::invalid_argument(fmt::format("resolved_case_yaml: {} has no region", what));
  return region_yaml(*region, dimension);
}

const char* fracture_key(FractureSpec::Kind k) {
  switch (k) {
    case FractureSpec::Kind::energy: return "fracture_energy";
    case FractureSpec::Kind::toughness: return "fracture_toughness";
    case FractureSpec::Kind::critical_stretch: return "critical_stretch";
    case FractureSpec::Kind::none: break;
  }
  return nullptr;
}

// One line of output.
template <class... Args>
void put(std::string& out, fmt::format_string<Args...> format, Args&&... args) {
  fmt::format_to(std::back_inserter(out), format, std::forward<Args>(args)...);
  out += '\n';
}

}  // namespace

std::string resolved_case_yaml(const CaseSpec& spec) {
  const int dim = spec.dimension;
  std::string out;
  const auto num = yaml_number;
  const auto vec = [dim](const Vec3& v) { return yaml_vector(v, dim); };
  // "key: value" of a parameter-table key (parameter_table.hpp).
  const auto line = [dim](const auto& section, std::string_view key, const auto& obj) {
    return field_line(section, key, obj, dim);
  };

  put(out, "# Resolved case: every value explicit, defaults included.");
  // The path may hold any character; only a comment, so keep it on one line.
  std::string source = spec.file;
  for (char& c : source)
    if (c == '\n' || c == '\r') c = ' ';
  put(out, "# Source: {}", source);
  put(out, "dimension: {}", dim);
  if (dim == 2) put(out, "{}", line(top_params(), "thickness", spec));
  put(out, "discretization:");
  const Section<CaseSpec>& discretization = discretization_params();
  for (const Field<CaseSpec>& field : discretization.fields)
    if (dim == 2 || field.key != "lattice_angle")
      put(out, "  {}", line(discretization, field.key, spec));

  put(out, "materials:");
  for (const auto& [name, m] : spec.materials) {
    put(out, "  {}:", yaml_string(name));
    const Section<MaterialSpec>& params = material_params();
    put(out, "    {}", line(params, "model", m));
    put(out, "    {}", line(params, "density", m));
    // E and nu are the canonical pair: the reader derives K and G from them.
    put(out, "    youngs_modulus: {}", num(m.youngs_modulus));
    put(out, "    poisson_ratio: {}", num(m.poisson_ratio));
    put(out, "    # derived: bulk_modulus {}, shear_modulus {}", num(m.bulk_modulus),
         num(m.shear_modulus));
    put(out, "    {}", line(params, "influence", m));
    if (m.influence.kind == InfluenceKind::gaussian)
      put(out, "    {}", line(params, "influence_alpha", m));
    if (m.model == SolidModel::correspondence) put(out, "    {}", line(params, "stabilization", m));
    if (const char* key = fracture_key(m.fracture.kind)) {
      put(out, "    {}: {}", key, num(m.fracture.value));
      if (m.fracture.law == FractureSpec::Law::bilinear) {
        put(out, "    {}", line(params, "fracture_law", m));
        put(out, "    {}", line(params, "softening_ratio", m));
      }
      if (m.fracture.derived_from_energy()) {
        put(out, "    {}", line(params, "fracture_calibration", m));
        // What the criterion comes to (reported, not read back).
        const MaterialLaw law = make_material_law(m, dim, spec.horizon(), spec.thickness,
                                                  spec.horizon_factor, spec.lattice_angle_deg);
        put(out, "    # derived: critical stretch {} (energy argument {}, lattice ratio {}{})",
            num(law.critical_stretch), num(law.critical_stretch_raw), num(law.toughness_ratio),
            law.softens() ? fmt::format("; softens from {}", num(law.softening_onset)) : "");
      }
    }
    else
      put(out, "    # no fracture criterion: bonds never break");
  }

  put(out, "bodies:");
  for (const BodySpec& b : spec.bodies) {
    put(out, "  - name: {}", yaml_string(b.name));
    put(out, "    material: {}", yaml_string(b.material));
    if (b.points)  // absolute: the resolved case is read from another folder
      put(out, "    points: {}",
          yaml_string(std::filesystem::absolute(b.points->resolved).lexically_normal().string()));
    else
      put(out, "    region: {}", region_text(b.region, dim, "body " + b.name));
    if (b.jitter_amplitude > 0 || b.jitter_seed != 0)
      put(out, "    jitter: {{amplitude: {}, seed: {}}}",
          field_value(body_params().field("jitter.amplitude"), b, dim),
          field_value(body_params().field("jitter.seed"), b, dim));
    put(out, "    {}", line(body_params(), "rigid", b));
    put(out, "    {}", line(body_params(), "initial_velocity", b));
    for (const char* key : {"spacing", "horizon", "lattice_angle", "lattice_origin"})
      if (!field_value(body_params().field(key), b, dim).empty())
        put(out, "    {}", line(body_params(), key, b));
    if (b.initial_displacement_gradient) {
      std::vector<std::string> rows;
      for (int r = 0; r < dim; ++r)
        rows.push_back(yaml_vector(b.initial_displacement_gradient->row(r).transpose(), dim));
      put(out, "    initial_displacement_gradient: [{}]", join(rows, ", "));
      put(out, "    {}", line(body_params(), "initial_displacement_origin", b));
    } else {
      put(out, "    # initial_displacement_gradient: (not set: no pre-strain)");
    }
  }

  put(out, "{}", spec.precracks.empty() ? "precracks: []" : "precracks:");
  for (const PrecrackSpec& p : spec.precracks) {
    if (dim == 2)
      put(out, "  - segment: [{}, {}]", vec(p.a), vec(p.b));
    else if (p.radius > 0)
      put(out, "  - disk: {{center: {}, normal: {}, radius: {}}}", vec(p.a), vec(p.edge1), num(p.radius));
    else
      put(out, "  - rectangle: {{corner: {}, edge1: {}, edge2: {}}}", vec(p.a), vec(p.edge1),
           vec(p.edge2));
  }

  put(out, "{}", spec.boundaries.empty() ? "boundary_conditions: []" : "boundary_conditions:");
  for (const BoundarySpec& bc : spec.boundaries) {
    put(out, "  - name: {}", yaml_string(bc.name));
    if (bc.pressure) {  // a face pressure selects its own points and takes no other load
      out += face_pressure_yaml(bc, dim);
      if (!bc.body.empty()) put(out, "    body: {}", yaml_string(bc.body));
      put(out, "    {}", line(boundary_params(), "ramp_steps", bc));
      continue;
    }
    put(out, "    region: {}", region_text(bc.region, dim, "boundary condition " + bc.name));
    if (bc.body.empty())
      put(out, "    # body: (not set: every body)");
    else
      put(out, "    body: {}", yaml_string(bc.body));
    std::vector<std::string> fixed, velocity;
    for (int i = 0; i < dim; ++i) {
      const std::string axis(1, "xyz"[i]);
      if (bc.fixed[i]) fixed.push_back(axis);
      if (bc.velocity[i]) velocity.push_back(fmt::format("{}: {}", axis, num(*bc.velocity[i])));
    }
    put(out, "    fixed: [{}]", join(fixed, ", "));
    put(out, "    velocity: {{{}}}", join(velocity, ", "));
    if (bc.cylinder_stress)
      put(out, "    cylinder_stress: {{xx: {}, yy: {}, center: {}, radius: {}, length: {}}}",
          num((*bc.cylinder_stress)[0]), num((*bc.cylinder_stress)[1]),
          yaml_vector(bc.cylinder_center, 3), num(bc.cylinder_radius), num(bc.cylinder_length));
    for (const char* key : {"body_force", "ramp_steps", "no_fail"})
      put(out, "    {}", line(boundary_params(), key, bc));
  }

  put(out, "{}", spec.symmetry_planes.empty() ? "symmetry_planes: []" : "symmetry_planes:");
  for (const SymmetryPlaneSpec& plane : spec.symmetry_planes) {
    put(out, "  - axis: {}", std::string(1, "xyz"[plane.axis]));
    put(out, "    {}", line(symmetry_params(), "position", plane));
    if (plane.region) put(out, "    region: {}", region_text(plane.region, dim, "symmetry plane"));
  }

  for (const Field<CaseSpec>& field : load_params().fields)
    put(out, "{}", line(load_params(), field.key, spec));

  put(out, "{}", spec.probes.empty() ? "probes: []" : "probes:");
  for (const ProbeSpec& p : spec.probes) {
    put(out, "  - name: {}", yaml_string(p.name));
    put(out, "    field: {}", yaml_string(p.field));
    if (p.field == "fluid_front") {
      put(out, "    axis: {}{}", p.reversed ? "-" : "", "xyz"[p.axis]);
      put(out, "    {}", line(probe_params(), "min_neighbours", p));
    } else {
      put(out, "    point: {}", vec(p.point));
    }
    if (p.field == "damage_front") {
      put(out, "    direction: {}", vec(p.direction));
      put(out, "    {}", line(probe_params(), "threshold", p));
    }
  }

  out += apertures_yaml(spec);
  out += fluids_yaml(spec);
  out += contact_yaml(spec);
  out += in_situ_yaml(spec);

  const Section<TimeSpec>& time = time_params();
  put(out, "time:");
  put(out, "  {}", line(time, "solver", spec.time));
  if (spec.time.solver == SolverKind::static_relaxation) {
    put(out, "  {}", line(time, "tolerance", spec.time));
    put(out, "  {}", line(time, "max_iterations", spec.time));
  }
  if (spec.time.steps) put(out, "  steps: {}", *spec.time.steps);
  if (spec.time.end_time) put(out, "  end_time: {}", num(*spec.time.end_time));
  if (spec.time.dt)
    put(out, "  {}", line(time, "dt", spec.time));
  else if (spec.time.solver == SolverKind::dynamic)
    put(out, "  # dt: (not set: safety_factor x stable time step)");
  put(out, "  {}", line(time, "safety_factor", spec.time));

  put(out, "output:");
  put(out, "  {}", line(output_params(), "frame_every", spec.output));
  put(out, "  {}", line(output_params(), "series_every", spec.output));
  put(out, "  {}", line(output_params(), "checkpoint_every", spec.output));
  put(out, "  {}", line(output_params(), "checkpoint_wall_seconds", spec.output));
  std::vector<std::string> fields;
  for (const std::string& f : spec.output.fields) fields.push_back(yaml_string(f));
  put(out, "  fields: [{}]", join(fields, ", "));
  return out;
}

}  // namespace perifrac
