#pragma once
// The in-situ phase (`in_situ` in a case; beyond the paper): the first steps of a dynamic
// run, in which the confinement ramps up and settles while no bond breaks, as a geomechanics
// code initialises the in-situ stresses before a test starts. At its end each bond's tensile
// stretch (a confinement's Poisson strain, which the rock carries intact) can become the
// reference of the fracture criterion: such a bond breaks when stretched s_c beyond it, a
// compressed one still at s_c (docs/models.md, "The in-situ state").
#include <optional>

#include "perifrac/spec/source_ref.hpp"

namespace perifrac {

struct InSituSpec {
  long steps = 0;  // 0: no in-situ phase (the paper's runs)
  // Damping [1/s] during the phase only (the case's `damping` after it); unset: the case's.
  std::optional<double> damping;
  // in_situ: the criterion measures a bond's stretch from its tensile stretch at the phase's end;
  // undeformed: from the unstressed lattice (the paper's criterion), breaking only deferred.
  enum class FractureReference { in_situ, undeformed };
  FractureReference fracture_reference = FractureReference::in_situ;
  // The fluid's points during the phase. sealed: they evolve (a confinement that squeezes a
  // closed borehole pressurises it); drained: each keeps its initial density (the borehole
  // open to the pump while the rock is confined) and the inflows wait for the phase's end.
  enum class Fluid { sealed, drained };
  Fluid fluid = Fluid::sealed;
  SourceRef source;

  bool enabled() const { return steps > 0; }
  // Whether the force evaluation of `step` belongs to the phase: steps 0 to N (the state
  // after step N is the in-situ state; breaking and injection start with step N + 1).
  bool holds(long step) const { return enabled() && step <= steps; }
  bool drains_fluid(long step) const { return holds(step) && fluid == Fluid::drained; }
  bool measures_from_in_situ() const {
    return enabled() && fracture_reference == FractureReference::in_situ;
  }
};

}  // namespace perifrac
