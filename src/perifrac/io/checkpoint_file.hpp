#pragma once
// The checkpoint file (docs/output.md, "Checkpoints and restart"): an HDF5 file of named
// datasets, each an array of rows (one row per point for the per-point arrays, a single
// row for a scalar), under slash-separated paths that become HDF5 groups. It knows nothing
// of the simulation: app/checkpoint decides what goes in; this file decides how it is
// stored. Contiguous datasets of native types, one row per point in a documented order.
//
// A distributed run built with parallel HDF5 (Debian's libhdf5-openmpi-dev; parallel_io())
// writes the file a serial run writes with every rank at once: the writer of a communicator
// opens one file through MPI-IO, write_rows() puts each rank's rows at their rows of the file
// (the serial store's order) in one collective write, and write()/write_text() store rank
// 0's values (arrays every rank holds alike, scalars, the output's state).
//
// Written atomically: the writer fills DIR/NAME.tmp.PID, and commit() closes it, fsyncs it
// and renames it over the target, so a kill at any moment leaves the previous checkpoint
// whole. A writer destroyed before commit() removes its temporary.
//
// Fault injection (tests): PERIFRAC_FAULT=checkpoint_write[:N] makes the N-th checkpoint
// writer of the process (default the first) kill the process with SIGKILL halfway through
// its datasets, as `kill -9` during a write would; PERIFRAC_FAIL_WRITE (write_fault.hpp)
// makes commit() fail as a full disk would, leaving the previous checkpoint.
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace perifrac {

class Communicator;

// Rows [local_row, local_row + rows) of this rank's array go to rows [file_row, ...) of the
// file's dataset.
struct CheckpointRowRun {
  std::int64_t file_row = 0;
  std::int64_t local_row = 0;
  std::int64_t rows = 0;
};

// The element types a dataset may hold.
template <typename T>
concept CheckpointElement =
    std::same_as<T, double> || std::same_as<T, float> || std::same_as<T, std::int64_t> ||
    std::same_as<T, std::int32_t> || std::same_as<T, std::uint8_t>;

class CheckpointWriter {
 public:
  // Creates the temporary beside `path`. Throws std::runtime_error if it cannot.
  explicit CheckpointWriter(std::string path);
  // Collective: one file written by every rank of `comm` (parallel_io() must hold). Throws
  // std::runtime_error on every rank if it cannot be created.
  CheckpointWriter(std::string path, const Communicator& comm);
  // Built with parallel HDF5, so that the constructor above is available.
  static bool parallel_io();
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // `rows` x `columns` values, row-major; columns 1 gives a one-dimensional dataset.
  template <CheckpointElement T>
  void write(const std::string& name, const T* data, std::size_t rows, std::size_t columns = 1);
  template <CheckpointElement T>
  void write(const std::string& name, const std::vector<T>& values) {
    write(name, values.data(), values.size());
  }
  template <CheckpointElement T>
  void write_scalar(const std::string& name, T value) {
    write(name, &value, 1);
  }
  void write_text(const std::string& name, std::string_view text);
  // A dataset of `total_rows` rows of `columns` values, to which this rank gives the rows of
  // `local` (row-major) that `runs` place; rows no rank gives are 0. The runs of all ranks
  // must not overlap. Collective on a parallel writer.
  template <CheckpointElement T>
  void write_rows(const std::string& name, const T* local, std::vector<CheckpointRowRun> runs,
                  std::size_t total_rows, std::size_t columns = 1);

  // Closes, fsyncs and renames the temporary over the target. Returns the file's size.
  // Collective on a parallel writer: all ranks return the size or throw the same error.
  std::uintmax_t commit();
  const std::string& path() const { return path_; }

 private:
  void fault_point();
  // Creates the dataset (collectively on a parallel writer, with rank 0's shape); -1 on failure.
  // `creation`: the dataset creation properties (0: HDF5's defaults, H5P_DEFAULT).
  std::int64_t create_set(const std::string& name, std::int64_t type, std::size_t rows, std::size_t columns,
                          std::int64_t creation = 0);
  std::uintmax_t commit_parallel();
  // The closed temporary fsynced and renamed over the target (the folder fsynced); its size.
  // Throws, the temporary removed, if the rename fails.
  std::uintmax_t rename_into_place();
  // Throws on a serial writer; a parallel one keeps the first error for commit().
  void fail_write(const std::string& what);
  const Communicator* comm_ = nullptr;  // a parallel writer's
  std::string deferred_error_;
  std::string path_;
  std::string temp_;
  std::int64_t file_ = -1;  // hid_t
  std::int64_t link_properties_ = -1;
  long datasets_ = 0;
  bool faulty_ = false;
};

class CheckpointReader {
 public:
  // Opens `path` read-only. Throws InputError naming the file if it is missing, not HDF5,
  // or truncated.
  explicit CheckpointReader(std::string path);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  bool has(const std::string& name) const;
  // The dataset's values (row-major) and its number of rows; `columns` must match the
  // dataset's (1 for a one-dimensional one). Throws InputError if it is missing, of
  // another shape, or unreadable.
  template <CheckpointElement T>
  std::vector<T> read(const std::string& name, std::size_t columns = 1) const;
  template <CheckpointElement T>
  T read_scalar(const std::string& name) const {
    const std::vector<T> values = read<T>(name);
    if (values.size() != 1) fail(name, "holds " + std::to_string(values.size()) + " values, not one");
    return values[0];
  }
  std::string read_text(const std::string& name) const;
  // The dataset's number of rows; `columns` must match as in read().
  std::size_t rows(const std::string& name, std::size_t columns = 1) const;
  // Part of a dataset (a distributed restart's share): `local_rows` rows of `columns`
  // values, row-major, the file rows that `runs` name at their local rows, zero elsewhere.
  // Throws InputError if a run reaches past the dataset's rows.
  template <CheckpointElement T>
  std::vector<T> read_rows(const std::string& name, std::vector<CheckpointRowRun> runs, std::size_t local_rows,
                           std::size_t columns = 1) const;

  const std::string& path() const { return path_; }
  // Throws InputError(path, ...) "checkpoint dataset NAME: WHAT".
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;

 private:
  std::string path_;
  std::int64_t file_ = -1;  // hid_t
};

}  // namespace perifrac
