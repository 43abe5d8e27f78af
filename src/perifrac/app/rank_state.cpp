// The distributed checkpoint's gather and scatter (rank_state.hpp).
#include "perifrac/app/rank_state.hpp"

#include <cstring>
#include <type_traits>
#include <string>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/model/field_arrays.hpp"

namespace perifrac {

// The kinds of a checkpoint's arrays (rank_state.hpp).
bool is_point_array(const std::string& name) { return name.rfind("solid/points/", 0) == 0; }
bool is_bond_array(const std::string& name) { return name.rfind("solid/bonds/", 0) == 0; }
bool is_replicated_array(const std::string& name) {
  return name.rfind("crack_flow/", 0) == 0 || name.rfind("fluid/", 0) == 0 || name.rfind("walls/", 0) == 0;
}
bool is_owned_array(const std::string& name) {
  return name.rfind("relaxation/", 0) == 0 || name == "contact/list/built_at";
}

namespace {

// Rank 0: the rows of every rank at their serial indices (a whole store of
// sim.whole_points() rows): each rank's owned rows, and the mirror images it holds (the
// same bits on every rank that holds one). `received` marks the rows some rank sent.
// With `owned_only` (an array of the owned points alone, as the relaxation's), the images
// are not sent and the whole array has sim.total_points() rows.
template <typename T, int D>
std::vector<T> gather_rows(const std::vector<T>& local, const Simulation<D>& sim,
                           std::vector<std::uint8_t>* received = nullptr, bool owned_only = false) {
  const Communicator& comm = Communicator::world();
  std::vector<std::size_t> rows;  // local rows to send
  for (std::size_t k = 0; k < local.size(); ++k)
    if (k < sim.real_points() || (!owned_only && sim.serial_index(k) >= sim.total_points())) rows.push_back(k);
  const std::size_t count = rows.size();
  std::vector<char> bytes(count * (sizeof(std::int64_t) + sizeof(T)));
  for (std::size_t m = 0; m < count; ++m) {
    const std::int64_t serial = sim.serial_index(rows[m]);
    std::memcpy(bytes.data() + m * sizeof(std::int64_t), &serial, sizeof serial);
    std::memcpy(bytes.data() + count * sizeof(std::int64_t) + m * sizeof(T),
                static_cast<const void*>(&local[rows[m]]), sizeof(T));
  }
  std::vector<T> whole;
  if (!comm.root()) {
    comm.gather(bytes);
    return whole;
  }
  // Rows no rank sends (an image no bond reaches) are zero: no family, no state that a
  // step reads (its sources remake it at the first sync).
  whole.assign(static_cast<std::size_t>(owned_only ? sim.total_points() : sim.whole_points()), zero_of<T>());
  if (received) received->assign(whole.size(), 0);
  for (const std::vector<char>& part : comm.gather(bytes)) {
    const std::size_t n = part.size() / (sizeof(std::int64_t) + sizeof(T));
    for (std::size_t m = 0; m < n; ++m) {
      std::int64_t serial = 0;
      std::memcpy(&serial, part.data() + m * sizeof(std::int64_t), sizeof serial);
      std::memcpy(static_cast<void*>(&whole[serial]), part.data() + n * sizeof(std::int64_t) + m * sizeof(T),
                  sizeof(T));
      if (received) (*received)[serial] = 1;
    }
  }
  return whole;
}

// Rank 0: each owned point's family entries (`per_bond`, in its CSR order) concatenated in
// serial order, and (optionally) the whole offsets.
template <typename T, int D>
std::vector<T> gather_families(const std::vector<T>& per_bond, const Simulation<D>& sim,
                               std::vector<std::int64_t>* whole_offset = nullptr) {
  const BondFamilies& bonds = sim.bonds();
  // Every held point's family size (ghosts and images: 0, as in the serial store's images).
  std::vector<std::int64_t> held_sizes(bonds.points());
  for (std::size_t k = 0; k < held_sizes.size(); ++k) held_sizes[k] = bonds.offset[k + 1] - bonds.offset[k];
  const std::vector<std::int64_t> whole_sizes = gather_rows(held_sizes, sim);
  std::vector<std::int64_t> sizes(held_sizes.begin(), held_sizes.begin() + static_cast<long>(sim.real_points()));
  // The family entries as rows of one point each would be ragged: send (serial, count,
  // entries) records instead.
  std::vector<char> bytes;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const std::int64_t head[2] = {sim.serial_index(k), sizes[k]};
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof head + static_cast<std::size_t>(sizes[k]) * sizeof(T));
    std::memcpy(bytes.data() + at, head, sizeof head);
    if (sizes[k] > 0)
      std::memcpy(bytes.data() + at + sizeof head, &per_bond[bonds.offset[k]], static_cast<std::size_t>(sizes[k]) * sizeof(T));
  }
  const Communicator& comm = Communicator::world();
  const std::vector<std::vector<char>> parts = comm.gather(bytes);
  std::vector<T> whole;
  if (!comm.root()) return whole;
  std::vector<std::int64_t> offset(whole_sizes.size() + 1, 0);
  for (std::size_t i = 0; i < whole_sizes.size(); ++i) offset[i + 1] = offset[i] + whole_sizes[i];
  whole.resize(static_cast<std::size_t>(offset.back()));
  for (const std::vector<char>& part : parts)
    for (std::size_t at = 0; at < part.size();) {
      std::int64_t head[2];
      std::memcpy(head, part.data() + at, sizeof head);
      at += sizeof head;
      if (head[1] > 0) std::memcpy(&whole[offset[head[0]]], part.data() + at, static_cast<std::size_t>(head[1]) * sizeof(T));
      at += static_cast<std::size_t>(head[1]) * sizeof(T);
    }
  if (whole_offset) *whole_offset = std::move(offset);
  return whole;
}

