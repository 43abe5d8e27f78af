#include "perifrac/solid/body_points.hpp"

#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>

#include "perifrac/core/error.hpp"
#include "perifrac/geometry/lattice.hpp"

namespace perifrac {

void jitter_points(std::vector<Vec3>& points, int dimension, double spacing, double amplitude,
                   long seed, std::size_t body) {
  const auto s = static_cast<std::uint64_t>(seed);
  std::seed_seq sequence{static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(s >> 32),
                         static_cast<std::uint32_t>(body)};
  std::mt19937_64 engine(sequence);
  // The top 53 bits as a double in [0, 1): std::uniform_real_distribution's algorithm is
  // the library's own, this is the same with every standard library.
  auto uniform = [&engine] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  const double reach = amplitude * spacing;
  for (Vec3& x : points)
    for (int d = 0; d < dimension; ++d) x[d] += reach * (2.0 * uniform() - 1.0);
}

BodyPoints make_body_points(const CaseSpec& spec, std::size_t b, const BodyLattice& lattice) {
  const BodySpec& body = spec.bodies[b];
  BodyPoints out;
  if (body.points) {  // the file's points, each with its volume and material
    const PointFile& file = *body.points;
    out.position = file.position;
    out.volume = file.volume;
    out.law.assign(file.position.size(), lattice.law);
    for (std::size_t i = 0; i < file.material.size(); ++i)
      if (file.material[i] >= 0)
        out.law[i] = lattice.point_laws.at(file.material_names[static_cast<std::size_t>(file.material[i])]);
    return out;
  }
  LatticeSpec fill;
  fill.dimension = spec.dimension;
  fill.spacing = lattice.spacing;
  fill.angle_rad = lattice.angle_deg * std::numbers::pi / 180.0;
  fill.origin = lattice.origin;
  const std::string key = body.source.key + ".region";
  try {
    out.position = fill_region(*body.region, fill);
  } catch (const std::invalid_argument& e) {
    throw InputError(spec.file, body.source.line, body.source.column, key, e.what());
  }
  if (out.position.empty())
    throw InputError(spec.file, body.source.line, body.source.column, key,
                     "body '" + body.name + "' holds no lattice point (region smaller than the spacing?)");
  if (body.jitter_amplitude > 0)
    jitter_points(out.position, spec.dimension, lattice.spacing, body.jitter_amplitude,
                  body.jitter_seed, b);
  out.volume.assign(out.position.size(), lattice.cell_volume);  // jitter keeps the volumes
  out.law.assign(out.position.size(), lattice.law);
  return out;
}

}  // namespace perifrac
