#pragma once
// Private to the case reader: the section readers of case_reader.cpp's Reader, one file
// a group of sections (materials; bodies and precracks; boundary conditions, symmetry
// planes and probes). Each reads its part of the root map into `spec`, in the order
// Reader::read calls them (later sections may check names or values of earlier ones).
#include "perifrac/io/case_reader_names.hpp"
#include "perifrac/io/case_regions.hpp"
#include "perifrac/io/case_yaml_util.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac::case_detail {

// case_reader_material.cpp. Needs the discretization (the lattice calibration).
void read_materials(const CaseContext& ctx, const MapView& root, CaseSpec& spec);

// case_reader_body.cpp. Body names go into `body_names` (boundary conditions and fluids
// refer to them).
void read_bodies(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                 NameSet& body_names, CaseSpec& spec);
void read_precracks(const CaseContext& ctx, const MapView& root, CaseSpec& spec);

// case_reader_boundary.cpp.
void read_boundaries(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                     const NameSet& body_names, CaseSpec& spec);
void read_symmetry_planes(const CaseContext& ctx, const MapView& root, RegionReader& regions,
                          CaseSpec& spec);
void read_probes(const CaseContext& ctx, const MapView& root, CaseSpec& spec);  // after fluids

}  // namespace perifrac::case_detail
