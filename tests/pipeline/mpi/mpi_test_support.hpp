#pragma once
// Running pvr under mpirun from a test: oversubscribed ranks on this machine,
// root allowed, a hard time limit so a hang fails instead of blocking CI.
#include <cstdlib>
#include <string>

#include "test_support.hpp"

namespace pvr::test {

// mpirun -np P pvr ARGS, killed after `seconds`.
inline CommandResult run_mpi_pvr(int ranks, const std::string& args, int seconds = 120) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  return run_command("timeout -k 5 " + std::to_string(seconds) + " mpirun --oversubscribe -np " +
                     std::to_string(ranks) + " " + PVR_EXECUTABLE + " " + args);
}

}  // namespace pvr::test
