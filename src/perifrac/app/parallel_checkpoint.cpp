// The distributed state's rows for the parallel checkpoint writer (parallel_checkpoint.hpp).
#include "perifrac/app/parallel_checkpoint.hpp"

#include <type_traits>

#include "perifrac/app/rank_state.hpp"
#include "perifrac/app/state_visitor.hpp"
#include "perifrac/comm/communicator.hpp"

namespace perifrac {

namespace {

// Where this rank's rows go: the layout of the gather (rank_state.cpp) as runs of rows.
template <int D>
struct RankRows {
  std::vector<CheckpointRowRun> points;       // owned rows, and the images this rank writes
  std::vector<CheckpointRowRun> owned;        // owned rows alone (arrays of the owned points)
  std::vector<CheckpointRowRun> bonds;        // owned families at their whole offsets
  std::vector<std::int64_t> whole_offset;     // the whole store's bond offsets
  std::vector<std::int64_t> unheld_images;    // serial rows of images no rank holds (rank 0 writes their ids)

  explicit RankRows(const Simulation<D>& sim) {
    const Communicator& comm = Communicator::world();
    const std::size_t real = sim.real_points();
    const long total = sim.total_points(), whole = sim.whole_points();
    owned = share_rows(sim, real);
    points = owned;
    // A mirror image may be held by several ranks (the same bits on each): the highest of
    // them writes it.
    std::vector<double> holder(static_cast<std::size_t>(whole - total), 0.0);
    const std::size_t held = sim.points().size();
    for (std::size_t k = real; k < held; ++k)
      if (const long serial = sim.serial_index(k); serial >= total)
        holder[static_cast<std::size_t>(serial - total)] = comm.rank() + 1;
    comm.max(holder);
    for (std::size_t k = real; k < held; ++k)
      if (const long serial = sim.serial_index(k);
          serial >= total && holder[static_cast<std::size_t>(serial - total)] == comm.rank() + 1)
        points.push_back({serial, static_cast<std::int64_t>(k), 1});
    if (comm.root())
      for (std::size_t m = 0; m < holder.size(); ++m)
        if (holder[m] == 0) unheld_images.push_back(total + static_cast<long>(m));
    // Family sizes by serial row (images and ghosts: none, as in the serial store).
    const BondFamilies& families = sim.bonds();
    std::vector<std::int64_t> sizes(static_cast<std::size_t>(whole), 0);
    for (std::size_t k = 0; k < real; ++k)
      sizes[static_cast<std::size_t>(sim.serial_index(k))] = families.offset[k + 1] - families.offset[k];
    comm.sum(sizes);
    whole_offset.assign(sizes.size() + 1, 0);
    for (std::size_t i = 0; i < sizes.size(); ++i) whole_offset[i + 1] = whole_offset[i] + sizes[i];
    bonds = family_rows(sim, whole_offset);
  }
};

template <int D>
class RowsVisitor final : public StateVisitor<D> {
 public:
  RowsVisitor(const Simulation<D>& sim, CheckpointWriter& file, const RankRows<D>& rows)
      : sim_(sim), file_(file), rows_(rows) {}
  void array(const std::string& n, std::vector<double>& v) override { put(n, v); }
  void array(const std::string& n, std::vector<float>& v) override { put(n, v); }
  void array(const std::string& n, std::vector<std::int64_t>& v) override {
    if (n != "solid/points/global_id" || rows_.unheld_images.empty()) return put(n, v);
    // An image no rank holds (no bond reaches it) keeps the id the serial store gives it.
    std::vector<std::int64_t> ids = v;
    std::vector<CheckpointRowRun> runs = rows_.points;
    for (const std::int64_t serial : rows_.unheld_images) {
      runs.push_back({serial, static_cast<std::int64_t>(ids.size()), 1});
      ids.push_back(-1 - (serial - sim_.total_points()));
    }
    file_.write_rows(n, ids.data(), std::move(runs), static_cast<std::size_t>(sim_.whole_points()));
  }
  void array(const std::string& n, std::vector<std::int32_t>& v) override { put(n, v); }
  void array(const std::string& n, std::vector<std::uint8_t>& v) override { put(n, v); }
  void array(const std::string& n, std::vector<Vec<D>>& v) override { put(n, v); }
  void array(const std::string& n, std::vector<Mat<D>>& v) override { put(n, v); }
  void scalar(const std::string& n, double& value) override { file_.write_scalar(n, value); }
  void scalar(const std::string& n, std::int64_t& value) override {
    file_.write_scalar<std::int64_t>(n, n == "solid/owned" ? sim_.total_points() : value);  // the whole store's
  }

 private:
  template <typename T>
  void put(const std::string& name, std::vector<T>& values) {
    constexpr std::size_t columns = FileRows<T>::columns;
    const auto* data = FileRows<T>::data(values);
    // Arrays every rank holds alike, and arrays not yet filled (empty on every rank).
    if (is_replicated_array(name) || ((is_bond_array(name) || is_owned_array(name)) && values.empty())) {
      file_.write(name, data, values.size(), columns);
      return;
    }
    if (is_bond_array(name)) {
      if constexpr (std::is_arithmetic_v<T>)
        file_.write_rows(name, data, rows_.bonds, static_cast<std::size_t>(rows_.whole_offset.back()));
      else
        throw std::logic_error("a distributed checkpoint met the bond array " + name + " of vectors");
      return;
    }
    if (is_owned_array(name)) {
      file_.write_rows(name, data, rows_.owned, static_cast<std::size_t>(sim_.total_points()), columns);
      return;
    }
    if (!is_point_array(name)) throw std::logic_error("a distributed checkpoint met the array " + name);
    // A store's array may stop at the owned points (the held images then have no row in it).
    std::vector<CheckpointRowRun> runs;
    for (const CheckpointRowRun& run : rows_.points)
      if (static_cast<std::size_t>(run.local_row + run.rows) <= values.size()) runs.push_back(run);
    file_.write_rows(name, data, std::move(runs), static_cast<std::size_t>(sim_.whole_points()), columns);
  }
  const Simulation<D>& sim_;
  CheckpointWriter& file_;
  const RankRows<D>& rows_;
};

}  // namespace

template <int D>
void write_distributed_state(const Simulation<D>& sim, CheckpointWriter& file,
                             const std::vector<std::int64_t>& partner_ids) {
  const RankRows<D> rows(sim);
  RowsVisitor<D> visitor(sim, file, rows);
  auto& state = const_cast<Simulation<D>&>(sim);  // the visitor only reads what it is handed
  state.visit_state(visitor);
  file.write("solid/bonds/offset", rows.whole_offset);
  file.write_rows("solid/bonds/partner_id", partner_ids.data(), rows.bonds,
                  static_cast<std::size_t>(rows.whole_offset.back()));
}

template void write_distributed_state<2>(const Simulation<2>&, CheckpointWriter&, const std::vector<std::int64_t>&);
template void write_distributed_state<3>(const Simulation<3>&, CheckpointWriter&, const std::vector<std::int64_t>&);

}  // namespace perifrac
