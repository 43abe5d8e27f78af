#include "perifrac/io/case_reader.hpp"

#include <Eigen/Geometry>  // cross()
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

#include "perifrac/core/error.hpp"
#include "perifrac/io/case_elastic.hpp"
#include "perifrac/io/case_reader_contact.hpp"
#include "perifrac/io/case_reader_fluid.hpp"
#include "perifrac/io/case_reader_fracture.hpp"
#include "perifrac/io/case_reader_static.hpp"
#include "perifrac/io/case_regions.hpp"
#include "perifrac/io/case_schema.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac {

namespace {

using namespace case_detail;

// How close a PMB material's Poisson ratio (given or implied) must be to 1/4:
// loose enough for rounding in the last digits of the moduli, tight enough to
// catch a genuine mismatch.
constexpr double kPmbPoissonTolerance = 1e-6;

// Entries of a map whose keys are among `names`, in file order; the order lets
// "too many" errors point at the one that came last.
std::vector<Entry> present(const MapView& m, const std::vector<std::string>& names) {
  std::vector<Entry> found;
  if (!m.self().value.IsMap()) return found;
  for (const auto& pair : m.self().value)
    for (const auto& name : names)
      if (pair.first.Scalar() == name) found.push_back(*m.get(name));
  return found;
}

std::string key_list(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const auto& e : entries) names.push_back(leaf_name(e.path));
  return join(names, ", ");
}

// Unique names for bodies, boundary conditions and probes. An entry without an
// explicit name is reported at the entry itself.
class NameSet {
 public:
  NameSet(const CaseContext& ctx, std::string what) : ctx_(ctx), what_(std::move(what)) {}
  void add(const std::string& name, const YAML::Node& where, const std::string& path) {
    const auto [it, fresh] = first_.emplace(name, path);
    if (!fresh)
      ctx_.fail(where, path,
                fmt::format("duplicate {} name '{}' (also used by {})", what_, name, it->second));
  }
  bool has(const std::string& name) const { return first_.count(name) > 0; }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& entry : first_) out.push_back(entry.first);
    return out;
  }

 private:
  const CaseContext& ctx_;
  std::string what_;
  std::map<std::string, std::string> first_;  // name -> path of its first use
};

// An entry's name, or `prefix<index>` if it has none.
std::string entry_name(const MapView& m, const std::string& prefix, std::size_t index,
                       NameSet& names) {
  if (auto e = m.get("name")) {
    const std::string name = get_string(m.ctx(), *e);
    names.add(name, e->value, e->path);
    return name;
  }
  const std::string name = fmt::format("{}{}", prefix, index);
  names.add(name, m.self().key, m.self().path);
  return name;
}

class Reader {
 public:
  Reader(const CaseContext& ctx, const Entry& root) : ctx_(ctx), root_(ctx, root) {}

  CaseSpec read() {
    spec_.file = ctx_.file();
    read_dimension();
    read_discretization();
    read_materials();
    RegionReader regions(ctx_, dim_, root_.get("regions"));
    read_bodies(regions);
    read_precracks();
    read_boundaries(regions);
    read_symmetry_planes(regions);
    if (auto e = root_.get("gravity")) spec_.gravity = get_vector(ctx_, *e, dim_);
    if (auto e = root_.get("damping")) spec_.damping = get_non_negative(ctx_, *e);
    read_fluids(ctx_, root_, regions, dim_, body_names_.names(), spec_);
    read_contact(ctx_, root_, spec_);
    read_probes();
    read_apertures(ctx_, root_, dim_, spec_);
    read_time();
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
    if (auto t = root_.get("thickness")) spec_.thickness = get_positive(ctx_, *t);
  }

