#pragma once
// state_hash of summary.json (docs/output.md): FNV-1a 64 over the exact bytes of the
// state, points taken in global-id order, so that two runs can be compared bit for bit
// whatever the point order in memory or the thread count.
#include <cstdint>
#include <string>

#include "perifrac/app/simulation.hpp"

namespace perifrac {

// FNV-1a, 64 bit (offset basis 14695981039346656037, prime 1099511628211): byte by byte,
// so the value is defined by the bytes alone (little-endian words, IEEE-754 doubles).
class Fnv1a64 {
 public:
  void add_bytes(const unsigned char* bytes, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
      hash_ ^= bytes[k];
      hash_ *= 1099511628211ULL;
    }
  }
  // The value's 8 bytes, least significant first (fixed whatever the host's byte order).
  void add(std::uint64_t value) {
    unsigned char bytes[8];
    for (int k = 0; k < 8; ++k) bytes[k] = static_cast<unsigned char>(value >> (8 * k));
    add_bytes(bytes, 8);
  }
  void add(std::int64_t value) { add(static_cast<std::uint64_t>(value)); }
  void add(double value);  // its IEEE-754 bit pattern (so -0.0 and 0.0 differ)
  std::uint64_t value() const { return hash_; }
  // Continues a hash another rank began (state_hash of a distributed run): FNV-1a's whole
  // state is its value.
  void resume(std::uint64_t value) { hash_ = value; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

// The hash of the state as 16 lower-case hex digits. Solid (real points by global id):
// id, position, velocity, then the global ids of its intact bond partners, ascending;
// fluid (by global id): id, position, velocity, density.
template <int D>
std::string state_hash(const Simulation<D>& sim);

}  // namespace perifrac
