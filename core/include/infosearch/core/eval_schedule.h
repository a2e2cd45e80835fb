// When a session evaluates its model on the test set (docs/sessions.md "config.json", `eval_schedule`): after
// counted trials given by segments "STEP:UNTIL" joined by commas, the last one "STEP" alone. A segment covers the
// counted trials after the previous segment's end up to UNTIL and is due every STEP trials counted from that end;
// the last one goes on for ever. "1:20,10" = after each of the first 20 counted trials, then 30, 40, ...;
// "10" = every 10 (the older `eval_every` = 10); "0" = never; "1:20,0" = the first 20 only.
#pragma once

#include <cstddef>
#include <utility>
#include <string>
#include <vector>

namespace infosearch::core {

class EvalSchedule {
public:
  struct Segment {
    std::size_t step = 0;   // 0 only in the last segment: no further evaluations
    std::size_t until = 0;  // last counted trial of the segment; unused in the last segment
    bool operator==(const Segment&) const = default;
  };

  EvalSchedule() = default;  // never
  static EvalSchedule never() { return {}; }
  // Every `k` counted trials (0: never) — what `eval_every` = k means.
  static EvalSchedule every(std::size_t k);
  // Throws std::invalid_argument "'TEXT': <what is wrong>; expected ..." (callers prefix the field or flag).
  static EvalSchedule parse(const std::string& text);

  bool isNever() const;
  // A single segment: "every uniformStep()" (0: never), which config.json writes as the older `eval_every`.
  bool isUniform() const { return m_segments.size() == 1; }
  std::size_t uniformStep() const { return m_segments.front().step; }
  const std::vector<Segment>& segments() const { return m_segments; }

  // Is an evaluation due right after counted trial `trial` (>= 1)?
  bool isDue(std::size_t trial) const;
  // Every due counted trial in 1..upTo, increasing.
  std::vector<std::size_t> dueUpTo(std::size_t upTo) const;
  // The canonical text ("1:20,10", "10", "0"); parse(toString()) == *this.
  std::string toString() const;

  bool operator==(const EvalSchedule&) const = default;

private:
  explicit EvalSchedule(std::vector<Segment> segments) : m_segments(std::move(segments)) {}
  std::vector<Segment> m_segments{Segment{}};
};

}  // namespace infosearch::core