  void read_discretization() {
    const MapView m(ctx_, root_.require("discretization"));
    spec_.spacing = get_positive(ctx_, m.require("spacing"));
    if (auto e = m.get("horizon")) {
      spec_.horizon_factor = get_number(ctx_, *e);
      if (!(spec_.horizon_factor >= 1))
        ctx_.fail(e->value, e->path,
                  fmt::format("horizon below spacing: horizon is a multiple of spacing and must "
                              "be >= 1, got {}",
                              spec_.horizon_factor));
    }
    only_2d(m, "lattice_angle");
    if (auto e = m.get("lattice_angle")) spec_.lattice_angle_deg = get_number(ctx_, *e);
    if (auto e = m.get("lattice_origin")) spec_.lattice_origin = get_vector(ctx_, *e, dim_);
    if (auto e = m.get("partial_volumes")) spec_.partial_volumes = get_bool(ctx_, *e);
  }

  void read_materials() {
    const Entry all = root_.require("materials");
    if (is_null(all) || all.value.size() == 0)
      ctx_.fail(all.key, all.path, "no materials defined: at least one is needed");
    for (const auto& pair : all.value) {
      MaterialSpec mat;
      mat.name = pair.first.Scalar();
      const MapView m(ctx_, Entry{pair.first, pair.second, fmt::format("materials.{}", mat.name)});
      mat.source = ctx_.ref(pair.first, m.self().path);
      if (auto e = m.get("model"))
        mat.model = static_cast<SolidModel>(
            get_choice(ctx_, *e, {"lps", "pmb", "correspondence"}, "model"));
      if (auto e = m.get("stabilization")) {
        if (mat.model != SolidModel::correspondence)
          ctx_.fail(e->key, e->path, "stabilization applies only to model: correspondence");
        mat.stabilization = get_non_negative(ctx_, *e);
      }
      mat.density = get_positive(ctx_, m.require("density"));
      read_elastic(m, mat);
      if (auto e = m.get("influence"))
        mat.influence.kind = static_cast<InfluenceKind>(
            get_choice(ctx_, *e, {"gaussian", "constant", "inverse_distance"}, "influence"));
      if (auto e = m.get("influence_alpha")) {
        if (mat.influence.kind != InfluenceKind::gaussian)
          ctx_.fail(e->key, e->path, "influence_alpha applies only to the gaussian influence");
        mat.influence.alpha = get_positive(ctx_, *e);
      }
      const std::vector<Entry> fracture =
          present(m, {"fracture_energy", "fracture_toughness", "critical_stretch"});
      if (fracture.size() > 1)
        ctx_.fail(fracture[1].key, fracture[1].path,
                  fmt::format("more than one fracture criterion ({}): give at most one",
                              key_list(fracture)));
      if (!fracture.empty()) {
        const std::string kind = leaf_name(fracture[0].path);
        mat.fracture.kind = kind == "fracture_energy"      ? FractureSpec::Kind::energy
                            : kind == "fracture_toughness" ? FractureSpec::Kind::toughness
                                                           : FractureSpec::Kind::critical_stretch;
        mat.fracture.value = get_positive(ctx_, fracture[0]);
      }
      read_fracture_calibration(ctx_, m, fracture, spec_, mat);
      spec_.materials.emplace(mat.name, std::move(mat));
    }
  }

