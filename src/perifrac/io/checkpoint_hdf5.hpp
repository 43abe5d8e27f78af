#pragma once
// What the checkpoint file's two sources (checkpoint_file.cpp: the serial writer and the
// reader; checkpoint_parallel.cpp: the parallel writer's parts) share of HDF5: native types,
// identifiers closed on scope exit, the file access without locks, the fault injection.
#include <hdf5.h>

#include <concepts>
#include <cstdint>
#include <string>

namespace perifrac::checkpoint_hdf5 {

template <typename T>
hid_t native_type() {
  if constexpr (std::same_as<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::same_as<T, float>) return H5T_NATIVE_FLOAT;
  if constexpr (std::same_as<T, std::int64_t>) return H5T_NATIVE_INT64;
  if constexpr (std::same_as<T, std::int32_t>) return H5T_NATIVE_INT32;
  if constexpr (std::same_as<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

// An HDF5 identifier closed by its own close function when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack on stderr by default; the messages here say what failed.
void silence_hdf5_errors();
// PERIFRAC_FAULT=checkpoint_write[:N]: the N-th writer of this process is faulty.
bool next_writer_is_faulty();
// File access without HDF5's file locks: a checkpoint has one writer (its temporary) and
// is read only once renamed, and the locks fail on some cluster file systems (NFS, Lustre)
// where the long runs that need checkpoints live.
Handle unlocked_access();
// fsync of a file or a directory, best effort.
void fsync_path(const std::string& path, bool directory);

}  // namespace perifrac::checkpoint_hdf5
