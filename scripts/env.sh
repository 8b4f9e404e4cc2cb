#!/usr/bin/env bash
# Print the exports that make vtkDeferred usable from a shell:
#   eval "$(bash scripts/env.sh)"             the build tree against Debian's VTK 9.1
#                                             (Python, C++, the ParaView plugin)
#   eval "$(bash scripts/env.sh --vtk 9.7)"   the module installed against VTK 9.7 by
#                                             scripts/test-vtk.sh (C++ only)
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
if [ "${1:-}" = "--vtk" ]; then
  version="${2:-}"
  install="$build/vtk-$version/install"
  cache="$build/vtk-$version/build/CMakeCache.txt"
  if [ -z "$version" ] || [ ! -d "$install" ] || [ ! -f "$cache" ]; then
    echo "echo 'env.sh: no vtkDeferred installed against VTK ${version:-?}: run bash scripts/test-vtk.sh first' >&2; false"
    exit 1
  fi
  vtk_dir="$(sed -n 's/^VTK_DIR:[A-Z]*=//p' "$cache")"
  vtk_prefix="$(cd "$vtk_dir/../../.." && pwd)"
  echo "export CMAKE_PREFIX_PATH=\"$install:$vtk_prefix\${CMAKE_PREFIX_PATH:+:\$CMAKE_PREFIX_PATH}\""
  echo "export LD_LIBRARY_PATH=\"$install/lib:$vtk_prefix/lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\""
  echo "export PATH=\"$install/bin:\$PATH\""
  echo "# VTK $version ($vtk_prefix) has no Python wrapping: C++ only. Without DISPLAY it"
  echo "# falls back to EGL or OSMesa; VTK_DEFAULT_OPENGL_WINDOW=vtkOSOpenGLRenderWindow"
  echo "# (or vtkEGLRenderWindow) picks one without trying X first."
  exit 0
elif [ -n "${1:-}" ]; then
  echo "echo 'env.sh: unknown argument $1 (none, or --vtk VERSION)' >&2; false"
  exit 2
fi
pydir="$(find "$build/lib" -maxdepth 3 -type d -name vtkdeferred -printf '%h\n' 2>/dev/null | head -n 1)"
echo "export PYTHONPATH=\"${pydir:-$build/lib/python3/dist-packages}\${PYTHONPATH:+:\$PYTHONPATH}\""
echo "export LD_LIBRARY_PATH=\"$build/lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\""
echo "export CMAKE_PREFIX_PATH=\"$build\${CMAKE_PREFIX_PATH:+:\$CMAKE_PREFIX_PATH}\""
# The ParaView plugin's folder (LoadDistributedPlugin('vtkDeferred') finds it)
# and scripts/ for vtkdeferred-pvbatch / vtkdeferred-pvpython; ParaView's own
# Python modules stay off PYTHONPATH (only the wrappers use them).
echo "export PV_PLUGIN_PATH=\"$build/paraview/lib/paraview-5.11/plugins\${PV_PLUGIN_PATH:+:\$PV_PLUGIN_PATH}\""
echo "export PATH=\"$build/bin:$root/scripts:\$PATH\""
echo "# Python: use /usr/bin/python3 (Debian's vtkmodules live there)."
