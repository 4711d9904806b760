#pragma once
// `pvr serve --connect HOST:PORT`: the PVR renderer of section 7.2.2, started
// by a pvrd session (`mpirun -np N pvr serve ...`). Rank 0, the master,
// connects back to the session and takes its commands (SET, RENDER, STATUS,
// PERF, CLOSE); the collector sends the frames there as IMAGE messages. With
// one rank the master renders alone and sends the frames itself.
#include "pvr/net/socket.hpp"

namespace pvr {

// Call on every rank (after MPI_Init when launched by mpirun). Returns the
// exit code. A bad request is answered with ERROR and serving goes on; a
// failure after the other ranks were told to work ends the whole job.
int run_renderer_service(const Endpoint& session);

}  // namespace pvr
