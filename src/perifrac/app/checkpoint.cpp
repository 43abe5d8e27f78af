// Checkpoints of a run (checkpoint.hpp): the Simulation's state through StateVisitor, the
// checks that a stored state fits the case it is restored into, and the output's state.
#include "perifrac/app/checkpoint.hpp"

#include <optional>

#include "perifrac/app/parallel_checkpoint.hpp"
#include "perifrac/app/rank_state.hpp"
#include "perifrac/comm/communicator.hpp"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <sstream>

#include "perifrac/app/state_hash.hpp"
#include "perifrac/core/error.hpp"

namespace fs = std::filesystem;

namespace perifrac {

namespace {

template <int D>
class WriteVisitor final : public StateVisitor<D> {
 public:
  explicit WriteVisitor(CheckpointWriter& file) : file_(file) {}
  void array(const std::string& name, std::vector<double>& v) override { file_.write(name, v); }
  void array(const std::string& name, std::vector<float>& v) override { file_.write(name, v); }
  void array(const std::string& name, std::vector<std::int64_t>& v) override { file_.write(name, v); }
  void array(const std::string& name, std::vector<std::int32_t>& v) override { file_.write(name, v); }
  void array(const std::string& name, std::vector<std::uint8_t>& v) override { file_.write(name, v); }
  // Vectors and matrices as rows of D (D x D, column-major) doubles.
  void array(const std::string& name, std::vector<Vec<D>>& v) override {
    static_assert(sizeof(Vec<D>) == D * sizeof(double));
    file_.write(name, v.empty() ? nullptr : v.front().data(), v.size(), D);
  }
  void array(const std::string& name, std::vector<Mat<D>>& v) override {
    static_assert(sizeof(Mat<D>) == D * D * sizeof(double));
    file_.write(name, v.empty() ? nullptr : v.front().data(), v.size(), D * D);
  }
  void scalar(const std::string& name, double& value) override { file_.write_scalar(name, value); }
  void scalar(const std::string& name, std::int64_t& value) override { file_.write_scalar(name, value); }

 private:
  CheckpointWriter& file_;
};

template <int D>
class ReadVisitor final : public StateVisitor<D> {
 public:
  explicit ReadVisitor(const CheckpointReader& file) : file_(file) {}
  void array(const std::string& name, std::vector<double>& v) override { v = file_.read<double>(name); }
  void array(const std::string& name, std::vector<float>& v) override { v = file_.read<float>(name); }
  void array(const std::string& name, std::vector<std::int64_t>& v) override {
    v = file_.read<std::int64_t>(name);
  }
  void array(const std::string& name, std::vector<std::int32_t>& v) override {
    v = file_.read<std::int32_t>(name);
  }
  void array(const std::string& name, std::vector<std::uint8_t>& v) override {
    v = file_.read<std::uint8_t>(name);
  }
  void array(const std::string& name, std::vector<Vec<D>>& v) override { read_rows(name, v, D); }
  void array(const std::string& name, std::vector<Mat<D>>& v) override { read_rows(name, v, D * D); }
  void scalar(const std::string& name, double& value) override { value = file_.read_scalar<double>(name); }
  void scalar(const std::string& name, std::int64_t& value) override {
    value = file_.read_scalar<std::int64_t>(name);
  }

