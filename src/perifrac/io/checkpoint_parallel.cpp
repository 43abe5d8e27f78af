// The checkpoint file by runs of rows (checkpoint_file.hpp): written by every rank at once
// (MPI-IO through parallel HDF5, each rank's rows placed by a hyperslab selection, the commit
// decided by all ranks together; write_rows serves the serial writer too), and read by each
// rank for its own rows (read_rows).
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/io/checkpoint_file.hpp"
#include "perifrac/io/checkpoint_hdf5.hpp"
#include "perifrac/io/write_fault.hpp"

namespace fs = std::filesystem;

namespace perifrac {

using namespace checkpoint_hdf5;

bool CheckpointWriter::parallel_io() {
#ifdef PERIFRAC_PARALLEL_HDF5
  return true;
#else
  return false;
#endif
}

CheckpointWriter::CheckpointWriter(std::string path, const Communicator& comm)
    : comm_(&comm), path_(std::move(path)), faulty_(next_writer_is_faulty()) {
  silence_hdf5_errors();
  // One temporary for all: rank 0's name.
  temp_ = comm.broadcast(path_ + ".tmp." + std::to_string(::getpid()), 0);
  const Handle access = unlocked_access();
  bool ready = false;
#ifdef PERIFRAC_PARALLEL_HDF5
  if (comm.native())
    ready = H5Pset_fapl_mpio(access.get(), *static_cast<MPI_Comm*>(comm.native()), MPI_INFO_NULL) >= 0;
#endif
  if (!ready) throw std::logic_error("a parallel checkpoint writer needs parallel HDF5 and an MPI launch");
  file_ = H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get());  // collective
  if (comm.any(file_ < 0)) {
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
    throw std::runtime_error("cannot create the checkpoint '" + temp_ + "'");
  }
  link_properties_ = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(link_properties_, 1);
}

namespace {

// The file rows of `runs` (sorted by file row) selected in `space`, adjacent runs merged.
void select_runs(hid_t space, const std::vector<CheckpointRowRun>& runs, std::size_t columns) {
  H5Sselect_none(space);
  const auto select = [&](std::int64_t first, std::int64_t rows) {
    const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
    const hsize_t block[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
    H5Sselect_hyperslab(space, H5S_SELECT_OR, start, nullptr, block, nullptr);
  };
  std::int64_t first = -1, length = 0;
  for (const CheckpointRowRun& run : runs) {
    if (run.rows <= 0) continue;
    if (first >= 0 && first + length == run.file_row) {
      length += run.rows;
      continue;
    }
    if (length > 0) select(first, length);
    first = run.file_row;
    length = run.rows;
  }
  if (length > 0) select(first, length);
}

void sort_by_file_row(std::vector<CheckpointRowRun>& runs) {
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.file_row < b.file_row; });
}

}  // namespace

