#pragma once
// What the fracture criterion of each material is, for `check`, the run log and
// summary.json: s_c in use, the energy argument's s_c and the lattice ratio beta.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "perifrac/solid/material_law.hpp"
#include "perifrac/spec/in_situ_spec.hpp"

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

// The in-situ phase (`in_situ`) for `check` and the run log; empty when there is none.
inline std::string in_situ_description(const InSituSpec& in_situ, double dt, double case_damping) {
  if (!in_situ.enabled()) return "";
  return fmt::format("in situ: steps 0-{} (to t = {:.6g} s) without bond breaking, damping {:.6g} 1/s; "
                     "then the criterion counts from {}{}",
                     in_situ.steps, static_cast<double>(in_situ.steps) * dt, in_situ.damping.value_or(case_damping),
                     in_situ.measures_from_in_situ() ? "each bond's tensile stretch then (fracture_reference: in_situ)"
                                                     : "the unstressed lattice (fracture_reference: undeformed)",
                     in_situ.fluid == InSituSpec::Fluid::drained
                         ? "; the fluid drained (at its initial density) and the inflows waiting until then"
                         : "");
}

// The set-up lines of the run log: the criterion of each breakable material, the phase.
inline std::vector<std::string> fracture_setup_lines(const std::vector<MaterialLaw>& laws, const InSituSpec& in_situ,
                                                     double dt, double case_damping) {
  std::vector<std::string> lines;
  for (const MaterialLaw& law : laws)
    if (law.critical_stretch > 0)
      lines.push_back(fmt::format("material {}: critical stretch {}", law.name, fracture_description(law)));
  if (in_situ.enabled()) lines.push_back(in_situ_description(in_situ, dt, case_damping));
  return lines;
}

inline nlohmann::json in_situ_json(const InSituSpec& in_situ, double dt, double case_damping) {
  return {{"steps", in_situ.steps},
          {"end_time", static_cast<double>(in_situ.steps) * dt},
          {"damping", in_situ.damping.value_or(case_damping)},
          {"fracture_reference", in_situ.measures_from_in_situ() ? "in_situ" : "undeformed"},
          {"fluid", in_situ.fluid == InSituSpec::Fluid::drained ? "drained" : "sealed"}};
}

}  // namespace perifrac
