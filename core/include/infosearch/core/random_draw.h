// Portable random draws from the learner's one seeded engine (docs/ARCHITECTURE.md "Threads and determinism").
//
// std::mt19937_64's output sequence is fixed by the standard, but std::uniform_int_distribution and
// std::uniform_real_distribution are implementation-defined, so a seed would give different trials with
// different standard libraries. These draws are defined here, exactly, on the raw 64-bit engine output.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace infosearch::core {

using Rng = std::mt19937_64;

// Uniform in [0, n) by rejection (unbiased): engine outputs below 2^64 mod n are redrawn, the rest are taken
// modulo n. n must be > 0. Consumes one engine output, rarely more.
std::size_t uniformIndex(Rng& rng, std::size_t n);

// Uniform in [0, 1): the top 53 bits of one engine output times 2^-53.
double uniformUnit(Rng& rng);

}  // namespace infosearch::core
