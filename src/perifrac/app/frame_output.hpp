#pragma once
// The frames of a run: frames/STEM_NNNNNN.vtu (the real points, the case's output.fields),
// with a fluid frames/STEM_fluid_NNNNNN.vtu as part 1 of the same timestep, the .pvd
// collection over them, and the aperture files (the state of the latest frame).
#include <string>
#include <vector>

#include "perifrac/app/aperture_output.hpp"
#include "perifrac/app/simulation.hpp"
#include "perifrac/comm/communicator.hpp"
#include "perifrac/io/vtu_writer.hpp"

namespace perifrac {

template <int D>
class FrameOutput {
 public:
  // Writes nothing: stem is the case file's stem, the .pvd goes to out_dir/STEM.pvd.
  FrameOutput(const Simulation<D>& sim, std::string out_dir, std::string stem);

  // Checks what the frames will need from the case (output.fields, the apertures' layers)
  // before anything is written; throws InputError on bad input.
  void prepare();
  // One frame of the simulation's current state.
  void write();
  long frames() const { return frames_; }
  const PvdSeries& pvd() const { return pvd_; }
  // A restart: the frames written when the checkpoint was taken (the next frame's number
  // follows them; later frames on disk are overwritten as the run reaches them again).
  void restore(long frames, std::vector<PvdSeries::Frame> listed) {
    frames_ = frames;
    if (Communicator::world().root()) pvd_.restore(std::move(listed));  // rank 0's file
  }

 private:
  FieldRegistry selected_fields() const;
  void write_fluid(long index);

  const Simulation<D>& sim_;
  std::string out_;
  std::string stem_;
  PvdSeries pvd_;
  std::vector<ApertureOutput<D>> apertures_;
  long frames_ = 0;
};

}  // namespace perifrac
