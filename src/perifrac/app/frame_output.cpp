// The frames of a run (frame_output.hpp): solid and fluid .vtu, the .pvd, apertures.
#include "perifrac/app/frame_output.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <utility>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/pvtu_writer.hpp"
#include "perifrac/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace perifrac {

template <int D>
FrameOutput<D>::FrameOutput(const Simulation<D>& sim, std::string out_dir, std::string stem)
    : sim_(sim), out_(std::move(out_dir)), stem_(std::move(stem)),
      pvd_((fs::path(out_) / (stem_ + ".pvd")).string()) {}

template <int D>
void FrameOutput<D>::prepare() {
  (void)selected_fields();  // an unknown field name is bad input: fail before writing anything
  std::vector<long> serial_of;  // a distributed run's whole-store indices of the owned points
  if (Communicator::world().distributed())
    for (std::size_t i = 0; i < sim_.real_points(); ++i) serial_of.push_back(sim_.serial_index(i));
  for (const ApertureSpec& aperture : sim_.spec().apertures)  // bad input too: before writing
    apertures_.emplace_back(sim_.spec(), aperture, sim_.points(), serial_of);
}

template <int D>
FieldRegistry FrameOutput<D>::selected_fields() const {
  FieldRegistry all = sim_.output_fields();
  const std::vector<std::string>& wanted = sim_.spec().output.fields;
  if (wanted.empty()) return all;
  FieldRegistry chosen;
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const std::string& name = wanted[k];
    bool found = false;
    for (const OutputField& field : all.fields)
      if (field.name == name) {
        chosen.add(field);
        found = true;
      }
    if (!found) {
      std::string known;
      for (const OutputField& field : all.fields) known += (known.empty() ? "" : ", ") + field.name;
      // The entry's place in the case file (none for a spec built in code, or from --set).
      const std::vector<SourceRef>& sources = sim_.spec().output.field_sources;
      const SourceRef where = k < sources.size() ? sources[k] : SourceRef{0, 0, "output.fields"};
      throw InputError(where.line > 0 || k >= sources.size() ? sim_.spec().file : "--set", where.line,
                       where.column, where.key,
                       "unknown output field '" + name + "' (fields: " + known + ")");
    }
  }
  return chosen;
}

template <int D>
void FrameOutput<D>::write() {
  const auto& points = sim_.points();
  // Mirror images are not written: the frame shows the real body.
  const std::size_t count = sim_.real_points();
  std::vector<double> xyz(count * 3, 0.0);
  for (std::size_t i = 0; i < count; ++i)
    for (int d = 0; d < D; ++d) xyz[3 * i + d] = points.position[i][d];
  const long index = frames_;
  const Communicator& comm = Communicator::world();
  if (comm.distributed()) {  // each rank its piece, rank 0 the .pvtu that joins them
    const std::string stem = fmt::format("{}_{:06d}", stem_, index);
    const FieldRegistry fields = selected_fields();
    write_vtu((fs::path(out_) / "frames" / fmt::format("{}_{}.vtu", stem, comm.rank())).string(),
              static_cast<long>(count), xyz, fields);
    comm.barrier();  // every piece on disk before the .pvtu names it
    ++frames_;
    if (comm.root()) {
      std::vector<std::string> pieces;
      for (int r = 0; r < comm.size(); ++r) pieces.push_back(fmt::format("{}_{}.vtu", stem, r));
      const std::string name = "frames/" + stem + ".pvtu";
      write_pvtu((fs::path(out_) / name).string(), pieces, fields);
      pvd_.add(sim_.time(), name, 0);
      write_fluid(index);  // every rank holds the whole fluid: rank 0 writes it
    }
    for (const auto& aperture : apertures_) {  // gathered to rank 0, which writes it
      const std::string text = aperture.csv(points, sim_.step_index(), sim_.time());
      if (comm.root())
        write_file_atomically((fs::path(out_) / ("aperture_" + aperture.name() + ".csv")).string(), text);
    }
    return;
  }
  const std::string name = fmt::format("frames/{}_{:06d}.vtu", stem_, index);
  write_vtu((fs::path(out_) / name).string(), static_cast<long>(count), xyz,
            selected_fields());
  ++frames_;  // only once on disk: summary.json's frame count after a failed write
  pvd_.add(sim_.time(), name, 0);
  write_fluid(index);
  for (const auto& aperture : apertures_)  // the state of the latest frame
    write_file_atomically((fs::path(out_) / ("aperture_" + aperture.name() + ".csv")).string(),
                          aperture.csv(points, sim_.step_index(), sim_.time()));
}

// Fluid points: a second file, part 1 of the timestep.
template <int D>
void FrameOutput<D>::write_fluid(long index) {
  const auto* fluid = sim_.fluid();
  if (!fluid) return;
  const auto& fp = fluid->points();
  std::vector<double> fxyz(fp.size() * 3, 0.0);
  for (std::size_t i = 0; i < fp.size(); ++i)
    for (int d = 0; d < D; ++d) fxyz[3 * i + d] = fp.position[i][d];
  const std::string fname = fmt::format("frames/{}_fluid_{:06d}.vtu", stem_, index);
  write_vtu((fs::path(out_) / fname).string(), static_cast<long>(fp.size()), fxyz, fluid->output_fields());
  pvd_.add(sim_.time(), fname, 1);
}

template class FrameOutput<2>;
template class FrameOutput<3>;

}  // namespace perifrac
