// A 64-bit FNV-1a hash for bit-exact state fingerprints.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace rcvsim {

/// Incremental FNV-1a over raw bytes; hashing the same values in the same order gives the same
/// hash.
class StateHasher {
 public:
  void addBytes(const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 0x100000001b3ull;
    }
  }
  void add(double v) {
    // +0 and -0 compare equal but differ in bits; fold them so the hash follows the values.
    if (v == 0.0) v = 0.0;
    addBytes(&v, sizeof v);
  }
  void add(uint64_t v) { addBytes(&v, sizeof v); }
  uint64_t value() const { return hash_; }

 private:
  uint64_t hash_ = 0xcbf29ce484222325ull;
};

/// Hash as 16 lower-case hex digits.
std::string hashToHex(uint64_t hash);

}  // namespace rcvsim
