// The checkpoint file (checkpoint_file.hpp): HDF5 datasets, atomic commit, fault injection.
#include "perifrac/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "perifrac/comm/communicator.hpp"
#include "perifrac/core/error.hpp"
#include "perifrac/io/checkpoint_hdf5.hpp"
#include "perifrac/io/write_fault.hpp"

namespace fs = std::filesystem;

namespace perifrac {

static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is kept as a 64-bit integer");

namespace checkpoint_hdf5 {

void silence_hdf5_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

bool next_writer_is_faulty() {
  static long writers = 0;
  ++writers;
  const char* fault = std::getenv("PERIFRAC_FAULT");
  if (!fault) return false;
  const std::string text(fault);
  const std::string key = "checkpoint_write";
  if (text.rfind(key, 0) != 0) return false;
  long which = 1;
  if (text.size() > key.size()) {
    if (text[key.size()] != ':') return false;
    which = std::strtol(text.c_str() + key.size() + 1, nullptr, 10);
  }
  return writers == which;
}

Handle unlocked_access() {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(access, false, true);
  return Handle(access, H5Pclose);
}

void fsync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;  // best effort: the rename is what makes the write atomic
  ::fsync(fd);
  ::close(fd);
}

}  // namespace checkpoint_hdf5

using namespace checkpoint_hdf5;

CheckpointWriter::CheckpointWriter(std::string path)
    : path_(std::move(path)), temp_(path_ + ".tmp." + std::to_string(::getpid())),
      faulty_(next_writer_is_faulty()) {
  silence_hdf5_errors();
  const Handle access = unlocked_access();
  file_ = H5Fcreate(temp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get());
  if (file_ < 0) throw std::runtime_error("cannot create the checkpoint '" + temp_ + "'");
  link_properties_ = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(link_properties_, 1);  // "a/b/c" creates groups a and a/b
}

CheckpointWriter::~CheckpointWriter() {
  if (link_properties_ >= 0) H5Pclose(link_properties_);
  if (file_ >= 0) {  // not committed: an exception on the way; leave no temporary behind
    H5Fclose(file_);
    std::error_code ignored;
    if (!comm_ || comm_->root()) fs::remove(temp_, ignored);
  }
}

void CheckpointWriter::fault_point() {
  ++datasets_;
  // Halfway through (the solid's points are being written): flush what is written so that
  // the temporary on disk is a real partial file, then die as kill -9 would.
  if (faulty_ && datasets_ == 20) {
    H5Fflush(file_, H5F_SCOPE_GLOBAL);
    std::raise(SIGKILL);
  }
}

std::int64_t CheckpointWriter::create_set(const std::string& name, std::int64_t type, std::size_t rows,
                                          std::size_t columns, std::int64_t creation) {
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(columns)};
  const Handle space(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  return space.valid() ? H5Dcreate2(file_, name.c_str(), type, space.get(), link_properties_, creation,
                                    H5P_DEFAULT)
                       : -1;
}

template <CheckpointElement T>
void CheckpointWriter::write(const std::string& name, const T* data, std::size_t rows,
                             std::size_t columns) {
  fault_point();
  if (comm_) {  // every rank creates the dataset of rank 0's shape
    const std::string shape = comm_->broadcast(std::to_string(rows) + " " + std::to_string(columns), 0);
    const std::size_t gap = shape.find(' ');
    rows = std::stoull(shape.substr(0, gap));
    columns = std::stoull(shape.substr(gap + 1));
  }
  const Handle set(create_set(name, native_type<T>(), rows, columns), H5Dclose);
  if (!set.valid()) throw std::runtime_error("cannot create dataset '" + name + "' in '" + temp_ + "'");
  if (comm_ && !comm_->root()) return;  // rank 0 writes its values alone
  if (rows * columns > 0 &&
      H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail_write("cannot write dataset '" + name + "' to '" + temp_ + "' (disk full?)");
}

void CheckpointWriter::write_text(const std::string& name, std::string_view text) {
  fault_point();
  // A fixed-length string of the text's size plus its terminator (h5dump shows it as text).
  const std::string terminated = comm_ ? comm_->broadcast(std::string(text), 0) : std::string(text);
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), terminated.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle set(H5Dcreate2(file_, name.c_str(), type.get(), space.get(), link_properties_,
                              H5P_DEFAULT, H5P_DEFAULT),
                   H5Dclose);
  if (!set.valid()) throw std::runtime_error("cannot create text '" + name + "' in '" + temp_ + "'");
  if (comm_ && !comm_->root()) return;
  if (H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, terminated.c_str()) < 0)
    fail_write("cannot write text '" + name + "' to '" + temp_ + "' (disk full?)");
}

void CheckpointWriter::fail_write(const std::string& what) {
  // A parallel writer cannot throw on one rank while the others go on to the next
  // collective call: the error waits for commit(), where all ranks decide together.
  if (!comm_) throw std::runtime_error(what);
  if (deferred_error_.empty()) deferred_error_ = what;
}

