// The distributed checkpoint's gather and scatter (rank_state.hpp).
#include "perifrac/app/rank_state.hpp"

#include <cstring>
#include <string>

#include "perifrac/comm/communicator.hpp"

namespace perifrac {

namespace {

// Rank 0: the rows `local[0, owned)` of every rank, at their serial indices (a whole store
// of `total` rows). Each rank sends its serial indices, then its rows' bytes.
template <typename T, int D>
std::vector<T> gather_rows(const std::vector<T>& local, const Simulation<D>& sim) {
  const Communicator& comm = Communicator::world();
  const std::size_t owned = sim.real_points();
  std::vector<char> bytes(owned * (sizeof(std::int64_t) + sizeof(T)));
  for (std::size_t k = 0; k < owned; ++k) {
    const std::int64_t serial = sim.serial_index(k);
    std::memcpy(bytes.data() + k * sizeof(std::int64_t), &serial, sizeof serial);
    std::memcpy(bytes.data() + owned * sizeof(std::int64_t) + k * sizeof(T),
                static_cast<const void*>(&local[k]), sizeof(T));
  }
  std::vector<T> whole;
  if (!comm.root()) {
    comm.gather(bytes);
    return whole;
  }
  whole.assign(static_cast<std::size_t>(sim.total_points()), local.empty() ? T{} : local.front());
  for (const std::vector<char>& part : comm.gather(bytes)) {
    const std::size_t rows = part.size() / (sizeof(std::int64_t) + sizeof(T));
    for (std::size_t k = 0; k < rows; ++k) {
      std::int64_t serial = 0;
      std::memcpy(&serial, part.data() + k * sizeof(std::int64_t), sizeof serial);
      std::memcpy(static_cast<void*>(&whole[serial]), part.data() + rows * sizeof(std::int64_t) + k * sizeof(T),
                  sizeof(T));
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
  std::vector<std::int64_t> sizes(sim.real_points());
  for (std::size_t k = 0; k < sizes.size(); ++k) sizes[k] = bonds.offset[k + 1] - bonds.offset[k];
  const std::vector<std::int64_t> whole_sizes = gather_rows(sizes, sim);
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

bool is_point_array(const std::string& name) { return name.rfind("solid/points/", 0) == 0; }

template <int D>
class GatheringVisitor final : public StateVisitor<D> {
 public:
  GatheringVisitor(const Simulation<D>& sim, StateVisitor<D>* file) : sim_(sim), file_(file) {}
  void array(const std::string& n, std::vector<double>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<float>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<std::int64_t>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<std::int32_t>& v) override { pass(n, v); }
  void array(const std::string& n, std::vector<std::uint8_t>& v) override {
    if (n == "solid/bonds/intact") {
      std::vector<std::uint8_t> whole = gather_families(v, sim_);
      if (file_) file_->array(n, whole);
      return;
    }
    pass(n, v);
  }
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
    if (!is_point_array(name))  // the distributed run holds no other arrays (Simulation refuses them)
      throw std::logic_error("a distributed checkpoint met the array " + name);
    std::vector<T> whole = gather_rows(values, sim_);
    if (file_) file_->array(name, whole);
  }
  const Simulation<D>& sim_;
  StateVisitor<D>* file_;
};

template <int D>
class ScatteringVisitor final : public StateVisitor<D> {
 public:
  ScatteringVisitor(const Simulation<D>& sim, StateVisitor<D>& file, std::vector<std::int64_t> offset)
      : sim_(sim), file_(file), whole_offset_(std::move(offset)) {}
  void array(const std::string& n, std::vector<double>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<float>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::int64_t>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::int32_t>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<std::uint8_t>& v) override {
    if (n != "solid/bonds/intact") return pick(n, v);
    std::vector<std::uint8_t> whole;
    file_.array(n, whole);
    const BondFamilies& bonds = sim_.bonds();
    if (whole.size() != static_cast<std::size_t>(whole_offset_.back()))
      throw std::runtime_error("the checkpoint's bond flags and offsets differ in number");
    for (std::size_t k = 0; k < sim_.real_points(); ++k) {
      const std::int64_t from = whole_offset_[sim_.serial_index(k)];
      for (std::int64_t b = bonds.offset[k]; b < bonds.offset[k + 1]; ++b)
        v[b] = whole[from + (b - bonds.offset[k])];
    }
  }
  void array(const std::string& n, std::vector<Vec<D>>& v) override { pick(n, v); }
  void array(const std::string& n, std::vector<Mat<D>>& v) override { pick(n, v); }
  void scalar(const std::string& n, double& value) override { file_.scalar(n, value); }
  void scalar(const std::string& n, std::int64_t& value) override {
    std::int64_t stored = value;
    file_.scalar(n, stored);
    if (n == "solid/owned") {  // the whole store's count: this rank keeps its own
      if (stored != sim_.total_points()) throw std::runtime_error("the checkpoint holds another number of points");
      return;
    }
    value = stored;
  }

 private:
  template <typename T>
  void pick(const std::string& name, std::vector<T>& values) {
    std::vector<T> whole;
    file_.array(name, whole);
    if (whole.size() != static_cast<std::size_t>(sim_.total_points()))
      throw std::runtime_error(name + ": the checkpoint holds another number of points");
    for (std::size_t k = 0; k < values.size(); ++k) values[k] = whole[sim_.serial_index(k)];  // ghosts too
  }
  const Simulation<D>& sim_;
  StateVisitor<D>& file_;
  std::vector<std::int64_t> whole_offset_;
};

}  // namespace

template <int D>
std::unique_ptr<StateVisitor<D>> gathering_visitor(const Simulation<D>& sim, StateVisitor<D>* file) {
  return std::make_unique<GatheringVisitor<D>>(sim, file);
}

template <int D>
std::unique_ptr<StateVisitor<D>> scattering_visitor(const Simulation<D>& sim, StateVisitor<D>& file,
                                                    std::vector<std::int64_t> whole_offset) {
  return std::make_unique<ScatteringVisitor<D>>(sim, file, std::move(whole_offset));
}

template <int D>
void gather_bonds(const Simulation<D>& sim, std::vector<std::int64_t>& offset,
                  std::vector<std::int64_t>& partner_ids) {
  const BondFamilies& bonds = sim.bonds();
  std::vector<std::int64_t> ids(bonds.partner.size());
  for (std::size_t b = 0; b < ids.size(); ++b) ids[b] = sim.points().global_id[bonds.partner[b]];
  partner_ids = gather_families(ids, sim, &offset);
}

template std::unique_ptr<StateVisitor<2>> gathering_visitor<2>(const Simulation<2>&, StateVisitor<2>*);
template std::unique_ptr<StateVisitor<3>> gathering_visitor<3>(const Simulation<3>&, StateVisitor<3>*);
template std::unique_ptr<StateVisitor<2>> scattering_visitor<2>(const Simulation<2>&, StateVisitor<2>&,
                                                                std::vector<std::int64_t>);
template std::unique_ptr<StateVisitor<3>> scattering_visitor<3>(const Simulation<3>&, StateVisitor<3>&,
                                                                std::vector<std::int64_t>);
template void gather_bonds<2>(const Simulation<2>&, std::vector<std::int64_t>&, std::vector<std::int64_t>&);
template void gather_bonds<3>(const Simulation<3>&, std::vector<std::int64_t>&, std::vector<std::int64_t>&);

}  // namespace perifrac
