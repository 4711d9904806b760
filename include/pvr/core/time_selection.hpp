#pragma once
// Which steps of a time series a render takes: all of them, a range of step
// indices (`--time FIRST:LAST[:STRIDE]`, inclusive), or the steps nearest N
// evenly spaced time values (`--time-values T0:T1:N`, both ends included).
#include <cstddef>
#include <string>
#include <vector>

namespace pvr {

struct TimeSelection {
  enum class Kind { All, Indices, Values };
  Kind kind = Kind::All;
  long long first = 0, last = 0, stride = 1;  // Indices
  double t0 = 0, t1 = 0;                      // Values
  long long count = 0;                        // Values
  // The selection from its `from`-th step on (the pipeline goes on from the
  // step where a series' mesh changed, in a configuration of its own).
  long long from = 0;

  bool all() const { return kind == Kind::All; }
  // "0:63:2", "0.5:2.5:5", "" (all): the option's text.
  std::string text() const;
  // The selected steps' indices, in order, of a series whose steps have these
  // times (ascending). Throws InputError naming `what` (the series) when an
  // index or a time lies outside the series.
  std::vector<std::size_t> select(const std::vector<double>& times, const std::string& what) const;
};

// "FIRST:LAST[:STRIDE]" or "I" (one step); throws InputError naming `option`.
TimeSelection parse_time_indices(const std::string& text, const std::string& option);
// "T0:T1:N"; throws InputError naming `option`.
TimeSelection parse_time_values(const std::string& text, const std::string& option);

}  // namespace pvr
