// pvrd: the PVR daemon. Parsing only; the work is in libpvr (session/daemon).
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"
#include "pvr/core/strings.hpp"
#include "pvr/session/daemon.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pvrd: serves pvrsh sessions; each one drives an MPI renderer (mpirun -np N pvr serve)"};
  pvr::DaemonConfig config;
  std::string listen = config.listen.text(), mpirun = "mpirun";
  app.add_option("--listen", listen, "HOST:PORT to listen on (port 0: any free port, printed on stdout)")
      ->capture_default_str();
  app.add_option("--token-file", config.token_path,
                 "Shared secret, mode 0600 (default ~/.pvr/token, created if absent)");
  app.add_option("--max-sessions", config.max_sessions, "Sessions served at once")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--mpirun", mpirun, "Launcher and its options, e.g. \"mpirun --oversubscribe\"")
      ->capture_default_str();
  app.add_option("--np", config.np, "Renderer ranks when a session does not say")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-memory", config.max_memory,
                 "Memory limit of pvrd and each renderer rank, e.g. 8G (default: the machine's memory)");
  app.add_option("--pvr", config.pvr, "The renderer binary (default: pvr beside pvrd)");
  app.add_option("--handshake-timeout", config.handshake_timeout_ms, "Milliseconds a client has for HELLO and AUTH")
      ->check(CLI::Range(100, 600000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    config.listen = pvr::parse_endpoint(listen);
    config.mpirun.clear();
    for (const std::string& word : pvr::split(mpirun, ' ')) {
      if (!word.empty()) config.mpirun.push_back(word);
    }
    if (config.mpirun.empty()) throw pvr::InputError("--mpirun: empty launcher");
    if (!config.max_memory.empty()) pvr::set_memory_limit(pvr::parse_memory_size(config.max_memory, "--max-memory"));
    if (config.pvr.empty()) {
      config.pvr = (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "pvr").string();
    }
    return pvr::run_daemon(config);
  } catch (const pvr::InputError& e) {
    std::fprintf(stderr, "pvrd: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvrd: error: %s\n", e.what());
    return 1;
  }
}
