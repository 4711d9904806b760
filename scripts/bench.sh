#!/usr/bin/env bash
# Benchmarks: scripts/bench.sh SUITE [--quick]
#   regular   PARC vs naive (Figure 12), the speed/accuracy table, memory
#   pipeline  per-rank balance (Figures 5/6), rotations through the MPI pipeline (13/14)
#   session   pvrd/pvrsh: round-trip latency, image throughput with and without RLE, :s tin, the GUI drag latency
#   tin       Greedy-Cuts weak/strong vs the greedy-insertion baseline and pydelatin (Table 1)
#   compare REV  one case of each suite, REV's build against this tree's, interleaved
#   irregular the sweep-plane caster: Blunt Fin and combustor knobs vs the reference, Figures 19/20,
#             time against image and mesh size, lock-step on a disparate mesh
#   peers     pvr against VTK 9.7.1's volume mappers, side by side: fixed-point ray casting (neghip,
#             gen:blobs:512), Bunyk, projected tetrahedra and ZSweep (Blunt Fin, combustor)
#   scaling   cost per unit of work: the regular caster on gen:blobs 128^3..512x512x1024 (ns a sample),
#             the sweep on refined tori and the Blunt Fin at strides 4, 2, 1 (ns a stretch)
#   vtk-xml   reading VTK XML files (.vti .pvti .vtu .pvtu) against VTK 9.7.1's readers, side by side
#   irregular-mpi  meshes through the MPI pipeline: balance (vertices vs work), stencils, memory per
#             rank, frames in flight, and ParaView (mpirun pvbatch, installed here) side by side
#   time      time series through the pipeline: frame interval with no caching rank, cache,1 and
#             cache,2 against render alone and read alone (cold page cache), and ParaView's .pvd playback
#   all       every suite above but compare, one after another (what docs/performance.md quotes),
#             each with the load average at its start and its duration
# CSV files and PNG plots go to docs/bench/; docs/performance.md discusses them, and
# scripts/report_tables.py prints its tables from the CSV files.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
suite=${1:-}
shift || true

# VTK 9.7.1 from PyPI in the benchmarks' own virtual environment ($venv): the peer, and the series' writer.
vtk_venv() {
  venv="$build/bench-venv"
  if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import vtk" 2>/dev/null; then
    (python3 -m venv "$venv" && "$venv/bin/pip" install -q vtk==9.7.1 numpy) >/dev/null 2>&1 ||
      { echo "bench: VTK 9.7.1 could not be installed from PyPI" >&2; exit 1; }
  fi
}

# Debian's ParaView (pvbatch with MPI and IceT) under Xvfb, installed for the benchmark only.
paraview_peer() {
  if ! command -v pvbatch >/dev/null || ! command -v xvfb-run >/dev/null; then
    if [ "$(id -u)" -eq 0 ]; then
      DEBIAN_FRONTEND=noninteractive apt-get install -y -q paraview xvfb >/dev/null ||
        echo "bench: ParaView could not be installed; its rows are left out" >&2
    else
      echo "bench: pvbatch missing (apt-get install paraview xvfb as root); its rows are left out" >&2
    fi
  fi
}

