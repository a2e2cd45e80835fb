#include "infosearch/core/random_draw.h"

#include <stdexcept>

namespace infosearch::core {

std::size_t uniformIndex(Rng& rng, std::size_t n) {
  if (n == 0) throw std::invalid_argument("uniformIndex: empty range");
  const auto range = static_cast<std::uint64_t>(n);
  // (2^64 − n) mod n == 2^64 mod n in unsigned arithmetic: the size of the biased low tail.
  const std::uint64_t threshold = (0 - range) % range;
  for (;;) {
    const std::uint64_t x = rng();
    if (x >= threshold) return static_cast<std::size_t>(x % range);
  }
}

double uniformUnit(Rng& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

}  // namespace infosearch::core
