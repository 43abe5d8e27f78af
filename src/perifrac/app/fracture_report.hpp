#pragma once
// What the fracture criterion of each material is, for `check`, the run log and
// summary.json: s_c in use, the energy argument's s_c and the lattice ratio beta.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "perifrac/solid/material_law.hpp"

namespace perifrac {

inline std::string fracture_description(const MaterialLaw& law) {
  if (law.critical_stretch <= 0) return "none (unbreakable)";
  if (law.softens())  // s_0 s_1 = s_c^2, s_c the brittle criterion's (calibrated where it is)
    return fmt::format("bilinear: softens from {:.6g}, breaks at {:.6g} (s_c {:.6g}{}{})", law.softening_onset,
                       law.critical_stretch, law.critical_stretch_raw / law.toughness_ratio,
                       law.fracture_energy > 0 ? fmt::format(" from G_c {:.6g} J/m^2", law.fracture_energy) : "",
                       law.toughness_calibrated
                           ? fmt::format(" / lattice ratio {:.4g} (fracture_calibration: lattice)", law.toughness_ratio)
                           : "");
  if (law.fracture_energy <= 0) return fmt::format("{:.6g} (given)", law.critical_stretch);
  if (!law.toughness_calibrated)
    return fmt::format("{:.6g} from G_c {:.6g} J/m^2 (fracture_calibration: none)",
                       law.critical_stretch, law.fracture_energy);
  return fmt::format("{:.6g} = {:.6g} from G_c {:.6g} J/m^2 / lattice ratio {:.4g} "
                     "(fracture_calibration: lattice)",
                     law.critical_stretch, law.critical_stretch_raw, law.fracture_energy,
                     law.toughness_ratio);
}

inline nlohmann::json fracture_json(const std::vector<MaterialLaw>& laws) {
  nlohmann::json all = nlohmann::json::object();
  for (const MaterialLaw& law : laws)
    all[law.name] = {{"critical_stretch", law.critical_stretch},
                     {"critical_stretch_raw", law.critical_stretch_raw},
                     {"toughness_ratio", law.toughness_ratio},
                     {"fracture_energy", law.fracture_energy},
                     {"fracture_calibration", law.toughness_calibrated ? "lattice" : "none"},
                     {"fracture_law", law.softens() ? "bilinear" : "brittle"},
                     {"softening_onset_stretch", law.softening_onset}};
  return all;
}

}  // namespace perifrac
