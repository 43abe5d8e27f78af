#pragma once
// Private to the case reader: a material's `fracture_calibration`, `fracture_law` and
// `softening_ratio` (docs/case-file.md, "Fracture").
#include <vector>

#include "perifrac/spec/case_spec.hpp"
#include "perifrac/io/case_yaml_util.hpp"

namespace perifrac::case_detail {

// Reads `fracture_calibration` of the material map m into mat.fracture.calibration (after
// the fracture criterion, `fracture`: the entries of fracture_energy/_toughness/
// critical_stretch present). Only where s_c comes from G_c or K_IC; with `lattice`, the
// lattice ratio must be in the table for this model, influence, m and lattice angle, else
// the error names the fracture key's line. Needs spec.dimension, horizon_factor and
// lattice_angle_deg.
void read_fracture_calibration(const CaseContext& ctx, const MapView& m,
                               const std::vector<Entry>& fracture, const CaseSpec& spec,
                               MaterialSpec& mat);

// Reads `fracture_law` and `softening_ratio` (before the calibration, whose table has rows
// for each law). Refuses the bilinear law on a correspondence material or without a
// fracture criterion, and a softening_ratio without the bilinear law.
void read_fracture_law(const CaseContext& ctx, const MapView& m, const std::vector<Entry>& fracture,
                       const CaseSpec& spec, MaterialSpec& mat);

}  // namespace perifrac::case_detail
