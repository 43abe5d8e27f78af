#include "perifrac/app/memory_estimate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "perifrac/core/error.hpp"

namespace perifrac {

namespace {

// Per point: the store's fields, the cell sort and the output buffers (measured: 2D 300 B,
// 3D 450 B without bonds); per bond half: partner, weight, intact flag and reference length,
// plus the builder's per-point partner and weight lists while they are copied (17 + 8 bytes).
constexpr double kBytesPerPoint = 500;
constexpr double kBytesPerBondHalf = 25;

double points_in_bounds(const BodySpec& body, const BodyLattice& lattice, int dimension) {
  Vec3 lower, upper;
  if (!body.region || !body.region->bounds(lower, upper, dimension)) return 0;
  double cells = 1;
  for (int d = 0; d < dimension; ++d) cells *= std::floor((upper[d] - lower[d]) / lattice.spacing) + 2;
  return cells;
}

}  // namespace

MemoryEstimate estimate_memory(const CaseSpec& spec, const LatticePlan& plan) {
  MemoryEstimate e;
  const int D = spec.dimension;
  for (std::size_t b = 0; b < spec.bodies.size() && b < plan.bodies.size(); ++b) {
    const double n = points_in_bounds(spec.bodies[b], plan.bodies[b], D);
    const double m = plan.bodies[b].horizon_factor + 0.5 * std::sqrt(double(D));  // partial volumes
    const double family = D == 3 ? 4.0 / 3.0 * std::numbers::pi * m * m * m : std::numbers::pi * m * m;
    e.points += n;
    if (!spec.bodies[b].rigid) e.bonds += n * family;
  }
  e.bytes = e.points * kBytesPerPoint + e.bonds * kBytesPerBondHalf;
  return e;
}

std::size_t available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  while (in >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024;
    in.ignore(256, '\n');
  }
  return 0;
}

void refuse_oversized_case(const CaseSpec& spec, const LatticePlan& plan, std::size_t limit) {
  const MemoryEstimate e = estimate_memory(spec, plan);
  const double available = static_cast<double>(available_memory());
  // The tighter of the two bounds decides, and the message says which one it was.
  const bool by_option = limit > 0 && (available <= 0 || static_cast<double>(limit) < available);
  const double bound = by_option ? static_cast<double>(limit) : available;
  if (bound <= 0 || e.bytes <= bound) return;
  std::size_t largest = 0;
  double most = -1;
  for (std::size_t b = 0; b < spec.bodies.size() && b < plan.bodies.size(); ++b) {
    const double n = points_in_bounds(spec.bodies[b], plan.bodies[b], spec.dimension);
    if (n > most) most = n, largest = b;
  }
  const SourceRef& where = spec.bodies[largest].source;
  // KiB, MiB or GiB, the largest below the size: a small --max-memory does not read "0.0".
  const auto size = [](double bytes) {
    if (bytes < 1048576.0) return fmt::format("{:.1f} KiB", bytes / 1024.0);
    if (bytes < 1073741824.0) return fmt::format("{:.1f} MiB", bytes / 1048576.0);
    return fmt::format("{:.1f} GiB", bytes / 1073741824.0);
  };
  const std::string limit_text =
      by_option ? fmt::format("the --max-memory limit of {} ({} bytes)", size(bound), limit)
                : fmt::format("the {} available", size(bound));
  throw InputError(spec.file, where.line, where.column, where.key,
                   fmt::format("the case would need about {} (up to {:.3g} points, {:.3g} "
                               "bonds; body '{}' the largest), more than {}: "
                               "coarsen a spacing or shrink a region{}",
                               size(e.bytes), e.points, e.bonds / 2, spec.bodies[largest].name,
                               limit_text, by_option ? ", or raise --max-memory" : ""));
}

}  // namespace perifrac