  void read_elastic(const MapView& m, MaterialSpec& mat) {
    static const std::vector<std::string> names = {"youngs_modulus", "poisson_ratio",
                                                   "bulk_modulus", "shear_modulus"};
    const bool pmb = mat.model == SolidModel::pmb;
    std::vector<Entry> given = present(m, names);
    if (given.size() > 2)
      ctx_.fail(given[2].key, given[2].path,
                fmt::format("give exactly two of {}; got {}", join(names, ", "), key_list(given)));
    // PMB fixes nu = 1/4, so a single modulus determines the rest.
    const bool single_ok = pmb && given.size() == 1 && leaf_name(given[0].path) != "poisson_ratio";
    if (given.size() < 2 && !single_ok)
      ctx_.fail(m.self().key, m.self().path,
                fmt::format("missing elastic constants: give exactly two of {}{} (got {})",
                            join(names, ", "),
                            pmb ? ", or for pmb a single modulus" : "",
                            given.empty() ? "none" : key_list(given)));
    ElasticKey keys[2] = {};
    double values[2] = {};
    for (std::size_t i = 0; i < given.size(); ++i) {
      const std::string name = leaf_name(given[i].path);
      keys[i] = static_cast<ElasticKey>(
          std::find(names.begin(), names.end(), name) - names.begin());
      if (keys[i] != ElasticKey::poisson_ratio) {
        values[i] = get_positive(ctx_, given[i]);
        continue;
      }
      values[i] = get_number(ctx_, given[i]);
      if (pmb && std::abs(values[i] - 0.25) > kPmbPoissonTolerance)
        ctx_.fail(given[i].value, given[i].path,
                  fmt::format("the pmb model has a fixed Poisson ratio of 0.25 (3D and 2D plane "
                              "strain); poisson_ratio {} is not allowed",
                              values[i]));
      if (!(values[i] > -1 && values[i] < 0.5))
        ctx_.fail(given[i].value, given[i].path,
                  fmt::format("poisson_ratio {} is outside (-1, 0.5)", values[i]));
    }
    if (single_ok) {
      keys[1] = ElasticKey::poisson_ratio;
      values[1] = 0.25;
    }
    ElasticConstants c = elastic_from_pair(keys[0], values[0], keys[1], values[1]);
    const Entry& last = given.back();
    const std::string pair_text =
        given.size() == 2 ? fmt::format("{} and {}", leaf_name(given[0].path), leaf_name(given[1].path))
                          : leaf_name(given[0].path);
    if (!(c.poisson_ratio > -1 && c.poisson_ratio < 0.5))
      ctx_.fail(last.value, last.path,
                fmt::format("{} imply a Poisson ratio of {}, outside (-1, 0.5)", pair_text,
                            c.poisson_ratio));
    if (pmb) {
      if (std::abs(c.poisson_ratio - 0.25) > kPmbPoissonTolerance)
        ctx_.fail(last.value, last.path,
                  fmt::format("the pmb model has a fixed Poisson ratio of 0.25 (3D and 2D plane "
                              "strain), but {} imply {}",
                              pair_text, c.poisson_ratio));
      // Make the four constants consistent with exactly 1/4, keeping the
      // modulus given first in the order E, K, G.
      const ElasticKey keep = keys[0] == ElasticKey::poisson_ratio ? keys[1]
                              : keys[1] == ElasticKey::poisson_ratio
                                  ? keys[0]
                                  : std::min(keys[0], keys[1]);
      const double kept = keep == keys[0] ? values[0] : values[1];
      c = elastic_from_pair(keep, kept, ElasticKey::poisson_ratio, 0.25);
    }
    mat.youngs_modulus = c.youngs_modulus;
    mat.poisson_ratio = c.poisson_ratio;
    mat.bulk_modulus = c.bulk_modulus;
    mat.shear_modulus = c.shear_modulus;
  }

