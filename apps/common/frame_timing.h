// Frame timing shared by the tools that time frames (facet-bench, facet-render
// --stats): the clock, the times they keep, the median, and facet-bench's
// key=value timing fields, the same for every backend it times.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace facet::apps {

using FrameClock = std::chrono::steady_clock;

inline double ms_between(FrameClock::time_point from, FrameClock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

struct FrameTimes {
  double load_ms = 0;
  double first_frame_ms = 0;     // the first frame drawn, warm-up or not
  std::vector<double> frame_ms;  // timed frames only
};

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// "load_ms=.. first_frame_ms=.. median_ms=.. min_ms=.. fps=.." over the timed
// frames (fps = 1000 / median); t.frame_ms must not be empty.
inline std::string timing_fields(const FrameTimes& t) {
  const double median_ms = median(t.frame_ms);
  const double min_ms = *std::min_element(t.frame_ms.begin(), t.frame_ms.end());
  char line[160];
  std::snprintf(line, sizeof line, "load_ms=%.3f first_frame_ms=%.3f median_ms=%.3f min_ms=%.3f fps=%.1f", t.load_ms,
                t.first_frame_ms, median_ms, min_ms, median_ms > 0 ? 1000.0 / median_ms : 0.0);
  return line;
}

}  // namespace facet::apps
