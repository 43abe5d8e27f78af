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

}  // namespace perifrac::case_detail
