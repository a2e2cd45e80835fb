// The assertion of the libFuzzer targets: a broken property prints what broke and aborts, which libFuzzer reports
// as a finding with the input that caused it. Unlike assert(), it is never compiled out.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace infosearch::test {

inline void fuzzAssert(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property broken: %s\n", property);
  std::abort();
}

}  // namespace infosearch::test
