// pvr: the renderer's command line. Starts MPI when mpirun started it, parses,
// runs the chosen subcommand (src/commands/) and reports its errors.
#include <cstdio>
#include <new>

#include <mpi.h>
#include <omp.h>

#include <CLI/CLI.hpp>

#include "pvr/commands/command.hpp"
#include "pvr/core/error.hpp"
#include "pvr/core/memory_limit.hpp"

int main(int argc, char** argv) {
  pvr::CommandLine line;
  int rank = 0;
  const bool mpi = pvr::launched_by_mpi();
  if (mpi) {
    MPI_Init(&argc, &argv);
    MPI_Comm_size(MPI_COMM_WORLD, &line.world);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    // Ranks sharing a node share its cores, unless OMP_NUM_THREADS says otherwise.
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    if (!std::getenv("OMP_NUM_THREADS") && local)
      omp_set_num_threads(std::max(1, omp_get_num_procs() / std::max(1, std::atoi(local))));
  }
  const auto finish = [&](int code) {
    if (mpi) MPI_Finalize();
    return code;
  };
  // Argument errors are found by every rank alike; rank 0 speaks for all.
  const auto fail = [&](const std::string& message, int code) {
    if (rank == 0) std::fprintf(stderr, "pvr: %s\n", message.c_str());
    return finish(code);
  };

  CLI::App app{"PVR: parallel volume renderer", "pvr"};  // named: arguments come as a vector, not argv
  app.require_subcommand(1);
  app.fallthrough();  // --max-memory may come after the subcommand, as users write it
  std::string max_memory;
  app.add_option("--max-memory", max_memory,
                 "Largest volume, mesh, height field or image to allocate, e.g. 8G (default: this machine's memory)");
  std::vector<std::unique_ptr<pvr::Command>> commands;
  commands.push_back(pvr::add_render_command(app));
  commands.push_back(pvr::add_tin_command(app));
  commands.push_back(pvr::add_serve_command(app));
  commands.push_back(pvr::add_compare_command(app));
  commands.push_back(pvr::add_info_command(app));

  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    line.clusters = pvr::take_cluster_arguments(args);  // before CLI11: the pairs' order matters
    std::reverse(args.begin(), args.end());             // CLI11 takes a reversed vector
    app.parse(args);
    if (!max_memory.empty()) pvr::set_memory_limit(pvr::parse_memory_size(max_memory, "--max-memory"));
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return finish(rank == 0 ? app.exit(e) : 0);
    return fail(e.what(), 2);
  } catch (const pvr::InputError& e) {
    return fail(e.what(), 2);
  }

  try {
    for (const auto& command : commands)
      if (command->chosen()) return finish(command->run(line));
    return fail("no subcommand", 2);
  } catch (const pvr::InputError& e) {
    return fail(e.what(), 2);
  } catch (const std::bad_alloc&) {
    return fail("out of memory: the data or the images do not fit in this machine's memory (" +
                    pvr::format_bytes(double(pvr::memory_limit())) +
                    "); --max-memory refuses them before they are read",
                1);
  } catch (const std::exception& e) {
    return fail(std::string("error: ") + e.what(), 1);
  }
}
