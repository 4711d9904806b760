#!/usr/bin/env bash
# Installs exactly the Debian 12 packages PVR needs, skipping those present.
# Safe to run again and again; needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config   # toolchain
  libopenmpi-dev openmpi-bin                     # the MPI pipeline
  tcl8.6-dev tk8.6-dev                           # pvrsh
  libopenimageio-dev openimageio-tools           # PNG/EXR images, image comparison
  libglm-dev                                     # vector math
  libcgal-dev                                    # exact geometric predicates
  libtet1.5-dev tetgen                           # TetGen (library; the program builds test meshes)
  libgtest-dev                                   # tests
  libcli11-dev nlohmann-json3-dev                # command lines, JSON
  libpugixml-dev zlib1g-dev                      # VTK XML files: the XML, zlib-compressed arrays
  libhdf5-openmpi-dev                            # XDMF's heavy data (HDF5, MPI build)
  xvfb imagemagick                               # headless Tk tests, GUI screenshots
  clang libclang-rt-14-dev                       # the libFuzzer target of the frame parser
  clang-format-14                                # the house style (scripts/format.sh, the clang_format ctest)
  python3-matplotlib                             # benchmark plots
)

missing=()
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    continue
  fi
  missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: done"