 private:
  template <typename Row>
  void read_rows(const std::string& name, std::vector<Row>& v, std::size_t columns) {
    const std::vector<double> flat = file_.read<double>(name, columns);
    v.resize(flat.size() / columns, Row::Zero());
    if (!flat.empty()) std::memcpy(v.front().data(), flat.data(), flat.size() * sizeof(double));
  }
  const CheckpointReader& file_;
};

// The bonds' partners by global id, in the CSR order of the families.
template <int D>
std::vector<std::int64_t> partner_ids(const Simulation<D>& sim) {
  const BondFamilies& bonds = sim.bonds();
  std::vector<std::int64_t> ids(bonds.partner.size());
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = sim.points().global_id[bonds.partner[k]];
  return ids;
}

// Every array of a store as long as its global_id (a damaged or foreign file could hold
// arrays of other lengths, which the steps would read past).
template <typename Store>
void check_lengths(const CheckpointReader& file, const Store& store, const std::string& prefix) {
  const std::size_t n = store.global_id.size();
  store.for_each_field([&](const char* name, const auto& values) {
    if (values.size() != n)
      file.fail(prefix + name, fmt::format("holds {} rows for {} points", values.size(), n));
  });
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_output_state(CheckpointWriter& file, const OutputState& output) {
  file.write_text("output/stem", output.stem);
  file.write_text("output/series_columns", join_lines(output.series_columns));
  std::vector<double> rows;
  for (const auto& row : output.series_rows) rows.insert(rows.end(), row.begin(), row.end());
  file.write("output/series_rows", rows.data(), output.series_rows.size(),
             std::max<std::size_t>(1, output.series_columns.size()));
  file.write_scalar<std::int64_t>("output/frames", output.frames);
  std::vector<double> times;
  std::vector<std::int32_t> parts;
  std::vector<std::string> files;
  for (const PvdSeries::Frame& frame : output.pvd) {
    times.push_back(frame.time);
    parts.push_back(frame.part);
    files.push_back(frame.file);
  }
  file.write("output/pvd_time", times);
  file.write("output/pvd_part", parts);
  file.write_text("output/pvd_file", join_lines(files));
  file.write_scalar<std::int64_t>("output/last_row", output.last_row);
  file.write_scalar<std::int64_t>("output/last_frame", output.last_frame);
  file.write_scalar("output/initial_force_norm", output.initial_force_norm);
}

void read_output_state(const CheckpointReader& file, OutputState& output) {
  output.stem = file.read_text("output/stem");
  output.series_columns = split_lines(file.read_text("output/series_columns"));
  const std::size_t columns = std::max<std::size_t>(1, output.series_columns.size());
  const std::vector<double> rows = file.read<double>("output/series_rows", columns);
  output.series_rows.clear();
  for (std::size_t r = 0; r + columns <= rows.size(); r += columns)
    output.series_rows.emplace_back(rows.begin() + static_cast<long>(r),
                                    rows.begin() + static_cast<long>(r + columns));
  output.frames = file.read_scalar<std::int64_t>("output/frames");
  const std::vector<double> times = file.read<double>("output/pvd_time");
  const std::vector<std::int32_t> parts = file.read<std::int32_t>("output/pvd_part");
  const std::vector<std::string> files = split_lines(file.read_text("output/pvd_file"));
  if (parts.size() != times.size() || files.size() != times.size())
    file.fail("output/pvd_file", "the .pvd's times, parts and files differ in number");
  output.pvd.clear();
  for (std::size_t k = 0; k < times.size(); ++k) output.pvd.push_back({times[k], files[k], parts[k]});
  output.last_row = file.read_scalar<std::int64_t>("output/last_row");
  output.last_frame = file.read_scalar<std::int64_t>("output/last_frame");
  output.initial_force_norm = file.read_scalar<double>("output/initial_force_norm");
}

}  // namespace

std::string checkpoint_path(const std::string& dir) { return (fs::path(dir) / "checkpoint.h5").string(); }

std::string text_hash(const std::string& text) {
  Fnv1a64 hash;
  hash.add_bytes(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  return fmt::format("{:016x}", hash.value());
}

template <int D>
std::uintmax_t write_checkpoint(const Simulation<D>& sim, const std::string& case_text,
                                const OutputState& output, const std::string& path) {
  const std::string hash = state_hash(sim);
  const auto write_header = [&](CheckpointWriter& file) {
    file.write_text("format/name", kCheckpointFormatName);
    file.write_scalar<std::int64_t>("format/version", kCheckpointFormatVersion);
    file.write_scalar<std::int64_t>("format/dimension", D);
    file.write_text("format/perifrac_version", PERIFRAC_VERSION);
    file.write_text("case/resolved_yaml", case_text);
    file.write_text("case/hash", text_hash(case_text));
    file.write_text("state_hash", hash);
  };
  // A distributed run writes the file a serial run would: with parallel HDF5 every rank
  // writes its own rows (app/parallel_checkpoint.hpp); without it rank 0 writes what every
  // rank gathers to it (app/rank_state.hpp), in the same order of collectives on each rank.
  if (sim.distributed() && CheckpointWriter::parallel_io()) {
    CheckpointWriter file(path, Communicator::world());
    write_header(file);
    write_distributed_state(sim, file, partner_ids(sim));
    write_output_state(file, output);
    return file.commit();
  }
  const bool root = Communicator::world().root();
  std::vector<std::int64_t> offset, partners = partner_ids(sim);
  if (sim.distributed())
    gather_bonds(sim, std::vector<std::int64_t>(partners), offset, partners);
  else
    offset = sim.bonds().offset;
  std::optional<CheckpointWriter> file;
  if (root) {
    file.emplace(path);
    write_header(*file);
  }
  // The visitor only reads the state it is handed when writing.
  std::optional<WriteVisitor<D>> writer;
  if (root) writer.emplace(*file);
  auto& state = const_cast<Simulation<D>&>(sim);
  if (sim.distributed())
    state.visit_state(*gathering_visitor<D>(sim, root ? &*writer : nullptr));
  else
    state.visit_state(*writer);
  if (!root) return 0;
  file->write("solid/bonds/offset", offset);
  file->write("solid/bonds/partner_id", partners);
  write_output_state(*file, output);
  return file->commit();
}

CheckpointHeader read_checkpoint_header(const CheckpointReader& file) {
  if (!file.has("format/name") || file.read_text("format/name") != kCheckpointFormatName)
    throw InputError(file.path(), 0, 0, "", "not a perifrac checkpoint (an HDF5 file of something else)");
  const std::int64_t version = file.read_scalar<std::int64_t>("format/version");
  if (version != kCheckpointFormatVersion)
    throw InputError(file.path(), 0, 0, "",
                     fmt::format("checkpoint format version {}, this perifrac reads version {}",
                                 version, kCheckpointFormatVersion));
  CheckpointHeader header;
  header.dimension = static_cast<int>(file.read_scalar<std::int64_t>("format/dimension"));
  header.step = file.read_scalar<std::int64_t>("clock/step");
  header.time = file.read_scalar<double>("clock/time");
  header.case_text = file.read_text("case/resolved_yaml");
  header.stem = file.read_text("output/stem");
  if (text_hash(header.case_text) != file.read_text("case/hash"))
    throw InputError(file.path(), 0, 0, "", "the checkpoint's case text does not match its hash (damaged file)");
  if (header.dimension != 2 && header.dimension != 3)
    file.fail("format/dimension", fmt::format("dimension {} is neither 2 nor 3", header.dimension));
  return header;
}

namespace {

// A distributed run's share of a (whole-store) checkpoint: its points' ids and bond
// partners must be those stored at their serial indices; then its rows are read (each rank
// its own, rank_state.hpp).
template <int D>
void restore_share(Simulation<D>& sim, const CheckpointReader& file) {
  const std::vector<std::int64_t> offset = file.read<std::int64_t>("solid/bonds/offset");
  const PointStore<D>& points = sim.points();
  const BondFamilies& bonds = sim.bonds();
  const auto another_case = [&file] {
    file.fail("solid/points/global_id", "the points differ from those this case builds (another case)");
  };
  if (file.rows("solid/points/global_id") != static_cast<std::size_t>(sim.whole_points()) ||
      offset.size() != static_cast<std::size_t>(sim.whole_points()) + 1 ||
      static_cast<std::size_t>(offset.back()) != file.rows("solid/bonds/partner_id"))
    another_case();
  const std::vector<std::int64_t> stored_ids =
      file.read_rows<std::int64_t>("solid/points/global_id", share_rows(sim, points.size()), points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (stored_ids[k] != points.global_id[k]) another_case();
    if (k >= points.owned) continue;
    const long serial = sim.serial_index(k);
    if (offset[serial + 1] - offset[serial] != bonds.offset[k + 1] - bonds.offset[k])
      file.fail("solid/bonds/partner_id", "the bonds differ from those this case builds");
  }
  const std::vector<std::int64_t> partners =
      file.read_rows<std::int64_t>("solid/bonds/partner_id", family_rows(sim, offset), bonds.bonds());
  for (std::size_t b = 0; b < bonds.bonds(); ++b)
    if (partners[b] != points.global_id[bonds.partner[b]])
      file.fail("solid/bonds/partner_id", "the bonds differ from those this case builds");
  ReadVisitor<D> whole(file);
  sim.visit_state(*scattering_visitor<D>(sim, file, whole, offset));
}

}  // namespace

template <int D>
void restore_checkpoint(Simulation<D>& sim, const CheckpointReader& file, OutputState& output) {
  if (sim.distributed()) {
    restore_share(sim, file);
    sim.restored();
    const std::string stored_hash = file.read_text("state_hash");
    const std::string restored_hash = state_hash(static_cast<const Simulation<D>&>(sim));
    if (restored_hash != stored_hash)
      throw InputError(file.path(), 0, 0, "",
                       fmt::format("the restored state hashes to {}, the checkpoint says {}", restored_hash,
                                   stored_hash));
    read_output_state(file, output);
    return;
  }
  const std::vector<std::int64_t> ids = sim.points().global_id;
  const std::size_t owned = sim.points().owned;
  const std::vector<std::int64_t> offset = sim.bonds().offset;
  const std::vector<std::int64_t> partners = partner_ids(sim);
  const std::size_t fluid_points = sim.fluid() ? sim.fluid()->points().size() : 0;
  const std::vector<std::int64_t> stored_offset = file.read<std::int64_t>("solid/bonds/offset");
  const std::vector<std::int64_t> stored_partners = file.read<std::int64_t>("solid/bonds/partner_id");
  if (stored_offset != offset || stored_partners != partners)
    file.fail("solid/bonds/partner_id", "the bonds differ from those this case builds (another "
                                        "case, or a perifrac that builds its bonds otherwise)");

  ReadVisitor<D> reader(file);
  sim.visit_state(reader);

  // The points must be the case's, in the same order: the lists restored above (fluid
  // families, wall families) hold indices into that order.
  const PointStore<D>& points = sim.points();
  check_lengths(file, points, "solid/points/");
  if (points.global_id != ids || points.owned != owned)
    file.fail("solid/points/global_id", "the points differ from those this case builds (another case, "
                                        "or a run at another rank count)");
  if (sim.bonds().intact.size() != sim.bonds().partner.size())
    file.fail("solid/bonds/intact", "holds another number of bonds than the case has");
  if (!sim.bonds().peak_stretch.empty() && sim.bonds().peak_stretch.size() != sim.bonds().partner.size())
    file.fail("solid/bonds/peak_stretch", "holds another number of bonds than the case has");
  if (const FluidSystem<D>* fluid = sim.fluid()) {
    const FluidPoints<D>& fp = fluid->points();
    check_lengths(file, fp, "fluid/points/");
    if (fp.size() < fluid_points || fluid->fields().size() != fp.size())
      file.fail("fluid/points/global_id", "the fluid differs from the case's");
  }
  sim.restored();

  const std::string stored_hash = file.read_text("state_hash");
  const std::string restored_hash = state_hash(static_cast<const Simulation<D>&>(sim));
  if (restored_hash != stored_hash)
    throw InputError(file.path(), 0, 0, "",
                     fmt::format("the restored state hashes to {}, the checkpoint says {}: the file is "
                                 "damaged, or this perifrac builds the case otherwise",
                                 restored_hash, stored_hash));
  read_output_state(file, output);
}

template std::uintmax_t write_checkpoint<2>(const Simulation<2>&, const std::string&, const OutputState&,
                                            const std::string&);
template std::uintmax_t write_checkpoint<3>(const Simulation<3>&, const std::string&, const OutputState&,
                                            const std::string&);
template void restore_checkpoint<2>(Simulation<2>&, const CheckpointReader&, OutputState&);
template void restore_checkpoint<3>(Simulation<3>&, const CheckpointReader&, OutputState&);

}  // namespace perifrac
