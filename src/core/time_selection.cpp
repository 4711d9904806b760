#include "pvr/core/time_selection.hpp"

#include <algorithm>
#include <cmath>

#include "pvr/core/error.hpp"
#include "pvr/core/number_parsing.hpp"
#include "pvr/core/strings.hpp"

namespace pvr {
namespace {

std::vector<std::string> colon_parts(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto colon = text.find(':', start);
    parts.push_back(trim(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start)));
    if (colon == std::string::npos) return parts;
    start = colon + 1;
  }
}

// Series hold at most this many steps: indices beyond it are refused as text.
constexpr long long kMostSteps = 100000000;

}  // namespace

std::string TimeSelection::text() const {
  switch (kind) {
    case Kind::Indices: return std::to_string(first) + ":" + std::to_string(last) + ":" + std::to_string(stride);
    case Kind::Values: return format_real(t0) + ":" + format_real(t1) + ":" + std::to_string(count);
    default: return "";
  }
}

TimeSelection parse_time_indices(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = colon_parts(text);
  const auto refuse = [&] {
    return InputError(option +
                      ": expected FIRST:LAST[:STRIDE] (step indices from 0, LAST included, STRIDE >= 1), found '" +
                      text + "'");
  };
  if (parts.size() > 3) throw refuse();
  std::vector<long long> v;
  for (const std::string& p : parts) {
    const auto n = parse_integer(p);
    if (!n || *n < 0 || *n > kMostSteps) throw refuse();
    v.push_back(*n);
  }
  TimeSelection s;
  s.kind = TimeSelection::Kind::Indices;
  s.first = v[0];
  s.last = v.size() > 1 ? v[1] : v[0];
  s.stride = v.size() > 2 ? v[2] : 1;
  if (s.stride < 1 || s.last < s.first) throw refuse();
  return s;
}

TimeSelection parse_time_values(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = colon_parts(text);
  const auto refuse = [&] {
    return InputError(option + ": expected T0:T1:N (N time values from T0 to T1, both included), found '" + text + "'");
  };
  if (parts.size() != 3) throw refuse();
  const auto t0 = parse_finite_real(parts[0]), t1 = parse_finite_real(parts[1]);
  const auto n = parse_integer(parts[2]);
  if (!t0 || !t1 || !n || *n < 1 || *n > kMostSteps || *t1 < *t0 || (*n == 1 && *t1 != *t0)) throw refuse();
  TimeSelection s;
  s.kind = TimeSelection::Kind::Values;
  s.t0 = *t0, s.t1 = *t1, s.count = *n;
  return s;
}

std::vector<std::size_t> TimeSelection::select(const std::vector<double>& times, const std::string& what) const {
  std::vector<std::size_t> out;
  const std::size_t n = times.size();
  if (n == 0) throw InputError(what + ": the series has no steps");
  switch (kind) {
    case Kind::All:
      for (std::size_t i = 0; i < n; ++i) out.push_back(i);
      break;
    case Kind::Indices:
      if (std::size_t(last) >= n) {
        throw InputError(what + ": --time " + text() + " asks for step " + std::to_string(last) +
                         ", but the series has " + std::to_string(n) + " steps (0.." + std::to_string(n - 1) + ")");
      }
      for (long long i = first; i <= last; i += stride) out.push_back(std::size_t(i));
      break;
    case Kind::Values: {
      // Out of range beyond a part in a million of the series' span is an error; within it, the end step.
      const double span = times.back() - times.front(), slack = 1e-6 * std::max(span, 1e-300);
      if (t0 < times.front() - slack || t1 > times.back() + slack) {
        throw InputError(what + ": --time-values " + text() + " lies outside the series' times " +
                         format_real(times.front()) + " to " + format_real(times.back()));
      }
      for (long long i = 0; i < count; ++i) {
        const double t = count == 1 ? t0 : t0 + (t1 - t0) * double(i) / double(count - 1);
        // The step nearest t (the earlier one on a tie).
        const auto above = std::lower_bound(times.begin(), times.end(), t);
        std::size_t k = std::size_t(above - times.begin());
        if (k == n || (k > 0 && t - times[k - 1] <= times[k] - t)) k = k == 0 ? 0 : k - 1;
        out.push_back(k);
      }
      break;
    }
  }
  if (from > 0)
    out.erase(out.begin(), out.begin() + std::ptrdiff_t(std::min<std::size_t>(std::size_t(from), out.size())));
  if (out.empty()) throw InputError(what + ": no step is left of the selection from its step " + std::to_string(from));
  return out;
}

}  // namespace pvr
