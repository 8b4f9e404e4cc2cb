#!/usr/bin/env bash
# Print the exports that make the build tree usable from Python and C++ (and
# the ParaView plugin from pvbatch/pvpython):
#   eval "$(bash scripts/env.sh)"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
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