std::uintmax_t CheckpointWriter::commit() {
  if (comm_) return commit_parallel();
  const hid_t file = file_;
  file_ = -1;
  // H5Fclose writes what HDF5 still buffers, so this is where a full disk shows; an injected
  // fault (write_fault.hpp) fails here too.
  const bool closed = H5Fclose(file) >= 0;
  const bool injected = closed && write_fault_injected(path_);
  if (!closed || injected) {
    std::error_code ignored;
    fs::remove(temp_, ignored);
    throw std::runtime_error("cannot write the checkpoint '" + path_ + "': closing its temporary '" +
                             temp_ + "' failed" +
                             (injected ? " (injected by PERIFRAC_FAIL_WRITE)" : " (disk full?)") +
                             "; the previous checkpoint, if any, is kept");
  }
  return rename_into_place();
}

std::uintmax_t CheckpointWriter::rename_into_place() {
  // fsync before the rename: a checkpoint is what a preempted run restarts from, so it must
  // survive the machine going down too, not only the process (unlike frames, atomic_file.cpp).
  fsync_path(temp_, false);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(temp_, ec);
  fs::rename(temp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp_, ignored);
    throw std::runtime_error("cannot rename '" + temp_ + "' to '" + path_ + "': " + ec.message());
  }
  const fs::path parent = fs::path(path_).parent_path();
  fsync_path(parent.empty() ? "." : parent.string(), true);
  return size;
}

CheckpointReader::CheckpointReader(std::string path) : path_(std::move(path)) {
  silence_hdf5_errors();
  std::error_code ec;
  if (!fs::is_regular_file(path_, ec))
    throw InputError(path_, 0, 0, "", "no checkpoint here (a run writes DIR/checkpoint.h5 when "
                                      "output.checkpoint_every or checkpoint_wall_seconds is set, "
                                      "or when it is interrupted)");
  if (H5Fis_hdf5(path_.c_str()) <= 0)
    throw InputError(path_, 0, 0, "", "not a checkpoint: not an HDF5 file (truncated or foreign)");
  const Handle access = unlocked_access();
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, access.get());
  if (file_ < 0)
    throw InputError(path_, 0, 0, "", "cannot open the checkpoint (truncated, or an unfinished write?)");
}

CheckpointReader::~CheckpointReader() {
  if (file_ >= 0) H5Fclose(file_);
}

void CheckpointReader::fail(const std::string& name, const std::string& what) const {
  throw InputError(path_, 0, 0, "", "checkpoint dataset '" + name + "': " + what);
}

bool CheckpointReader::has(const std::string& name) const {
  // H5Lexists on "a/b/c" fails unless a and a/b exist: test each prefix in turn.
  for (std::size_t slash = name.find('/'); ; slash = name.find('/', slash + 1)) {
    const std::string prefix = name.substr(0, slash);
    if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
  }
}

std::size_t CheckpointReader::rows(const std::string& name, std::size_t columns) const {
  if (!has(name)) fail(name, "missing (a checkpoint of another case, or of another version?)");
  const Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  const Handle space(set.valid() ? H5Dget_space(set.get()) : -1, H5Sclose);
  if (!space.valid()) fail(name, "cannot be opened");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    fail(name, "is not an array");
  if ((rank == 1 ? 1 : dims[1]) != columns)
    fail(name, "has " + std::to_string(rank == 1 ? 1 : dims[1]) + " columns, expected " + std::to_string(columns));
  return static_cast<std::size_t>(dims[0]);
}

template <CheckpointElement T>
std::vector<T> CheckpointReader::read(const std::string& name, std::size_t columns) const {
  std::vector<T> values(rows(name, columns) * columns);
  if (values.empty()) return values;
  const Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(name, "cannot be read (the file is damaged)");
  return values;
}

std::string CheckpointReader::read_text(const std::string& name) const {
  if (!has(name)) fail(name, "missing (a checkpoint of another case, or of another version?)");
  const Handle set(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), H5Dclose);
  const Handle type(set.valid() ? H5Dget_type(set.get()) : -1, H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) fail(name, "is not text");
  std::string text(H5Tget_size(type.get()), '\0');
  if (H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()) < 0)
    fail(name, "cannot be read (the file is damaged)");
  text.resize(std::strlen(text.c_str()));
  return text;
}

#define PERIFRAC_CHECKPOINT_TYPE(T)                                                              \
  template void CheckpointWriter::write<T>(const std::string&, const T*, std::size_t, std::size_t); \
  template std::vector<T> CheckpointReader::read<T>(const std::string&, std::size_t) const;
PERIFRAC_CHECKPOINT_TYPE(double)
PERIFRAC_CHECKPOINT_TYPE(float)
PERIFRAC_CHECKPOINT_TYPE(std::int64_t)
PERIFRAC_CHECKPOINT_TYPE(std::int32_t)
PERIFRAC_CHECKPOINT_TYPE(std::uint8_t)
#undef PERIFRAC_CHECKPOINT_TYPE

}  // namespace perifrac
