#pragma once
// The memory limit (--max-memory): a volume, mesh, height field or image that
// would not fit is refused before it is allocated, with a message naming what
// asked for it, instead of the allocator's std::bad_alloc (or the OOM killer)
// minutes later. The limit is the process's; each rank sets its own.
#include <cstdint>
#include <string>

namespace pvr {

// What this process may use: physical memory, or a lower RLIMIT_AS / RLIMIT_DATA.
std::uint64_t machine_memory();
// The limit set by set_memory_limit, else machine_memory().
std::uint64_t memory_limit();
// 0 restores the default (machine_memory()).
void set_memory_limit(std::uint64_t bytes);

// Throws InputError "WHAT: needs N GiB, more than the memory limit of L GiB
// (--max-memory)" when `bytes` exceeds the limit. A double, so products of
// hostile sizes cannot wrap around.
void require_memory(double bytes, const std::string& what);

// "4G", "512M", "1.5GiB", "64k", "1000000" (bytes; K/M/G/T are powers of 1024);
// throws InputError naming `option` for anything else, or for less than 1 MiB.
std::uint64_t parse_memory_size(const std::string& text, const std::string& option);

// "4.0 GiB", "512 MiB", "12 KiB", "100 bytes"
std::string format_bytes(double bytes);

}  // namespace pvr
