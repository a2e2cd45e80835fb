// Lists of whole numbers on the command line: "30,50,100", and with ranges "1-5,8" (seeds of a sweep).
#pragma once

#include <QString>

#include <cstddef>
#include <vector>

namespace infosearch::app {

// In the order given, ranges expanded; every value >= `min`, no value twice. Throws UsageError naming `what`
// and the bad part.
std::vector<std::size_t> parseCountList(const QString& text, const QString& what, bool allowRanges,
                                        std::size_t min = 0);

}  // namespace infosearch::app
