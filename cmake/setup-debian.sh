#!/usr/bin/env bash
# Installs the Debian packages MorphoMap needs to build, test and run its examples.
# Idempotent and quick: when every package is already installed it touches nothing
# (no apt-get update). Works as root, or through sudo for a normal user.
set -euo pipefail

packages=(
  g++ cmake make ninja-build ccache pkg-config
  libboost-dev libboost-filesystem-dev libboost-graph-dev   # Boost.DLL, Boost.Graph
  nlohmann-json3-dev libglm-dev libopenmesh-dev libpugixml-dev libcli11-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev                 # tests and benchmarks
  libcgal-dev                                                # tests and benchmarks only (the oracle)
  libosmesa6-dev libgl-dev libpng-dev libgif-dev             # morphomap render (offscreen OpenGL, PNG, GIF)
  zlib1g-dev                                                 # compressed VTK series
  libvalijson-dev                                            # the model file's JSON Schema (header-only)
  libsqlite3-dev                                             # the library of process lines (one SQLite file)
  nodejs chromium                                            # the studio: its front end's build, the browser tests
  clang                                                      # the snippets' syntax check (clang++ -fsyntax-only, as clangd)
  doxygen                                                    # the SDK's API reference (target api_reference)
  slurm-wlm slurmctld slurmd slurm-client munge              # the sweep's Slurm test: a one-node cluster it starts itself
  python3-dev pybind11-dev python3-numpy                     # import morphomap (host/python, docs/python.md)
  python3-matplotlib                                         # examples/python: the threshold sweep's plot
  blender                                                    # the module inside Blender (test python_in_blender)
  clang-14 libfuzzer-14-dev libclang-rt-14-dev               # the sanitized tree and fuzz targets (build-asan/)
)
# npm: Debian's package, unless the nodejs installed already brings its own (NodeSource's nodejs
# provides npm and conflicts with Debian's npm package, so asking for both would fail).
command -v npm >/dev/null || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "MorphoMap set-up: installing ${missing[*]}" >&2
if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "MorphoMap set-up: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
