#include "perifrac/io/case_reader_fracture.hpp"

#include <fmt/format.h>

#include "perifrac/io/parameter_fields.hpp"
#include "perifrac/solid/toughness_calibration.hpp"

namespace perifrac::case_detail {

void read_fracture_calibration(const CaseContext& ctx, const MapView& m,
                               const std::vector<Entry>& fracture, const CaseSpec& spec,
                               MaterialSpec& mat) {
  const bool from_energy = mat.fracture.derived_from_energy();
  const auto given = m.get("fracture_calibration");
  if (given) {
    if (!from_energy)
      ctx.fail(given->key, given->path,
               "fracture_calibration applies only with fracture_energy or fracture_toughness "
               "(a given critical_stretch is used as it is)");
    set_field(ctx, *given, material_params().field("fracture_calibration"), mat, spec.dimension);
  }
  if (!from_energy || mat.fracture.calibration != FractureSpec::Calibration::lattice) return;
  const ToughnessRatio beta = lattice_toughness_ratio(
      toughness_query(mat, spec.dimension, spec.horizon_factor, spec.lattice_angle_deg));
  if (beta.error.empty()) return;
  const Entry& where = given ? *given : fracture[0];
  ctx.fail(given ? where.value : where.key, where.path,
           fmt::format("{}; give fracture_calibration: none for the uncalibrated s_c", beta.error));
}

void read_fracture_law(const CaseContext& ctx, const MapView& m, const std::vector<Entry>& fracture,
                       const CaseSpec& spec, MaterialSpec& mat) {
  const Section<MaterialSpec>& params = material_params();
  const auto law = m.get("fracture_law");
  if (law) set_field(ctx, *law, params.field("fracture_law"), mat, spec.dimension);
  const bool bilinear = mat.fracture.law == FractureSpec::Law::bilinear;
  if (const auto ratio = m.get("softening_ratio")) {
    if (!bilinear)
      ctx.fail(ratio->key, ratio->path, "softening_ratio applies only with fracture_law: bilinear");
    set_field(ctx, *ratio, params.field("softening_ratio"), mat, spec.dimension);
    if (!(mat.fracture.softening_ratio > 1))
      ctx.fail(ratio->value, ratio->path,
               fmt::format("softening_ratio must be > 1 (s_1 / s_0), got {}", mat.fracture.softening_ratio));
  }
  if (!bilinear) return;
  if (mat.model == SolidModel::correspondence)
    ctx.fail(law->value, law->path, "fracture_law: bilinear applies to lps and pmb, not correspondence");
  if (fracture.empty())
    ctx.fail(law->value, law->path,
             "fracture_law: bilinear needs a fracture criterion (fracture_energy, fracture_toughness "
             "or critical_stretch)");
}

}  // namespace perifrac::case_detail