case "$suite" in
  all)
    for each in regular peers scaling irregular irregular-mpi pipeline session tin vtk-xml time; do
      start=$(date +%s)
      echo "bench all: $each, $(date -u +%FT%TZ), load $(cut -d' ' -f1-3 /proc/loadavg)"
      "$0" "$each" "$@"
      echo "bench all: $each took $(( $(date +%s) - start )) s"
    done
    ;;
  regular)
    "$root/scripts/build.sh"
    out=$root/docs/bench
    "$build/bin/pvr-bench" --out-dir "$out" --data "$root/../shared/data" --source "$root" "$@"
    /usr/bin/python3 "$root/scripts/plot_bench.py" regular "$out"
    ;;
  pipeline)
    "$root/scripts/build.sh"
    PVR="$build/bin/pvr" /usr/bin/python3 "$root/scripts/bench_pipeline.py" "$root/docs/bench" "$@"
    ;;
  session)
    "$root/scripts/build.sh"
    out=$root/docs/bench
    work=$(mktemp -d)
    trap 'kill "$pvrd" 2>/dev/null || true; rm -rf "$work"' EXIT
    (umask 077 && head -c 16 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$work/token")
    launcher=(mpirun --oversubscribe)
    [ "$(id -u)" -eq 0 ] && launcher+=(--allow-run-as-root)
    OMP_NUM_THREADS=1 "$build/bin/pvrd" --listen 127.0.0.1:0 --token-file "$work/token" \
      --mpirun "${launcher[*]}" > "$work/pvrd.out" 2> "$work/pvrd.log" &
    pvrd=$!
    for _ in $(seq 100); do grep -q listening "$work/pvrd.out" 2>/dev/null && break; sleep 0.1; done
    port=$(sed -n 's/.*listening on .*:\([0-9]*\)$/\1/p' "$work/pvrd.out")
    PVR_TOKEN_FILE="$work/token" "$build/bin/pvrsh" -nogui "$root/scripts/bench_session.tcl" "127.0.0.1:$port" \
      "$root/../shared/data" "$root" "$out/session.csv" "$@"
    # The GUI's drag-to-frame latency, under Xvfb.
    xvfb-run -a -s "-screen 0 1280x1024x24" wish8.6 "$root/scripts/bench_interactive.tcl" "127.0.0.1:$port" \
      "$work/token" "$root/../shared/data" "$root" "$out/session_interactive.csv"
    /usr/bin/python3 "$root/scripts/plot_bench.py" session "$out"
    ;;
  tin)
    "$root/scripts/build.sh"
    out=$root/docs/bench
    # pydelatin (PyPI) side by side when it installs into a virtual environment.
    venv="$build/bench-venv"
    if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pydelatin" 2>/dev/null; then
      (python3 -m venv "$venv" && "$venv/bin/pip" install -q pydelatin) >/dev/null 2>&1 ||
        echo "bench: pydelatin could not be installed; its rows are left out" >&2
    fi
    /usr/bin/python3 "$root/scripts/bench_tin.py" "$build/bin/pvr" "$root/../shared/data/terrain" "$out" \
      "$venv/bin/python" "$@"
    ;;
  compare)
    # scripts/bench.sh compare REV: REV built in build-compare/ (a git worktree), against this tree's build.
    rev=${1:?usage: scripts/bench.sh compare REV}
    "$root/scripts/build.sh"
    old=$root/build-compare
    git -C "$root" worktree remove --force "$old" 2>/dev/null || rm -rf "$old"
    git -C "$root" worktree add --detach "$old" "$rev" >/dev/null
    cmake -S "$old" -B "$old/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
    cmake --build "$old/build" --parallel "$(nproc)" --target pvr_cli
    /usr/bin/python3 "$root/scripts/bench_compare.py" "$old/build/bin/pvr" "$build/bin/pvr"
    git -C "$root" worktree remove --force "$old"
    ;;
  irregular)
    "$root/scripts/build.sh"
    /usr/bin/python3 "$root/scripts/bench_irregular.py" "$build/bin/pvr" "$root/../shared/data" "$root/docs/bench" "$@"
    ;;
  irregular-mpi)
    "$root/scripts/build.sh"
    # The peer: Debian's ParaView (pvbatch with MPI and IceT) under Xvfb, installed for the benchmark only.
    paraview_peer
    /usr/bin/python3 "$root/scripts/bench_irregular_mpi.py" "$build/bin/pvr" "$root/../shared/data" "$root/docs/bench" "$@"
    ;;
  peers)
    "$root/scripts/build.sh"
    # The peer: VTK 9.7.1 from PyPI (its volume mappers render offscreen), in the benchmarks' own environment.
    vtk_venv
    /usr/bin/python3 "$root/scripts/bench_peers.py" "$build/bin/pvr" "$build/bin/pvr-bench" "$venv/bin/python" \
      "$root/../shared/data" "$root/docs/bench" "$@"
    ;;
  scaling)
    "$root/scripts/build.sh"
    /usr/bin/python3 "$root/scripts/bench_scaling.py" "$build/bin/pvr" "$root/../shared/data" "$root/docs/bench" "$@"
    ;;
  vtk-xml)
    "$root/scripts/build.sh"
    # The peer: VTK 9.7.1 from PyPI, in the benchmarks' own virtual environment.
    vtk_venv
    /usr/bin/python3 "$root/scripts/bench_vtk_xml.py" "$build/bin/pvr-load-bench" "$venv/bin/python" "$root/docs/bench" "$@"
    ;;
  time)
    "$root/scripts/build.sh"
    # VTK 9.7.1 writes the series (the benchmarks' own environment); ParaView plays it (Debian, installed here).
    vtk_venv
    paraview_peer
    /usr/bin/python3 "$root/scripts/bench_time.py" "$build/bin/pvr" "$build/bin/pvr-load-bench" "$venv/bin/python" \
      "$root/docs/bench" "$@"
    ;;
  *)
    echo "usage: scripts/bench.sh all|regular|pipeline|session|tin|irregular|irregular-mpi|peers|scaling|vtk-xml|time|compare REV [--quick]" >&2
    exit 2
    ;;
esac
