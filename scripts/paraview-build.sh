#!/usr/bin/env bash
# Build the vtkDeferred ParaView plugin (ParaView/) against Debian 12's
# ParaView 5.11 into build/paraview:
#
#   bash scripts/paraview-build.sh [--no-test-build]
#   VTKDEFERRED_PARAVIEW_JOBS=1 bash scripts/paraview-build.sh   (parallel jobs, default 2)
#
# 1. scripts/paraview-prefix.sh --no-verify: installs what is missing
#    (paraview, paraview-dev, Qt5 dev, mpi; never python3-paraview), extracts
#    python3-paraview and builds the shadow prefix under build/paraview-prefix.
# 2. Configures ParaView/ (a second build of Module/ against ParaView's VTK 9.2,
#    the view DeferredRenderView, and, unless --no-test-build, the module's
#    injection-point test against VTK 9.2 plus the ctest cases) and builds it.
# The plugin: build/paraview/lib/paraview-5.11/plugins/vtkDeferred/vtkDeferred.so;
# run it with scripts/vtkdeferred-pvbatch. Tests: ctest --test-dir build/paraview.
# Nothing outside build/ changes (apart from the packages of step 1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${VTKDEFERRED_PARAVIEW_JOBS:-2}"
testing=ON
for arg in "$@"; do
  case "$arg" in
    --no-test-build) testing=OFF ;;
    -h|--help) sed -n '2,17p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) echo "paraview-build: unknown argument $arg" >&2; exit 2 ;;
  esac
done

prefix_out="$(bash "$root/scripts/paraview-prefix.sh" --no-verify)"
echo "$prefix_out" | grep -v '^ParaView_DIR=\|^PYTHONPATH=\|^#' || true
paraview_dir="$(echo "$prefix_out" | sed -n 's/^ParaView_DIR=//p')"
if [ -z "$paraview_dir" ] || [ ! -d "$paraview_dir" ]; then
  echo "paraview-build: scripts/paraview-prefix.sh gave no ParaView_DIR" >&2
  exit 1
fi

build="$root/build/paraview"
generator=()
if [ ! -e "$build/CMakeCache.txt" ] && command -v ninja > /dev/null; then generator=(-G Ninja); fi
cmake -S "$root/ParaView" -B "$build" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Release \
  -DParaView_DIR="$paraview_dir" \
  -DVTKDEFERRED_PARAVIEW_TESTING="$testing"
cmake --build "$build" -j"$jobs"

plugin="$build/lib/paraview-5.11/plugins/vtkDeferred/vtkDeferred.so"
[ -e "$plugin" ] || { echo "paraview-build: $plugin was not built" >&2; exit 1; }
echo "paraview-build: plugin $plugin"
echo "paraview-build: PV_PLUGIN_PATH=$(dirname "$(dirname "$plugin")")"
echo "paraview-build: run: scripts/vtkdeferred-pvbatch script.py"
