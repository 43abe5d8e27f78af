#pragma once
// The ranks of a distributed run and the few collective operations perifrac needs. Built
// with MPI (PERIFRAC_MPI) it wraps MPI_COMM_WORLD; a process not launched by mpirun, or a
// build without MPI, is one rank and every operation is the identity, so the serial code
// path is the same code.
#include <cstdint>
#include <string>
#include <vector>

#include "perifrac/core/exact_sum.hpp"

namespace perifrac {

class Communicator {
 public:
  // The process's communicator (one rank until start() found an MPI launch).
  static Communicator& world();
  // main(): starts MPI if the process was launched by mpirun / an MPI launcher; without
  // one it stays a single rank and never touches MPI (no singleton start-up cost).
  static void start(int& argc, char**& argv);
  static void finish();
  // Ends every rank at once (an error on one rank that the others cannot join).
  [[noreturn]] void abort(int exit_code) const;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  bool distributed() const { return size_ > 1; }

  void barrier() const;
  // In place, element by element over the ranks.
  void sum(std::vector<std::int64_t>& values) const;
  void max(std::vector<double>& values) const;
  // Sums of doubles in the reduction's order (output only; ExactSum where a total feeds
  // the dynamics).
  void sum(std::vector<double>& values) const;
  void sum(ExactSum& total) const;
  long sum(long value) const;
  double max(double value) const;
  double min(double value) const;
  int min(int value) const;
  bool any(bool value) const { return sum(static_cast<long>(value)) > 0; }
  // `text` of rank `from`, on every rank.
  std::string broadcast(const std::string& text, int from) const;
  // Rank 0 receives every rank's bytes (its own included), in rank order; others get {}.
  std::vector<std::vector<char>> gather(const std::vector<char>& mine) const;
  // Every rank receives every rank's values, in rank order.
  std::vector<std::int64_t> all_gather(const std::vector<std::int64_t>& mine) const;
  // In place: rank r's rows [first_row[r], first_row[r + 1]) of `data` (rows of `row_bytes`
  // bytes; first_row has size() + 1 entries) reach every rank (a replicated array whose rows
  // the ranks compute in turn).
  void all_gather_rows(void* data, std::size_t row_bytes, const std::vector<std::int64_t>& first_row) const;
  // Point to point with the neighbours: sends[k] goes to ranks[k], and receives[k] (already
  // sized by the caller) is filled from ranks[k].
  void exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& sends,
                std::vector<std::vector<char>>& receives) const;

  // One word to one rank, and its receipt (blocking; a tag of their own, so that they never
  // match the exchanges' messages): a value handed from rank to rank in turn.
  void send_word(std::uint64_t value, int to) const;
  std::uint64_t receive_word(int from) const;
  // The MPI_Comm (as a pointer to it) for libraries that take one (Zoltan); null when serial.
  void* native() const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool started_ = false;
};

}  // namespace perifrac
