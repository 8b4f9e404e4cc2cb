#!/usr/bin/env bash
# Install the Debian 12 packages vtkDeferred needs (only those missing, so it
# is quick and idempotent), then configure and build into build/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  cmake g++ make pkg-config
  libvtk9-dev vtk9 python3-vtk9 python3-dev python3-numpy
  libglm-dev libosmesa6-dev libembree-dev libgtest-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri libglx-mesa0
)
bash scripts/install-packages.sh "${packages[@]}"

# /usr/bin/python3 is the Python that Debian's vtkmodules belong to (another
# python3 may come first on PATH).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build build -j"$(nproc)"