template <CheckpointElement T>
void CheckpointWriter::write_rows(const std::string& name, const T* local, std::vector<CheckpointRowRun> runs,
                                  std::size_t total_rows, std::size_t columns) {
  fault_point();
  // Rows no rank gives must read 0: the fill value written when the space is allocated (a
  // collective write leaves its holes as they were, and parallel HDF5 does not fill them
  // by itself).
  const Handle creation(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  const T zero{};
  H5Pset_fill_value(creation.get(), native_type<T>(), &zero);
  H5Pset_alloc_time(creation.get(), H5D_ALLOC_TIME_EARLY);
  H5Pset_fill_time(creation.get(), H5D_FILL_TIME_ALLOC);
  const Handle set(create_set(name, native_type<T>(), total_rows, columns, creation.get()), H5Dclose);
  if (!set.valid()) throw std::runtime_error("cannot create dataset '" + name + "' in '" + temp_ + "'");
  if (total_rows * columns == 0) return;  // the same on every rank
  // The rows in the file's order, packed, so that one selection of merged runs places them.
  sort_by_file_row(runs);
  std::size_t count = 0;
  for (const CheckpointRowRun& run : runs) count += static_cast<std::size_t>(run.rows);
  std::vector<T> packed(std::max<std::size_t>(count * columns, 1));
  std::size_t at = 0;
  for (const CheckpointRowRun& run : runs) {
    const std::size_t n = static_cast<std::size_t>(run.rows) * columns;
    std::copy_n(local + static_cast<std::size_t>(run.local_row) * columns, n, packed.begin() + static_cast<long>(at));
    at += n;
  }
  const Handle file_space(H5Dget_space(set.get()), H5Sclose);
  select_runs(file_space.get(), runs, columns);
  const hsize_t elements = packed.size();
  const Handle memory(H5Screate_simple(1, &elements, nullptr), H5Sclose);
  if (count == 0) H5Sselect_none(memory.get());
  const Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
#ifdef PERIFRAC_PARALLEL_HDF5
  if (comm_) H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
#endif
  if (H5Dwrite(set.get(), native_type<T>(), memory.get(), file_space.get(), transfer.get(), packed.data()) < 0)
    fail_write("cannot write dataset '" + name + "' to '" + temp_ + "' (disk full?)");
}

std::uintmax_t CheckpointWriter::commit_parallel() {
  const hid_t file = file_;
  file_ = -1;
  const bool closed = H5Fclose(file) >= 0;  // collective
  const bool failed = comm_->any(!closed || !deferred_error_.empty());
  // Rank 0 finishes the file (fsync, rename) and tells the others how it went.
  std::string outcome;
  if (comm_->root()) {
    std::error_code ec;
    const bool injected = !failed && write_fault_injected(path_);
    if (failed || injected) {
      fs::remove(temp_, ec);
      outcome = "!cannot write the checkpoint '" + path_ + "': " +
                (injected ? std::string("closing its temporary '") + temp_ + "' failed (injected by PERIFRAC_FAIL_WRITE)"
                          : (deferred_error_.empty() ? "writing it failed on a rank (disk full?)" : deferred_error_)) +
                "; the previous checkpoint, if any, is kept";
    } else {
      try {
        outcome = std::to_string(rename_into_place());
      } catch (const std::runtime_error& error) {
        outcome = std::string("!") + error.what();
      }
    }
  }
  outcome = comm_->broadcast(outcome, 0);
  if (!outcome.empty() && outcome.front() == '!') throw std::runtime_error(outcome.substr(1));
  return std::stoull(outcome);
}

template <CheckpointElement T>
std::vector<T> CheckpointReader::read_rows(const std::string& name, std::vector<CheckpointRowRun> runs,
                                           std::size_t local_rows, std::size_t columns) const {
  const std::size_t stored = rows(name, columns);
  std::vector<T> values(local_rows * columns, T{});
  sort_by_file_row(runs);
  std::size_t count = 0;
  for (const CheckpointRowRun& run : runs) {
    if (run.file_row < 0 || static_cast<std::size_t>(run.file_row + run.rows) > stored ||
        static_cast<std::size_t>(run.local_row + run.rows) > local_rows)
      fail(name, "holds " + std::to_string(stored) + " rows, fewer than this case's (another case?)");
    count += static_cast<std::size_t>(run.rows);
  }
  if (count == 0) return values;
  const Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  const Handle file_space(H5Dget_space(set.get()), H5Sclose);
  select_runs(file_space.get(), runs, columns);
  std::vector<T> packed(count * columns);
  const hsize_t elements = packed.size();
  const Handle memory(H5Screate_simple(1, &elements, nullptr), H5Sclose);
  if (H5Dread(set.get(), native_type<T>(), memory.get(), file_space.get(), H5P_DEFAULT, packed.data()) < 0)
    fail(name, "cannot be read (the file is damaged)");
  std::size_t at = 0;  // the packed rows come in the file's order
  for (const CheckpointRowRun& run : runs) {
    const std::size_t n = static_cast<std::size_t>(run.rows) * columns;
    std::copy_n(packed.begin() + static_cast<long>(at), n, values.begin() + static_cast<long>(run.local_row * columns));
    at += n;
  }
  return values;
}

#define PERIFRAC_CHECKPOINT_ROWS(T)                                                                         \
  template void CheckpointWriter::write_rows<T>(const std::string&, const T*, std::vector<CheckpointRowRun>, \
                                                std::size_t, std::size_t);            \
  template std::vector<T> CheckpointReader::read_rows<T>(const std::string&, std::vector<CheckpointRowRun>,  \
                                                         std::size_t, std::size_t) const;
PERIFRAC_CHECKPOINT_ROWS(double)
PERIFRAC_CHECKPOINT_ROWS(float)
PERIFRAC_CHECKPOINT_ROWS(std::int64_t)
PERIFRAC_CHECKPOINT_ROWS(std::int32_t)
PERIFRAC_CHECKPOINT_ROWS(std::uint8_t)
#undef PERIFRAC_CHECKPOINT_ROWS

}  // namespace perifrac
