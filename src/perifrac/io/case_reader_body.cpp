// The `bodies` list (with pre-strains) and the `precracks` list (docs/case-file.md).
#include <Eigen/Geometry>  // cross()
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "perifrac/io/case_reader_sections.hpp"
#include "perifrac/io/parameter_fields.hpp"
#include "perifrac/io/point_file.hpp"
#include "perifrac/solid/toughness_calibration.hpp"

namespace perifrac::case_detail {

namespace {

// A dim x dim matrix written as a list of rows, [[a, b], [c, d]]; zero outside
// the leading block in 2D.
Mat<3> get_matrix(const CaseContext& ctx, const Entry& e, int dim) {
  const std::string expected = fmt::format(
      "a {0} x {0} matrix {1} (a list of {0} rows of {0} numbers)", dim,
      dim == 2 ? "[[xx, xy], [yx, yy]]" : "[[xx, xy, xz], [yx, yy, yz], [zx, zy, zz]]");
  const auto size = static_cast<std::size_t>(dim);
  if (is_null(e)) ctx.fail(e.key, e.path, fmt::format("missing value: expected {}", expected));
  if (!e.value.IsSequence() || e.value.size() != size)
    ctx.fail(e.value, e.path,
              fmt::format("expected {} for dimension {}, got {}", expected, dim,
                          e.value.IsSequence() ? fmt::format("{} rows", e.value.size())
                                               : describe(e.value)));
  Mat<3> h = Mat<3>::Zero();
  const std::vector<Entry> rows = list_items(ctx, e);
  for (std::size_t r = 0; r < size; ++r) {
    const Entry& row = rows[r];
    if (!row.value.IsSequence() || row.value.size() != size)
      ctx.fail(row.value, row.path,
                fmt::format("row {} of the matrix must be a list of {} numbers, got {}{}", r,
                            dim,
                            row.value.IsSequence() ? fmt::format("{} numbers", row.value.size())
                                                   : describe(row.value),
                            row.value.IsSequence() ? "" : " (expected " + expected + ")"));
    for (std::size_t c = 0; c < size; ++c) {
      YAML::Node item = row.value[c];
      h(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          get_number(ctx, Entry{item, item, fmt::format("{}.{}", row.path, c)});
    }
  }
  return h;
}

// initial_displacement_gradient H and origin X0: y = X + H (X - X0) at t = 0.
void read_pre_strain(const CaseContext& ctx, const MapView& m, int dim, BodySpec& body) {
  if (auto e = m.get("initial_displacement_gradient")) {
    if (body.rigid)
      ctx.fail(e->key, e->path,
                "initial_displacement_gradient does not apply to a rigid body (its points "
                "never move)");
    const Mat<3> h = get_matrix(ctx, *e, dim);
    // A deformation that folds the body onto itself has no meaning as a pre-strain.
    // Fixed-size blocks: closed-form determinants (a dynamic block would go through LU).
    const Mat<3> f = Mat<3>::Identity() + h;
    const double jacobian = dim == 2 ? f.topLeftCorner<2, 2>().determinant() : f.determinant();
    if (!(jacobian > 0))
      ctx.fail(e->value, e->path,
                fmt::format("initial_displacement_gradient inverts the body: det(I + H) = {:.6g}, "
                            "must be > 0",
                            jacobian));
    body.initial_displacement_gradient = h;
  }
  if (auto e = m.get("initial_displacement_origin")) {
    if (!body.initial_displacement_gradient)
      ctx.fail(e->key, e->path,
                "initial_displacement_origin applies only with initial_displacement_gradient");
    set_field(ctx, *e, body_params().field("initial_displacement_origin"), body, dim);
  }
}

// The body's own lattice (spacing, horizon, angle, origin); a horizon or angle of its own
// must still have a toughness calibration when its material derives s_c from one.
void read_body_lattice(const CaseContext& ctx, const MapView& m, const CaseSpec& spec,
                       BodySpec& body) {
  const int dim = spec.dimension;
  const Section<BodySpec>& params = body_params();
  read_field(ctx, m, params, "spacing", body, dim);
  const auto horizon = read_field(ctx, m, params, "horizon", body, dim);
  const auto angle = m.get("lattice_angle");
  if (angle && dim != 2) ctx.fail(angle->key, angle->path, "'lattice_angle' applies only to 2D cases");
  read_field(ctx, m, params, "lattice_angle", body, dim);
  read_field(ctx, m, params, "lattice_origin", body, dim);
  const MaterialSpec& mat = spec.materials.at(body.material);
  if (!(horizon || angle) || !mat.fracture.derived_from_energy() ||
      mat.fracture.calibration != FractureSpec::Calibration::lattice)
    return;
  const ToughnessRatio beta = lattice_toughness_ratio(toughness_query(
      mat, dim, body.horizon_factor.value_or(spec.horizon_factor),
      body.lattice_angle_deg.value_or(spec.lattice_angle_deg)));
  if (beta.error.empty()) return;
  const Entry& where = horizon ? *horizon : *angle;
  ctx.fail(where.value, where.path,
           fmt::format("{} (material '{}'); give it fracture_calibration: none for the "
                       "uncalibrated s_c",
                       beta.error, body.material));
}

// `points: FILE`, relative to the case file's directory. Without `spacing`, the nominal
// spacing is the one of a lattice cell of the points' mean volume.
void read_point_body(const CaseContext& ctx, const Entry& e, const CaseSpec& spec,
                     const std::vector<std::string>& materials, BodySpec& body) {
  namespace fs = std::filesystem;
  const std::string given = get_string(ctx, e);
  const fs::path file = fs::path(ctx.file()).parent_path() / given;
  const std::string extension = file.extension().string();
  if (extension == ".vtu")
    ctx.fail(e.value, e.path,
             "VTU point files are not supported: write the points as CSV (x, y[, z], volume)");
  if (extension != ".csv")
    ctx.fail(e.value, e.path,
             fmt::format("a point file is a .csv file, got '{}'", given));
  std::error_code error;
  if (!fs::is_regular_file(file, error))
    ctx.fail(e.value, e.path, fmt::format("point file '{}' not found", file.string()));
  auto points = std::make_shared<PointFile>(
      read_point_csv(file.string(), given, spec.dimension, materials, e.path));
  if (!body.spacing) {
    // Equal volumes (a lattice written out) give that volume exactly, not a rounded sum / n.
    const auto [least, most] = std::minmax_element(points->volume.begin(), points->volume.end());
    double mean = *least;
    if (*least != *most) {
      mean = 0;
      for (double v : points->volume) mean += v;
      mean /= static_cast<double>(points->volume.size());
    }
    body.spacing = spec.dimension == 3 ? std::cbrt(mean) : std::sqrt(mean / spec.thickness);
  }
  body.points = std::move(points);
}

// jitter: {amplitude: A, seed: S}, on a lattice body.
void read_jitter(const CaseContext& ctx, const MapView& m, BodySpec& body, int dim) {
  const auto e = m.get("jitter");
  if (!e) return;
  if (body.points)
    ctx.fail(e->key, e->path, "jitter applies to a region's lattice, not to a point file");
  const MapView j(ctx, *e);
  const Entry amplitude = j.require("amplitude");
  set_field(ctx, amplitude, body_params().field("jitter.amplitude"), body, dim);
  if (!(body.jitter_amplitude < 0.5))
    ctx.fail(amplitude.value, amplitude.path,
             fmt::format("jitter amplitude must be in [0, 0.5) (a multiple of the spacing), "
                         "got {}",
                         body.jitter_amplitude));
  set_field(ctx, j.require("seed"), body_params().field("jitter.seed"), body, dim);
}

}  // namespace

void read_bodies(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                 NameSet& body_names, CaseSpec& spec) {
  const Section<BodySpec>& params = body_params();
  const int dim = spec.dimension;
  const Entry all = root.require("bodies");
  const std::vector<Entry> items = list_items(ctx, all);
  if (items.empty()) ctx.fail(all.key, all.path, "no bodies defined: at least one is needed");
  std::vector<std::string> materials;
  for (const auto& entry : spec.materials) materials.push_back(entry.first);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const MapView m(ctx, items[i]);
    BodySpec body;
    body.name = entry_name(m, "body", i, body_names);
    const Entry mat = m.require("material");
    body.material = get_string(ctx, mat);
    if (!spec.materials.count(body.material))
      ctx.fail(mat.value, mat.path,
                fmt::format("unknown material '{}'{}", body.material,
                            suggestion(body.material, materials).empty()
                                ? fmt::format(" (materials defines: {})", join(materials, ", "))
                                : suggestion(body.material, materials)));
    const std::vector<Entry> forms = present(m, {"region", "points"});
    if (forms.empty())
      ctx.fail(items[i].key, items[i].path + ".region",
               "a body needs region (a lattice fill) or points (a point file)");
    if (forms.size() > 1)
      ctx.fail(forms[1].key, forms[1].path, "a body has region or points, not both");
    if (leaf_name(forms[0].path) == "region") {
      body.region = regions.read(forms[0]);
    } else {
      if (m.has("lattice_angle") || m.has("lattice_origin")) {
        const Entry where = *m.get(m.has("lattice_angle") ? "lattice_angle" : "lattice_origin");
        ctx.fail(where.key, where.path, "a body of a point file has no lattice to place");
      }
      read_field(ctx, m, params, "spacing", body, dim);
      read_point_body(ctx, forms[0], spec, materials, body);
    }
    read_jitter(ctx, m, body, dim);
    read_field(ctx, m, params, "rigid", body, dim);
    read_field(ctx, m, params, "initial_velocity", body, dim);
    read_pre_strain(ctx, m, dim, body);
    read_body_lattice(ctx, m, spec, body);
    body.source = ctx.ref(items[i].key, items[i].path);
    spec.bodies.push_back(std::move(body));
  }
}

void read_precracks(const CaseContext& ctx, const MapView& root, CaseSpec& spec) {
  const int dim = spec.dimension;
  const auto all = root.get("precracks");
  if (!all) return;
  for (const Entry& item : list_items(ctx, *all)) {
    const MapView m(ctx, item);
    const std::vector<Entry> forms = present(m, {"segment", "rectangle", "disk"});
    if (forms.empty())
      ctx.fail(item.key, item.path, "a precrack needs segment (2D), rectangle or disk (3D)");
    if (forms.size() > 1)
      ctx.fail(forms[1].key, forms[1].path, "a precrack is one of segment, rectangle or disk");
    PrecrackSpec crack;
    const Entry& form = forms[0];
    if (leaf_name(form.path) == "segment") {
      if (dim != 2)
        ctx.fail(form.key, form.path, "precrack segment is 2D only; in 3D use rectangle");
      const std::vector<Entry> ends = list_items(ctx, form);
      if (ends.size() != 2)
        ctx.fail(is_null(form) ? form.key : form.value, form.path,
                  fmt::format("a segment is two points [[x, y], [x, y]], got {} entries",
                              ends.size()));
      crack.a = get_vector(ctx, ends[0], 2);
      crack.b = get_vector(ctx, ends[1], 2);
      if (crack.a == crack.b) ctx.fail(form.value, form.path, "segment has zero length");
    } else if (leaf_name(form.path) == "disk") {
      if (dim != 3) ctx.fail(form.key, form.path, "precrack disk is 3D only; in 2D use segment");
      const MapView r(ctx, form);
      crack.a = get_vector(ctx, r.require("center"), 3);
      const Entry normal = r.require("normal");
      crack.edge1 = get_vector(ctx, normal, 3);
      if (crack.edge1.norm() == 0) ctx.fail(normal.value, normal.path, "normal must be non-zero");
      crack.edge1.normalize();
      set_field(ctx, r.require("radius"), precrack_params().field("disk.radius"), crack, dim);
    } else {
      if (dim != 3)
        ctx.fail(form.key, form.path, "precrack rectangle is 3D only; in 2D use segment");
      const MapView r(ctx, form);
      crack.a = get_vector(ctx, r.require("corner"), 3);
      crack.edge1 = get_vector(ctx, r.require("edge1"), 3);
      const Entry edge2 = r.require("edge2");
      crack.edge2 = get_vector(ctx, edge2, 3);
      if (crack.edge1.cross(crack.edge2).norm() == 0)
        ctx.fail(edge2.value, edge2.path, "edge1 and edge2 must be non-zero and not parallel");
    }
    crack.source = ctx.ref(item.key, item.path);
    spec.precracks.push_back(crack);
  }
}

}  // namespace perifrac::case_detail
