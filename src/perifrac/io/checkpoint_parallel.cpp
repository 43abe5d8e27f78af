// The checkpoint file written by every rank at once (checkpoint_file.hpp): MPI-IO through
// parallel HDF5, each rank's rows placed by a hyperslab selection, the commit decided by
// all ranks together. write_rows serves the serial writer too.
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
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.file_row < b.file_row; });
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
  H5Sselect_none(file_space.get());
  const auto select = [&](std::int64_t first, std::int64_t rows) {
    const hsize_t start[2] = {static_cast<hsize_t>(first), 0};
    const hsize_t block[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_OR, start, nullptr, block, nullptr);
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
      fsync_path(temp_, false);
      const std::uintmax_t size = fs::file_size(temp_, ec);
      fs::rename(temp_, path_, ec);
      if (ec) {
        std::error_code ignored;
        fs::remove(temp_, ignored);
        outcome = "!cannot rename '" + temp_ + "' to '" + path_ + "': " + ec.message();
      } else {
        const fs::path parent = fs::path(path_).parent_path();
        fsync_path(parent.empty() ? "." : parent.string(), true);
        outcome = std::to_string(size);
      }
    }
  }
  outcome = comm_->broadcast(outcome, 0);
  if (!outcome.empty() && outcome.front() == '!') throw std::runtime_error(outcome.substr(1));
  return std::stoull(outcome);
}

#define PERIFRAC_CHECKPOINT_ROWS(T)                                                                         \
  template void CheckpointWriter::write_rows<T>(const std::string&, const T*, std::vector<CheckpointRowRun>, \
                                                std::size_t, std::size_t);
PERIFRAC_CHECKPOINT_ROWS(double)
PERIFRAC_CHECKPOINT_ROWS(float)
PERIFRAC_CHECKPOINT_ROWS(std::int64_t)
PERIFRAC_CHECKPOINT_ROWS(std::int32_t)
PERIFRAC_CHECKPOINT_ROWS(std::uint8_t)
#undef PERIFRAC_CHECKPOINT_ROWS

}  // namespace perifrac