  void read_bodies(RegionReader& regions) {
    const Entry all = root_.require("bodies");
    const std::vector<Entry> items = list_items(ctx_, all);
    if (items.empty()) ctx_.fail(all.key, all.path, "no bodies defined: at least one is needed");
    std::vector<std::string> materials;
    for (const auto& entry : spec_.materials) materials.push_back(entry.first);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView m(ctx_, items[i]);
      BodySpec body;
      body.name = entry_name(m, "body", i, body_names_);
      const Entry mat = m.require("material");
      body.material = get_string(ctx_, mat);
      if (!spec_.materials.count(body.material))
        ctx_.fail(mat.value, mat.path,
                  fmt::format("unknown material '{}'{}", body.material,
                              suggestion(body.material, materials).empty()
                                  ? fmt::format(" (materials defines: {})", join(materials, ", "))
                                  : suggestion(body.material, materials)));
      body.region = regions.read(m.require("region"));
      if (auto e = m.get("rigid")) body.rigid = get_bool(ctx_, *e);
      if (auto e = m.get("initial_velocity")) body.initial_velocity = get_vector(ctx_, *e, dim_);
      read_pre_strain(m, body);
      body.source = ctx_.ref(items[i].key, items[i].path);
      spec_.bodies.push_back(std::move(body));
    }
  }

  // A dim_ x dim_ matrix written as a list of rows, [[a, b], [c, d]]; zero outside
  // the leading block in 2D.
  Mat<3> get_matrix(const Entry& e) {
    const std::string expected = fmt::format(
        "a {0} x {0} matrix {1} (a list of {0} rows of {0} numbers)", dim_,
        dim_ == 2 ? "[[xx, xy], [yx, yy]]" : "[[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]]");
    const auto size = static_cast<std::size_t>(dim_);
    if (is_null(e)) ctx_.fail(e.key, e.path, fmt::format("missing value: expected {}", expected));
    if (!e.value.IsSequence() || e.value.size() != size)
      ctx_.fail(e.value, e.path,
                fmt::format("expected {} for dimension {}, got {}", expected, dim_,
                            e.value.IsSequence() ? fmt::format("{} rows", e.value.size())
                                                 : describe(e.value)));
    Mat<3> h = Mat<3>::Zero();
    const std::vector<Entry> rows = list_items(ctx_, e);
    for (std::size_t r = 0; r < size; ++r) {
      const Entry& row = rows[r];
      if (!row.value.IsSequence() || row.value.size() != size)
        ctx_.fail(row.value, row.path,
                  fmt::format("row {} of the matrix must be a list of {} numbers, got {}{}", r,
                              dim_,
                              row.value.IsSequence() ? fmt::format("{} numbers", row.value.size())
                                                     : describe(row.value),
                              row.value.IsSequence() ? "" : " (expected " + expected + ")"));
      for (std::size_t c = 0; c < size; ++c) {
        YAML::Node item = row.value[c];
        h(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
            get_number(ctx_, Entry{item, item, fmt::format("{}.{}", row.path, c)});
      }
    }
    return h;
  }

  // initial_displacement_gradient H and origin X0: y = X + H (X - X0) at t = 0.
  void read_pre_strain(const MapView& m, BodySpec& body) {
    if (auto e = m.get("initial_displacement_gradient")) {
      if (body.rigid)
        ctx_.fail(e->key, e->path,
                  "initial_displacement_gradient does not apply to a rigid body (its points "
                  "never move)");
      const Mat<3> h = get_matrix(*e);
      // A deformation that folds the body onto itself has no meaning as a pre-strain.
      // Fixed-size blocks: closed-form determinants (a dynamic block would go through LU).
      const Mat<3> f = Mat<3>::Identity() + h;
      const double jacobian = dim_ == 2 ? f.topLeftCorner<2, 2>().determinant() : f.determinant();
      if (!(jacobian > 0))
        ctx_.fail(e->value, e->path,
                  fmt::format("initial_displacement_gradient inverts the body: det(I + H) = {:.6g}, "
                              "must be > 0",
                              jacobian));
      body.initial_displacement_gradient = h;
    }
    if (auto e = m.get("initial_displacement_origin")) {
      if (!body.initial_displacement_gradient)
        ctx_.fail(e->key, e->path,
                  "initial_displacement_origin applies only with initial_displacement_gradient");
      body.initial_displacement_origin = get_vector(ctx_, *e, dim_);
    }
  }

  void read_precracks() {
    const auto all = root_.get("precracks");
    if (!all) return;
    for (const Entry& item : list_items(ctx_, *all)) {
      const MapView m(ctx_, item);
      const std::vector<Entry> forms = present(m, {"segment", "rectangle", "disk"});
      if (forms.empty())
        ctx_.fail(item.key, item.path, "a precrack needs segment (2D), rectangle or disk (3D)");
      if (forms.size() > 1)
        ctx_.fail(forms[1].key, forms[1].path, "a precrack is one of segment, rectangle or disk");
      PrecrackSpec crack;
      const Entry& form = forms[0];
      if (leaf_name(form.path) == "segment") {
        if (dim_ != 2)
          ctx_.fail(form.key, form.path, "precrack segment is 2D only; in 3D use rectangle");
        const std::vector<Entry> ends = list_items(ctx_, form);
        if (ends.size() != 2)
          ctx_.fail(is_null(form) ? form.key : form.value, form.path,
                    fmt::format("a segment is two points [[x, y], [x, y]], got {} entries",
                                ends.size()));
        crack.a = get_vector(ctx_, ends[0], 2);
        crack.b = get_vector(ctx_, ends[1], 2);
        if (crack.a == crack.b) ctx_.fail(form.value, form.path, "segment has zero length");
      } else if (leaf_name(form.path) == "disk") {
        if (dim_ != 3) ctx_.fail(form.key, form.path, "precrack disk is 3D only; in 2D use segment");
        const MapView r(ctx_, form);
        crack.a = get_vector(ctx_, r.require("center"), 3);
        const Entry normal = r.require("normal");
        crack.edge1 = get_vector(ctx_, normal, 3);
        if (crack.edge1.norm() == 0) ctx_.fail(normal.value, normal.path, "normal must be non-zero");
        crack.edge1.normalize();
        crack.radius = get_positive(ctx_, r.require("radius"));
      } else {
        if (dim_ != 3)
          ctx_.fail(form.key, form.path, "precrack rectangle is 3D only; in 2D use segment");
        const MapView r(ctx_, form);
        crack.a = get_vector(ctx_, r.require("corner"), 3);
        crack.edge1 = get_vector(ctx_, r.require("edge1"), 3);
        const Entry edge2 = r.require("edge2");
        crack.edge2 = get_vector(ctx_, edge2, 3);
        if (crack.edge1.cross(crack.edge2).norm() == 0)
          ctx_.fail(edge2.value, edge2.path, "edge1 and edge2 must be non-zero and not parallel");
      }
      crack.source = ctx_.ref(item.key, item.path);
      spec_.precracks.push_back(crack);
    }
  }

  // Index 0..2 of a component name valid in this dimension.
  int component(const Entry& e, const std::string& name) {
    const std::string axes = dim_ == 2 ? "xy" : "xyz";
    const std::size_t i = axes.find(name);
    if (name.size() != 1 || i == std::string::npos)
      ctx_.fail(e.value, e.path,
                fmt::format("unknown component '{}' (expected {} in {}D)", name,
                            dim_ == 2 ? "x or y" : "x, y or z", dim_));
    return static_cast<int>(i);
  }

  void read_boundaries(RegionReader& regions) {
    const auto all = root_.get("boundary_conditions");
    if (!all) return;
    NameSet names(ctx_, "boundary condition");
    const std::vector<Entry> items = list_items(ctx_, *all);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView m(ctx_, items[i]);
      BoundarySpec bc;
      bc.name = entry_name(m, "bc", i, names);
      read_face_pressure(ctx_, m, dim_, bc);
      if (!bc.pressure) bc.region = regions.read(m.require("region"));
      if (auto e = m.get("body")) {
        bc.body = get_string(ctx_, *e);
        if (!body_names_.has(bc.body)) {
          std::string hint = suggestion(bc.body, body_names_.names());
          if (hint.empty()) hint = fmt::format(" (bodies: {})", join(body_names_.names(), ", "));
          ctx_.fail(e->value, e->path, fmt::format("unknown body '{}'{}", bc.body, hint));
        }
      }
      if (auto e = m.get("fixed")) {
        for (const Entry& c : list_items(ctx_, *e)) {
          const int axis = component(c, get_string(ctx_, c));
          if (bc.fixed[axis])
            ctx_.fail(c.value, c.path, fmt::format("component {} is listed twice", "xyz"[axis]));
          bc.fixed[axis] = true;
        }
      }
      if (auto e = m.get("velocity")) {
        const MapView v(ctx_, *e);
        if (e->value.IsMap()) {
          for (const auto& pair : e->value) {
            const Entry c = *v.get(pair.first.Scalar());
            const int axis = component(Entry{c.key, c.key, c.path}, pair.first.Scalar());
            if (bc.fixed[axis])
              ctx_.fail(c.key, c.path,
                        fmt::format("component {} is both fixed and given a velocity", "xyz"[axis]));
            bc.velocity[axis] = get_number(ctx_, c);
          }
        }
      }
      if (auto e = m.get("body_force")) bc.body_force = get_vector(ctx_, *e, dim_);
      if (auto e = m.get("ramp_steps")) {
        bc.ramp_steps = get_integer(ctx_, *e);
        if (bc.ramp_steps < 0)
          ctx_.fail(e->value, e->path, fmt::format("ramp_steps must be >= 0, got {}", bc.ramp_steps));
      }
      if (auto e = m.get("no_fail")) bc.no_fail = get_bool(ctx_, *e);
      bc.source = ctx_.ref(items[i].key, items[i].path);
      spec_.boundaries.push_back(std::move(bc));
    }
  }

  void read_symmetry_planes(RegionReader& regions) {
    const auto all = root_.get("symmetry_planes");
    if (!all) return;
    const std::vector<Entry> items = list_items(ctx_, *all);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView m(ctx_, items[i]);
      SymmetryPlaneSpec plane;
      static const std::vector<std::string> axes3 = {"x", "y", "z"};
      static const std::vector<std::string> axes2 = {"x", "y"};
      plane.axis = static_cast<int>(get_choice(ctx_, m.require("axis"), dim_ == 3 ? axes3 : axes2, "axis"));
      plane.position = get_number(ctx_, m.require("position"));
      if (auto e = m.get("region")) plane.region = regions.read(*e);
      plane.source = ctx_.ref(items[i].key, items[i].path);
      spec_.symmetry_planes.push_back(std::move(plane));
    }
  }

  void read_probes() {
    const auto all = root_.get("probes");
    if (!all) return;
    NameSet names(ctx_, "probe");
    const std::vector<Entry> items = list_items(ctx_, *all);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const MapView m(ctx_, items[i]);
      ProbeSpec probe;
      probe.name = entry_name(m, "probe", i, names);
      static const std::vector<std::string> fields = {"displacement", "velocity", "damage",
                                                      "pressure", "fluid_front",
                                                      "damage_front"};
      const Entry field = m.require("field");
      probe.field = fields[get_choice(ctx_, field, fields, "probe field")];
      const bool fluid_probe = probe.field == "pressure" || probe.field == "fluid_front";
      if (fluid_probe && spec_.fluids.empty())
        ctx_.fail(field.value, field.path,
                  fmt::format("probe field '{}' needs a fluid (the case has no fluids)", probe.field));
      if (probe.field == "fluid_front") {
        // A front has no point: it is the largest coordinate along `axis` of a fluid
        // point with at least `min_neighbours` fluid points within the horizon.
        if (auto e = m.get("point"))
          ctx_.fail(e->key, e->path, "a fluid_front probe takes no point (give axis)");
        // "-y": the front is the smallest coordinate (a crack that grows downwards).
        static const std::vector<std::string> axes3 = {"x", "y", "z", "-x", "-y", "-z"};
        static const std::vector<std::string> axes2 = {"x", "y", "-x", "-y"};
        const auto choice = static_cast<int>(
            get_choice(ctx_, m.require("axis"), dim_ == 3 ? axes3 : axes2, "axis"));
        probe.axis = choice % dim_;
        probe.reversed = choice >= dim_;
        if (auto e = m.get("min_neighbours")) {
          const long count = get_integer(ctx_, *e);
          if (count < 0)
            ctx_.fail(e->value, e->path, fmt::format("min_neighbours must be >= 0, got {}", count));
          probe.min_neighbours = count;
        }
      } else if (probe.field == "damage_front") {
        read_damage_front(m, probe);
      } else {
        probe.point = get_vector(ctx_, m.require("point"), dim_);
        for (const char* key : {"axis", "min_neighbours"})
          if (auto e = m.get(key))
            ctx_.fail(e->key, e->path, fmt::format("'{}' applies only to fluid_front probes", key));
      }
      if (probe.field != "damage_front")
        for (const char* key : {"direction", "threshold"})
          if (auto e = m.get(key))
            ctx_.fail(e->key, e->path, fmt::format("'{}' applies only to damage_front probes", key));
      probe.source = ctx_.ref(items[i].key, items[i].path);
      spec_.probes.push_back(std::move(probe));
    }
  }

  // damage_front: the length from `point` along `direction` to the furthest solid point
  // (reference position) with damage >= threshold (the fracture length of KGD).
  void read_damage_front(const MapView& m, ProbeSpec& probe) {
    probe.point = get_vector(ctx_, m.require("point"), dim_);
    const Entry dir = m.require("direction");
    probe.direction = get_vector(ctx_, dir, dim_);
    if (!(probe.direction.norm() > 0))
      ctx_.fail(dir.value, dir.path, "damage_front direction must be nonzero");
    probe.direction.normalize();
    if (auto e = m.get("threshold")) {
      probe.threshold = get_number(ctx_, *e);
      if (!(probe.threshold > 0 && probe.threshold <= 1))
        ctx_.fail(e->value, e->path,
                  fmt::format("threshold must be in (0, 1] (a damage), got {}", probe.threshold));
    }
    for (const char* key : {"axis", "min_neighbours"})
      if (auto e = m.get(key))
        ctx_.fail(e->key, e->path, fmt::format("'{}' applies only to fluid_front probes", key));
  }

  void read_time() {
    const MapView m(ctx_, root_.require("time"));
    const bool is_static = read_solver(ctx_, m, spec_.time);
    if (auto e = m.get("safety_factor")) {
      spec_.time.safety_factor = get_number(ctx_, *e);
      if (!(spec_.time.safety_factor > 0 && spec_.time.safety_factor <= 1))
        ctx_.fail(e->value, e->path,
                  fmt::format("safety_factor must be in (0, 1], got {}", spec_.time.safety_factor));
    }
    if (is_static) return;  // the static solver stops on its residual, not on a clock
    const std::vector<Entry> stop = present(m, {"steps", "end_time"});
    if (stop.empty())
      ctx_.fail(m.self().key, m.self().path, "missing steps or end_time (give exactly one)");
    if (stop.size() > 1)
      ctx_.fail(stop[1].key, stop[1].path, "give exactly one of steps and end_time, not both");
    if (leaf_name(stop[0].path) == "steps") {
      const long steps = get_integer(ctx_, stop[0]);
      // 0 is allowed: the run evaluates and writes the initial state only.
      if (steps < 0)
        ctx_.fail(stop[0].value, stop[0].path, fmt::format("steps must be >= 0, got {}", steps));
      spec_.time.steps = steps;
    } else {
      spec_.time.end_time = get_positive(ctx_, stop[0]);
    }
    if (auto e = m.get("dt")) spec_.time.dt = get_positive(ctx_, *e);
  }

  long non_negative_integer(const Entry& e) {
    const long value = get_integer(ctx_, e);
    if (value < 0)
      ctx_.fail(e.value, e.path, fmt::format("{} must be >= 0, got {}", leaf_name(e.path), value));
    return value;
  }

  void read_output() {
    const auto section = root_.get("output");
    if (!section) return;
    const MapView m(ctx_, *section);
    OutputSpec& out = spec_.output;
    if (auto e = m.get("frame_every")) out.frame_every = non_negative_integer(*e);
    if (auto e = m.get("series_every")) out.series_every = non_negative_integer(*e);
    // Unset (0) series interval follows the frames; with both 0 it stays 0 and
    // the run picks the interval (documented in docs/case-file.md).
    if (out.series_every == 0) out.series_every = out.frame_every;
    if (auto e = m.get("fields")) {
      for (const Entry& f : list_items(ctx_, *e)) {
        const std::string name = get_string(ctx_, f);
        if (std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end())
          ctx_.fail(f.value, f.path, fmt::format("field '{}' is listed twice", name));
        out.fields.push_back(name);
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
