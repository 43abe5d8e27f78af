// Communicator (communicator.hpp): MPI_COMM_WORLD, or one rank.
#include "perifrac/comm/communicator.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <numeric>

#ifdef PERIFRAC_MPI
#include <mpi.h>
#endif

namespace perifrac {

Communicator& Communicator::world() {
  static Communicator communicator;
  return communicator;
}

namespace {

// Open MPI's and the PMI launchers' environment: a process they started.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

#ifdef PERIFRAC_MPI

namespace {

// One MPI_Allreduce over MPI_COMM_WORLD: of a scalar, or of an array in place.
template <typename T>
T all_reduce(T value, MPI_Datatype type, MPI_Op op) {
  T result{};
  MPI_Allreduce(&value, &result, 1, type, op, MPI_COMM_WORLD);
  return result;
}

template <typename T>
void all_reduce_in_place(std::vector<T>& values, MPI_Datatype type, MPI_Op op) {
  if (!values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), type, op, MPI_COMM_WORLD);
}

}  // namespace

void Communicator::start(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  Communicator& c = world();
  int provided = 0;
  // OpenMP threads inside a rank; only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  c.started_ = true;
}

void Communicator::finish() {
  if (world().started_) MPI_Finalize();
  world().started_ = false;
}

void Communicator::abort(int exit_code) const {
  if (started_) MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);
}

void Communicator::barrier() const {
  if (started_) MPI_Barrier(MPI_COMM_WORLD);
}

void Communicator::sum(std::vector<std::int64_t>& values) const {
  if (started_) all_reduce_in_place(values, MPI_INT64_T, MPI_SUM);
}

void Communicator::max(std::vector<double>& values) const {
  if (started_) all_reduce_in_place(values, MPI_DOUBLE, MPI_MAX);
}

void Communicator::sum(std::vector<double>& values) const {
  if (started_) all_reduce_in_place(values, MPI_DOUBLE, MPI_SUM);
}

void Communicator::sum(ExactSum& total) const {
  if (!started_) return;
  total.normalise();  // digits below 2^32: the sum over the ranks cannot overflow
  std::vector<std::int64_t> values(total.limbs().begin(), total.limbs().end());
  values.push_back(total.not_finite());
  sum(values);
  for (int k = 0; k < ExactSum::kLimbs; ++k) total.limbs()[k] = values[k];
  total.not_finite() = values.back();
  total.normalise();
}

long Communicator::sum(long value) const { return started_ ? all_reduce(value, MPI_LONG, MPI_SUM) : value; }
double Communicator::max(double value) const { return started_ ? all_reduce(value, MPI_DOUBLE, MPI_MAX) : value; }
double Communicator::min(double value) const { return started_ ? all_reduce(value, MPI_DOUBLE, MPI_MIN) : value; }
int Communicator::min(int value) const { return started_ ? all_reduce(value, MPI_INT, MPI_MIN) : value; }

std::string Communicator::broadcast(const std::string& text, int from) const {
  if (!started_) return text;
  long length = rank_ == from ? static_cast<long>(text.size()) : 0;
  MPI_Bcast(&length, 1, MPI_LONG, from, MPI_COMM_WORLD);
  std::string result = rank_ == from ? text : std::string(static_cast<std::size_t>(length), '\0');
  if (length > 0) MPI_Bcast(result.data(), static_cast<int>(length), MPI_CHAR, from, MPI_COMM_WORLD);
  return result;
}

