#!/usr/bin/env bash
# Build and test vtkDeferred against another VTK, headless: no X server.
#
#   bash scripts/test-vtk.sh [PREFIX or TARBALL]
#
# The default is VTK 9.7.0's install prefix tarball in ../shared/vtk. With a
# tarball it is extracted under build/ (once; again when the tarball
# changes). Then, in build/vtk-X.Y/ (X.Y the VTK's version):
# 1. configures and builds the module, its C++ tests, the examples and the
#    CLI against that VTK into build/vtk-X.Y/build (the parts a VTK lacks are
#    left out, one line each);
# 2. runs ctest with DISPLAY unset and no Xvfb twice: through OSMesa
#    (VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow) and through Mesa's
#    EGL (vtkEGLRenderWindow), both llvmpipe; TestRenderWindowSystem proves
#    which window each run drew in (VTKDEFERRED_EXPECTED_WINDOW);
# 3. installs the module into build/vtk-X.Y/install, where
#    eval "$(bash scripts/env.sh --vtk X.Y)" finds it;
# 4. makes a VTK that has only the module's dependencies
#    (scripts/vtk-minimal-prefix.py), configures the project against it
#    (every other part left out, one line each), builds and installs the
#    library, and builds and runs the downstream project against that.
# Arguments after the prefix go to both ctest runs. Exit code: the first
# failure's. Run times of each step are printed at the end.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
source="${1:-$root/../shared/vtk/vtk-9.7.0-linux-x86_64.tar.xz}"
# Nothing there: say so (and, with no argument, what to pass) before
# installing anything.
if [ ! -e "$source" ]; then
  if [ $# -eq 0 ]; then
    echo "test-vtk: no argument, and no VTK 9.7 tarball beside the clone ($source)." >&2
    echo "test-vtk: pass a VTK install prefix (a folder with lib/cmake/vtk-X.Y) or its" \
      "tarball, e.g. bash scripts/test-vtk.sh /path/to/vtk-9.7.0-linux-x86_64.tar.xz" >&2
  else
    echo "test-vtk: no VTK prefix or tarball at $source" >&2
  fi
  exit 2
fi
shift $(( $# > 0 ? 1 : 0 ))
jobs="$(nproc)"

# What the headless windows and the build need from Debian (OSMesa, Mesa's
# EGL and its software driver, X's headers for VTK's own package, Embree for
# the reference occlusion, GLM for the module).
bash scripts/install-packages.sh cmake g++ make xz-utils libosmesa6 libegl1 libegl-mesa0 \
  libgl1-mesa-dri libx11-dev libglm-dev libembree-dev

started=$SECONDS
declare -a times=()
step() { times+=("$1: $((SECONDS - started)) s"); started=$SECONDS; }

# The VTK prefix: a folder, or a tarball extracted under build/.
if [ -d "$source" ]; then
  prefix="$(cd "$source" && pwd)"
elif [ -f "$source" ]; then
  name="$(basename "$source")"
  name="${name%.tar.*}"
  extract="$root/build/vtk-prefixes"
  stamp="$extract/$name.stamp"
  signature="$(stat -c '%s %Y' "$source") $source"
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$signature" ]; then
    echo "test-vtk: extracting $source into $extract"
    rm -rf "$extract/$name.tmp" && mkdir -p "$extract/$name.tmp"
    tar -xf "$source" -C "$extract/$name.tmp"
    top="$(find "$extract/$name.tmp" -mindepth 1 -maxdepth 1 -type d)"
    [ "$(echo "$top" | wc -l)" -eq 1 ] || { echo "test-vtk: $source has no single top folder" >&2; exit 1; }
    rm -rf "$extract/${top##*/}"
    mv "$top" "$extract/"
    rmdir "$extract/$name.tmp"
    echo "${top##*/}" > "$extract/$name.top"
    echo "$signature" > "$stamp"
  fi
  prefix="$extract/$(cat "$extract/$name.top")"
else
  echo "test-vtk: no VTK prefix or tarball at $source" >&2
  exit 2
fi
vtk_dir="$(find "$prefix" -maxdepth 4 -path '*/cmake/vtk-*' -type d -name 'vtk-*' | head -n 1)"
[ -n "$vtk_dir" ] || { echo "test-vtk: no lib/cmake/vtk-* in $prefix" >&2; exit 2; }
version="${vtk_dir##*/vtk-}"
work="$root/build/vtk-$version"
echo "test-vtk: VTK $version from $prefix; work in $work"
step "prefix"

# 1. Build against it.
cmake -S . -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DVTK_DIR="$vtk_dir" \
  -DCMAKE_INSTALL_PREFIX="$work/install" | grep -E '^-- vtkDeferred|Error|error' || true
cmake --build "$work/build" -j"$jobs"
step "build"

# 2. The suite through OSMesa, then through EGL, with no display at all.
status=0
for window in vtkOSOpenGLRenderWindow vtkEGLRenderWindow; do
  echo "test-vtk: ctest against VTK $version through $window (DISPLAY unset, no Xvfb)"
  run_status=0
  (cd "$work/build" && env -u DISPLAY -u WAYLAND_DISPLAY VTK_DEFAULT_OPENGL_WINDOW="$window" \
     VTKDEFERRED_EXPECTED_WINDOW="$window" ctest -j"$jobs" --output-on-failure "$@") ||
    run_status=$?
  [ "$status" -ne 0 ] || status=$run_status
  step "ctest $window"
done

# 3. Installed where scripts/env.sh --vtk finds it.
cmake --install "$work/build" > /dev/null
echo "test-vtk: installed into $work/install (eval \"\$(bash scripts/env.sh --vtk $version)\")"
step "install"

# 4. A VTK with only the module's dependencies: the library alone builds, and
# a downstream project builds and runs against it.
minimal="$work/minimal"
modules="$(awk '/^[A-Z_]+$/ { section = $1; next }
  section == "DEPENDS" || section == "PRIVATE_DEPENDS" { print $1 }' Module/vtk.module | tr '\n' ' ')"
/usr/bin/env python3 scripts/vtk-minimal-prefix.py "$prefix" "$minimal/prefix" $modules
minimal_vtk_dir="$minimal/prefix/${vtk_dir#"$prefix"/}"
minimal_status=0
{
  cmake -S . -B "$minimal/build" -DCMAKE_BUILD_TYPE=Release -DVTK_DIR="$minimal_vtk_dir" \
    > "$minimal/configure.log" 2>&1 &&
    grep '^-- vtkDeferred' "$minimal/configure.log" &&
    cmake --build "$minimal/build" -j"$jobs" > "$minimal/build.log" 2>&1 &&
    env -u DISPLAY VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow \
      cmake -DBUILD_TREE="$minimal/build" -DPROJECT_SOURCE="$root/Testing/Downstream/project" \
        -DWORK="$minimal/downstream" -DEXAMPLES_DIR="$root/Examples" -DVTK_DIR="$minimal_vtk_dir" \
        -P Testing/Downstream/RunDownstream.cmake > "$minimal/downstream.log" 2>&1 &&
    grep -E 'downstream project|centre albedo|fog stage' "$minimal/downstream.log"
} || minimal_status=$?
if [ "$minimal_status" -ne 0 ]; then
  echo "test-vtk: FAILED: the module against a VTK with only its dependencies (logs in $minimal)"
  tail -n 30 "$minimal"/*.log 2>/dev/null || true
  [ "$status" -ne 0 ] || status=$minimal_status
else
  echo "test-vtk: ok: the library and a downstream project against a VTK with only $modules"
fi
step "minimal VTK"

printf 'test-vtk: %s\n' "${times[@]}"
exit "$status"