template <int D>
class GatheringVisitor final : public StateVisitor<D> {
 public:
  GatheringVisitor(const Simulation<D>& sim, StateVisitor<D>* file) : sim_(sim), file_(file) {}
  void array(const std::string& n, std::vector<double>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<float>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<std::int64_t>& v) override {
    if (n != "solid/points/global_id") return pass(n, v);
    // An image no rank holds (no bond reaches it) keeps the id the serial store gives it.
    std::vector<std::uint8_t> received;
    std::vector<std::int64_t> whole = gather_rows(v, sim_, &received);
    for (std::size_t i = 0; i < whole.size(); ++i)
      if (!received.empty() && !received[i]) whole[i] = -1 - static_cast<std::int64_t>(i - sim_.total_points());
    if (file_) file_->array(n, whole);
  }
  void array(const std::string& n, std::vector<std::int32_t>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<std::uint8_t>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<Vec<D>>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<Mat<D>>& v) override { pass(n, v); }
  void scalar(const std::string& n, double& value) override {
    if (file_) file_->scalar(n, value);
  }
  void scalar(const std::string& n, std::int64_t& value) override {
    std::int64_t stored = n == "solid/owned" ? sim_.total_points() : value;  // the whole store's
    if (file_) file_->scalar(n, stored);
  }

 private:
  template <typename T>
  void pass(const std::string& name, std::vector<T>& values) {
    if constexpr (std::is_arithmetic_v<T>) {  // the bonds hold flags and numbers only
      if (is_bond_array(name)) {
        if (values.empty()) {  // not yet filled (the in-situ stretches): the same on every rank
          if (file_) file_->array(name, values);
          return;
        }
        std::vector<T> whole = gather_families(values, sim_);
        if (file_) file_->array(name, whole);
        return;
      }
    }
    if (is_replicated_array(name)) {
      if (file_) file_->array(name, values);
      return;
    }
    if (!is_point_array(name) && !is_owned_array(name))  // Simulation refuses the others
      throw std::logic_error("a distributed checkpoint met the array " + name);
    if (is_owned_array(name) && values.empty()) {  // the same on every rank
      if (file_) file_->array(name, values);
      return;
    }
    std::vector<T> whole = gather_rows(values, sim_, nullptr, is_owned_array(name));
    if (file_) file_->array(name, whole);
  }
  const Simulation<D>& sim_;
  StateVisitor<D>* file_;
};

template <int D>
class ScatteringVisitor final : public StateVisitor<D> {
 public:
  ScatteringVisitor(const Simulation<D>& sim, const CheckpointReader& file, StateVisitor<D>& whole,
                    std::vector<std::int64_t> offset)
      : sim_(sim), file_(file), whole_(whole), whole_offset_(std::move(offset)) {}
  void array(const std::string& n, std::vector<double>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<float>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::int64_t>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::int32_t>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::uint8_t>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<Vec<D>>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<Mat<D>>& v) override { pick(n, v); }
  void scalar(const std::string& n, double& value) override { whole_.scalar(n, value); }
  void scalar(const std::string& n, std::int64_t& value) override {
    std::int64_t stored = value;
    whole_.scalar(n, stored);
    if (n == "solid/owned") {  // the whole store's count: this rank keeps its own
      if (stored != sim_.total_points()) throw std::runtime_error("the checkpoint holds another number of points");
      return;
    }
    value = stored;
  }