std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& mine) const {
  if (!started_) return {mine};
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets;
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> all;
  if (rank_ == 0) {
    offsets.assign(size_, 0);
    std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
    all.resize(static_cast<std::size_t>(offsets.back() + counts.back()));
  }
  MPI_Gatherv(mine.data(), count, MPI_CHAR, all.data(), counts.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  std::vector<std::vector<char>> result;
  for (int r = 0; r < (rank_ == 0 ? size_ : 0); ++r)
    result.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
  return result;
}

std::vector<std::int64_t> Communicator::all_gather(const std::vector<std::int64_t>& mine) const {
  if (!started_) return mine;
  const int count = static_cast<int>(mine.size());
  std::vector<int> counts(size_), offsets(size_, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  std::vector<std::int64_t> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_INT64_T, all.data(), counts.data(), offsets.data(),
                 MPI_INT64_T, MPI_COMM_WORLD);
  return all;
}

void Communicator::all_gather_rows(void* data, std::size_t row_bytes,
                                   const std::vector<std::int64_t>& first_row) const {
  if (!started_) return;
  std::vector<int> counts(size_), offsets(size_);
  for (int r = 0; r < size_; ++r) {
    const std::int64_t bytes = (first_row[r + 1] - first_row[r]) * static_cast<std::int64_t>(row_bytes);
    const std::int64_t offset = first_row[r] * static_cast<std::int64_t>(row_bytes);
    if (offset + bytes > std::numeric_limits<int>::max())
      throw std::length_error("all_gather_rows: more than 2 GiB in one array");
    counts[r] = static_cast<int>(bytes);
    offsets[r] = static_cast<int>(offset);
  }
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data, counts.data(), offsets.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
}

void Communicator::exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& sends,
                            std::vector<std::vector<char>>& receives) const {
  if (!started_ || ranks.empty()) return;
  std::vector<MPI_Request> requests(2 * ranks.size());
  for (std::size_t k = 0; k < ranks.size(); ++k)
    MPI_Irecv(receives[k].data(), static_cast<int>(receives[k].size()), MPI_BYTE, ranks[k], 0,
              MPI_COMM_WORLD, &requests[k]);
  for (std::size_t k = 0; k < ranks.size(); ++k)
    MPI_Isend(sends[k].data(), static_cast<int>(sends[k].size()), MPI_BYTE, ranks[k], 0, MPI_COMM_WORLD,
              &requests[ranks.size() + k]);
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

namespace {
constexpr int kWordTag = 7;
}

void Communicator::send_word(std::uint64_t value, int to) const {
  MPI_Send(&value, 1, MPI_UINT64_T, to, kWordTag, MPI_COMM_WORLD);
}

std::uint64_t Communicator::receive_word(int from) const {
  std::uint64_t value = 0;
  MPI_Recv(&value, 1, MPI_UINT64_T, from, kWordTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return value;
}

void* Communicator::native() const {
  static MPI_Comm world_comm = MPI_COMM_WORLD;
  return started_ ? &world_comm : nullptr;
}

#else  // one rank: every collective is the identity

void Communicator::start(int&, char**&) {}
void Communicator::finish() {}
void Communicator::abort(int exit_code) const { std::exit(exit_code); }
void Communicator::barrier() const {}
void Communicator::sum(std::vector<std::int64_t>&) const {}
void Communicator::max(std::vector<double>&) const {}
void Communicator::sum(std::vector<double>&) const {}
void Communicator::sum(ExactSum&) const {}
long Communicator::sum(long value) const { return value; }
double Communicator::max(double value) const { return value; }
double Communicator::min(double value) const { return value; }
int Communicator::min(int value) const { return value; }
std::string Communicator::broadcast(const std::string& text, int) const { return text; }
std::vector<std::vector<char>> Communicator::gather(const std::vector<char>& mine) const { return {mine}; }
std::vector<std::int64_t> Communicator::all_gather(const std::vector<std::int64_t>& mine) const {
  return mine;
}
void Communicator::all_gather_rows(void*, std::size_t, const std::vector<std::int64_t>&) const {}
void Communicator::exchange(const std::vector<int>&, const std::vector<std::vector<char>>&,
                            std::vector<std::vector<char>>&) const {}
void Communicator::send_word(std::uint64_t, int) const {}
std::uint64_t Communicator::receive_word(int) const { return 0; }
void* Communicator::native() const { return nullptr; }

#endif

}  // namespace perifrac
