#include "perifrac/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "perifrac/io/write_fault.hpp"

namespace perifrac {

namespace {

// errno is only a hint after an iostream failure (the standard does not
// promise it is set), so it is reported only when something set it.
std::string errno_suffix(int saved_errno) {
  if (saved_errno == 0) return {};
  return std::string(": ") + std::strerror(saved_errno);
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ignored;
  std::filesystem::remove(p, ignored);
}

}  // namespace

// The temporary lives next to the target so that the rename stays within one
// file system and is therefore atomic (POSIX rename(2)): a reader, or a run
// that is killed mid-write, sees either the old file or the new one, never a
// truncated one. The pid in the name keeps two processes writing the same
// output folder from clobbering each other's temporaries.
//
// No fsync: this protects against the process dying, not against power loss;
// an fsync per frame would cost far more than it buys for simulation output.
void write_file_atomically(const std::string& path, std::string_view content) {
  const std::filesystem::path target(path);
  const std::filesystem::path temp(path + ".tmp." + std::to_string(::getpid()));

  errno = 0;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const int saved = errno;
      // The open may have failed after creating the file (e.g. permissions
      // changed under us); never leave it behind.
      remove_quietly(temp);
      throw std::runtime_error("cannot open '" + temp.string() + "' for writing (target '" + path +
                               "')" + errno_suffix(saved));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    out.close();  // close() flushes too; its failure (e.g. disk full) sets failbit
    // An injected fault (write_fault.hpp) takes the path of a real failure, as EIO.
    const bool injected = out && write_fault_injected(path);
    if (!out || injected) {
      const int saved = injected ? EIO : errno;
      remove_quietly(temp);
      throw std::runtime_error("failed writing " + std::to_string(content.size()) +
                               " bytes to '" + path + "'" + errno_suffix(saved) +
                               (injected ? " (injected by PERIFRAC_FAIL_WRITE)" : ""));
    }
  }

  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    remove_quietly(temp);
    throw std::runtime_error("cannot rename '" + temp.string() + "' to '" + path +
                             "': " + ec.message());
  }
}

}  // namespace perifrac
