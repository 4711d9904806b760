#pragma once
// Running pvr under mpirun from a test: oversubscribed ranks on this machine,
// root allowed, a hard time limit so a hang fails instead of blocking CI.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pvr::test {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

inline CommandResult run_command(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

// mpirun -np P pvr ARGS, killed after `seconds`.
inline CommandResult run_mpi_pvr(int ranks, const std::string& args, int seconds = 120) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  ::setenv("OMP_NUM_THREADS", "1", 1);
  return run_command("timeout -k 5 " + std::to_string(seconds) + " mpirun --oversubscribe -np " + std::to_string(ranks) +
                     " " + PVR_EXECUTABLE + " " + args);
}

}  // namespace pvr::test
