#pragma once
// pvrd (section 7.2.2, Figure 40): waits on a port, forks a session process
// per connection, and ends every session (and the MPI jobs they started) when
// it is told to stop. It never reads a client's bytes itself, so no client can
// take it down; it only accepts, forks, counts and reaps.
#include "pvr/session/daemon_config.hpp"

namespace pvr {

// Runs until SIGTERM, SIGINT or SIGHUP. Prints "pvrd: listening on HOST:PORT"
// on stdout once it is ready (scripts read the port from it when it was 0).
int run_daemon(const DaemonConfig& config);

}  // namespace pvr
