#include "pvr/core/memory_limit.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "pvr/core/error.hpp"

namespace pvr {
namespace {

std::atomic<std::uint64_t> g_limit{0};  // 0: machine_memory()

std::uint64_t rlimit_bytes(int resource) {
  rlimit r{};
  if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return UINT64_MAX;
  return std::uint64_t(r.rlim_cur);
}

}  // namespace

std::uint64_t machine_memory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  std::uint64_t bytes = pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : UINT64_MAX;
  bytes = std::min(bytes, rlimit_bytes(RLIMIT_AS));
  return std::min(bytes, rlimit_bytes(RLIMIT_DATA));
}

std::uint64_t memory_limit() {
  const std::uint64_t set = g_limit.load(std::memory_order_relaxed);
  return set ? set : machine_memory();
}

void set_memory_limit(std::uint64_t bytes) { g_limit.store(bytes, std::memory_order_relaxed); }

void require_memory(double bytes, const std::string& what) {
  const double limit = double(memory_limit());
  if (!(bytes <= limit)) {
    throw InputError(what + ": needs " + format_bytes(bytes) + ", more than the memory limit of " +
                     format_bytes(limit) + " (--max-memory)");
  }
}

std::uint64_t parse_memory_size(const std::string& text, const std::string& option) {
  const auto refuse = [&] {
    return InputError(option + ": expected a size such as 4G, 512M or 1000000 (bytes), at least 1M, but got \"" + text +
                      "\"");
  };
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(number) || number <= 0) throw refuse();
  std::string unit(end);
  for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  else throw refuse();
  const double bytes = number * scale;
  if (bytes < 1024.0 * 1024 || bytes > 1e18) throw refuse();
  return std::uint64_t(bytes);
}

std::string format_bytes(double bytes) {
  static const char* const units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  double v = bytes;
  while (v >= 1024.0 && u < 6) {
    v /= 1024.0;
    ++u;
  }
  char out[48];
  if (u == 0) std::snprintf(out, sizeof out, "%.0f bytes", v);
  else std::snprintf(out, sizeof out, v < 10 ? "%.1f %s" : "%.0f %s", v, units[u]);
  return out;
}

}  // namespace pvr
