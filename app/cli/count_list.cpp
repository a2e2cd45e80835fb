#include "count_list.h"

#include "cli_error.h"

#include <QStringList>

#include <algorithm>
#include <string>

namespace infosearch::app {

namespace {

bool readCount(const QString& text, std::size_t& out) {
  if (text.isEmpty() || !std::all_of(text.begin(), text.end(), [](QChar c) { return c.isDigit(); })) return false;
  bool ok = false;
  out = static_cast<std::size_t>(text.toULongLong(&ok));
  return ok;
}

}  // namespace

std::vector<std::size_t> parseCountList(const QString& text, const QString& what, bool allowRanges, std::size_t min) {
  const std::string expected = allowRanges ? "comma-separated whole numbers or ranges A-B" : "comma-separated whole numbers";
  const auto fail = [&](const QString& part, const std::string& why) -> void {
    throw UsageError(what.toStdString() + ": expected " + expected + " >= " + std::to_string(min) + ", got '" +
                     text.toStdString() + "' ('" + part.toStdString() + "' " + why + ")");
  };
  std::vector<std::size_t> out;
  for (const QString& part : text.split(',')) {
    const qsizetype dash = allowRanges ? part.indexOf('-') : -1;
    std::size_t first = 0;
    std::size_t last = 0;
    if (dash < 0) {
      if (!readCount(part, first)) fail(part, "is not a whole number");
      last = first;
    } else {
      if (!readCount(part.left(dash), first) || !readCount(part.mid(dash + 1), last)) {
        fail(part, "is not a range A-B of whole numbers");
      }
      if (last < first) fail(part, "ends before it starts");
      if (last - first > 1000000) fail(part, "is too long");
    }
    if (first < min) fail(part, "is below " + std::to_string(min));
    for (std::size_t v = first; v <= last; ++v) {
      if (std::find(out.begin(), out.end(), v) != out.end()) fail(part, "repeats " + std::to_string(v));
      out.push_back(v);
    }
  }
  return out;
}

}  // namespace infosearch::app
