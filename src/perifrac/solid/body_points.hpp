#pragma once
// The reference points of one body (docs/case-file.md, "bodies"): its region's lattice
// fill, moved by the body's seeded jitter if it has one, or the points of its point file.
#include <vector>

#include "perifrac/solid/body_lattice.hpp"
#include "perifrac/spec/case_spec.hpp"

namespace perifrac {

struct BodyPoints {
  std::vector<Vec3> position;  // in the fill order (or the file's), before any sort
  std::vector<double> volume;  // [m^3]
  std::vector<int> law;        // index into LatticePlan::laws
};

// Throws InputError at the body (an unbounded region, a region without a lattice point).
BodyPoints make_body_points(const CaseSpec& spec, std::size_t body, const BodyLattice& lattice);

// Moves each point by a uniform offset in [-amplitude dx, amplitude dx] per axis, drawn
// from std::mt19937_64 seeded with (seed, body) in the points' order: the same seed gives
// the same points on every machine and thread count.
void jitter_points(std::vector<Vec3>& points, int dimension, double spacing, double amplitude,
                   long seed, std::size_t body);

}  // namespace perifrac
