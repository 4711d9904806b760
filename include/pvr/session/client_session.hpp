#pragma once
// One pvrsh connection, served in a process pvrd forked for it (section
// 7.2.2's "handling process"): it authenticates the client, keeps the
// session's settings, starts the renderer at the first RENDER (when the
// cluster configuration, hence the rank count, is known), restarts it when
// the rank count changes, and relays commands, replies and images. A RENDER's
// reply is held until all its images have been relayed.
#include <string>

#include "pvr/net/socket.hpp"
#include "pvr/session/daemon_config.hpp"

namespace pvr {

// Serves the client until it says BYE or goes away. Never throws.
void serve_client(Socket client, const DaemonConfig& config, const std::string& token, int session_number);

}  // namespace pvr
