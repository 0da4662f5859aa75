#include "rcvsim/core/hash.h"

#include <cstdio>

namespace rcvsim {

std::string hashToHex(uint64_t hash) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace rcvsim