 private:
  // Each rank reads its own rows of the file (its share: owned points, ghosts, images; its
  // owned families' bond entries), not the whole file.
  template <typename T>
  void pick(const std::string& name, std::vector<T>& values) {
    if (is_replicated_array(name)) {
      whole_.array(name, values);
      return;
    }
    using Element = typename FileRows<T>::Element;
    constexpr std::size_t columns = FileRows<T>::columns;
    const std::size_t stored = file_.rows(name, columns);
    std::vector<CheckpointRowRun> runs;
    std::size_t local_rows = values.size();
    if (is_bond_array(name) || is_owned_array(name)) {
      if (stored == 0) {  // not yet filled when it was written
        values.clear();
        return;
      }
      const bool bonds = is_bond_array(name);
      if (stored != static_cast<std::size_t>(bonds ? whole_offset_.back() : sim_.total_points()))
        throw std::runtime_error("the checkpoint's " + name + " holds another number of rows than the case");
      runs = bonds ? family_rows(sim_, whole_offset_) : share_rows(sim_, sim_.real_points());
      local_rows = bonds ? sim_.bonds().bonds() : sim_.real_points();
    } else {
      if (stored != static_cast<std::size_t>(sim_.whole_points()))
        throw std::runtime_error(name + ": the checkpoint holds another number of points");
      runs = share_rows(sim_, values.size());  // ghosts too
    }
    std::vector<Element> flat = file_.read_rows<Element>(name, std::move(runs), local_rows, columns);
    if constexpr (std::is_same_v<Element, T>) {
      values = std::move(flat);
    } else {
      values.resize(local_rows);
      if (local_rows > 0) std::memcpy(values.front().data(), flat.data(), flat.size() * sizeof(double));
    }
  }
  const Simulation<D>& sim_;
  const CheckpointReader& file_;
  StateVisitor<D>& whole_;
  std::vector<std::int64_t> whole_offset_;
};

}  // namespace

template <int D>
std::unique_ptr<StateVisitor<D>> gathering_visitor(const Simulation<D>& sim, StateVisitor<D>* file) {
  return std::make_unique<GatheringVisitor<D>>(sim, file);
}

template <int D>
std::unique_ptr<StateVisitor<D>> scattering_visitor(const Simulation<D>& sim, const CheckpointReader& file,
                                                    StateVisitor<D>& whole, std::vector<std::int64_t> whole_offset) {
  return std::make_unique<ScatteringVisitor<D>>(sim, file, whole, std::move(whole_offset));
}

template <int D>
std::vector<CheckpointRowRun> share_rows(const Simulation<D>& sim, std::size_t rows) {
  std::vector<CheckpointRowRun> runs(rows);
  for (std::size_t k = 0; k < rows; ++k) runs[k] = {sim.serial_index(k), static_cast<std::int64_t>(k), 1};
  return runs;
}

template <int D>
std::vector<CheckpointRowRun> family_rows(const Simulation<D>& sim, const std::vector<std::int64_t>& whole_offset) {
  const BondFamilies& bonds = sim.bonds();
  std::vector<CheckpointRowRun> runs;
  for (std::size_t k = 0; k < sim.real_points(); ++k)
    if (const std::int64_t n = bonds.offset[k + 1] - bonds.offset[k]; n > 0)
      runs.push_back({whole_offset[static_cast<std::size_t>(sim.serial_index(k))], bonds.offset[k], n});
  return runs;
}

template <int D>
void gather_bonds(const Simulation<D>& sim, const std::vector<std::int64_t>& local_partner_ids,
                  std::vector<std::int64_t>& offset, std::vector<std::int64_t>& partner_ids) {
  partner_ids = gather_families(local_partner_ids, sim, &offset);
}

template std::unique_ptr<StateVisitor<2>> gathering_visitor<2>(const Simulation<2>&, StateVisitor<2>*);
template std::unique_ptr<StateVisitor<3>> gathering_visitor<3>(const Simulation<3>&, StateVisitor<3>*);
template std::unique_ptr<StateVisitor<2>> scattering_visitor<2>(const Simulation<2>&, const CheckpointReader&,
                                                                StateVisitor<2>&, std::vector<std::int64_t>);
template std::unique_ptr<StateVisitor<3>> scattering_visitor<3>(const Simulation<3>&, const CheckpointReader&,
                                                                StateVisitor<3>&, std::vector<std::int64_t>);
template std::vector<CheckpointRowRun> share_rows<2>(const Simulation<2>&, std::size_t);
template std::vector<CheckpointRowRun> share_rows<3>(const Simulation<3>&, std::size_t);
template std::vector<CheckpointRowRun> family_rows<2>(const Simulation<2>&, const std::vector<std::int64_t>&);
template std::vector<CheckpointRowRun> family_rows<3>(const Simulation<3>&, const std::vector<std::int64_t>&);
template void gather_bonds<2>(const Simulation<2>&, const std::vector<std::int64_t>&, std::vector<std::int64_t>&,
                              std::vector<std::int64_t>&);
template void gather_bonds<3>(const Simulation<3>&, const std::vector<std::int64_t>&, std::vector<std::int64_t>&,
                              std::vector<std::int64_t>&);

}  // namespace perifrac
