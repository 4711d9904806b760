#pragma once
// pvrd's settings (its command line), shared by the daemon and its sessions.
#include <chrono>
#include <string>
#include <vector>

#include "pvr/net/frame.hpp"
#include "pvr/net/socket.hpp"

namespace pvr {

// How often pvrd's loops wake when nothing arrives: often enough that a stop or
// a dead child is noticed at once by a person, rarely enough to cost nothing.
inline constexpr int kPollMilliseconds = 200;        // a session's loop, the renderer's start
inline constexpr int kAcceptPollMilliseconds = 500;  // the daemon's accept loop (also reaps sessions)
inline constexpr int kExitPollMilliseconds = 20;     // waiting for a process to end
inline constexpr int kRendererExitPolls = 50;        // after the master's connection ends: 5 s for mpirun to exit
inline constexpr int kRendererExitPollMilliseconds = 100;
inline constexpr auto kStopGrace = std::chrono::seconds(5);  // sessions' time to end before SIGKILL

struct DaemonConfig {
  Endpoint listen{"127.0.0.1", 7470};  // loopback unless told otherwise
  std::string token_path;              // empty: ~/.pvr/token
  int max_sessions = 16;
  std::vector<std::string> mpirun{"mpirun"};  // the launcher and its own options
  int np = 4;                                 // ranks when the session does not say
  std::string pvr;                            // the renderer binary (default: pvr beside pvrd)
  std::string max_memory;                     // --max-memory for pvrd and its renderers; empty: the machine's
  std::uint64_t payload_limit = kDefaultPayloadLimit;
  int handshake_timeout_ms = 10000;        // HELLO and AUTH must arrive within this
  int renderer_start_timeout_ms = 120000;  // mpirun must connect back within this
};

}  // namespace pvr
