// The `materials` map: model, density, elastic constants, influence and fracture
// criterion of each material (docs/case-file.md, "materials").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "perifrac/io/case_elastic.hpp"
#include "perifrac/io/case_reader_fracture.hpp"
#include "perifrac/io/case_reader_names.hpp"
#include "perifrac/io/case_reader_sections.hpp"
#include "perifrac/io/parameter_fields.hpp"

namespace perifrac::case_detail {

namespace {

// How close a PMB material's Poisson ratio (given or implied) must be to 1/4:
// loose enough for rounding in the last digits of the moduli, tight enough to
// catch a genuine mismatch.
constexpr double kPmbPoissonTolerance = 1e-6;

void read_elastic(const CaseContext& ctx, const MapView& m, MaterialSpec& mat) {
  static const std::vector<std::string> names = {"youngs_modulus", "poisson_ratio",
                                                 "bulk_modulus", "shear_modulus"};
  const bool pmb = mat.model == SolidModel::pmb;
  std::vector<Entry> given = present(m, names);
  if (given.size() > 2)
    ctx.fail(given[2].key, given[2].path,
              fmt::format("give exactly two of {}; got {}", join(names, ", "), key_list(given)));
  // PMB fixes nu = 1/4, so a single modulus determines the rest.
  const bool single_ok = pmb && given.size() == 1 && leaf_name(given[0].path) != "poisson_ratio";
  if (given.size() < 2 && !single_ok)
    ctx.fail(m.self().key, m.self().path,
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
      values[i] = get_positive(ctx, given[i]);
      continue;
    }
    values[i] = get_number(ctx, given[i]);
    if (pmb && std::abs(values[i] - 0.25) > kPmbPoissonTolerance)
      ctx.fail(given[i].value, given[i].path,
                fmt::format("the pmb model has a fixed Poisson ratio of 0.25 (3D and 2D plane "
                            "strain); poisson_ratio {} is not allowed",
                            values[i]));
    if (!(values[i] > -1 && values[i] < 0.5))
      ctx.fail(given[i].value, given[i].path,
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
    ctx.fail(last.value, last.path,
              fmt::format("{} imply a Poisson ratio of {}, outside (-1, 0.5)", pair_text,
                          c.poisson_ratio));
  if (pmb) {
    if (std::abs(c.poisson_ratio - 0.25) > kPmbPoissonTolerance)
      ctx.fail(last.value, last.path,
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

}  // namespace

void read_materials(const CaseContext& ctx, const MapView& root, CaseSpec& spec) {
  const Section<MaterialSpec>& params = material_params();
  const Entry all = root.require("materials");
  if (is_null(all) || all.value.size() == 0)
    ctx.fail(all.key, all.path, "no materials defined: at least one is needed");
  for (const auto& pair : all.value) {
    MaterialSpec mat;
    mat.name = pair.first.Scalar();
    const MapView m(ctx, Entry{pair.first, pair.second, fmt::format("materials.{}", mat.name)});
    mat.source = ctx.ref(pair.first, m.self().path);
    read_field(ctx, m, params, "model", mat);
    if (auto e = m.get("stabilization")) {
      if (mat.model != SolidModel::correspondence)
        ctx.fail(e->key, e->path, "stabilization applies only to model: correspondence");
      set_field(ctx, *e, params.field("stabilization"), mat, spec.dimension);
    }
    read_field(ctx, m, params, "density", mat);
    read_elastic(ctx, m, mat);
    read_field(ctx, m, params, "influence", mat);
    if (auto e = m.get("influence_alpha")) {
      if (mat.influence.kind != InfluenceKind::gaussian)
        ctx.fail(e->key, e->path, "influence_alpha applies only to the gaussian influence");
      set_field(ctx, *e, params.field("influence_alpha"), mat, spec.dimension);
    }
    const std::vector<Entry> fracture =
        present(m, {"fracture_energy", "fracture_toughness", "critical_stretch"});
    if (fracture.size() > 1)
      ctx.fail(fracture[1].key, fracture[1].path,
               fmt::format("more than one fracture criterion ({}): give at most one",
                           key_list(fracture)));
    if (!fracture.empty()) {
      const std::string kind = leaf_name(fracture[0].path);
      mat.fracture.kind = kind == "fracture_energy"      ? FractureSpec::Kind::energy
                          : kind == "fracture_toughness" ? FractureSpec::Kind::toughness
                                                         : FractureSpec::Kind::critical_stretch;
      mat.fracture.value = read_number(ctx, fracture[0], params.field(kind).bounds);
    }
    read_fracture_law(ctx, m, fracture, spec, mat);
    read_fracture_calibration(ctx, m, fracture, spec, mat);
    spec.materials.emplace(mat.name, std::move(mat));
  }
}

}  // namespace perifrac::case_detail
