#!/usr/bin/env bash
# Print the exports that make the build tree usable from Python and C++:
#   eval "$(bash scripts/env.sh)"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
pydir="$(find "$build/lib" -maxdepth 3 -type d -name vtkdeferred -printf '%h\n' 2>/dev/null | head -n 1)"
echo "export PYTHONPATH=\"${pydir:-$build/lib/python3/dist-packages}\${PYTHONPATH:+:\$PYTHONPATH}\""
echo "export LD_LIBRARY_PATH=\"$build/lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\""
echo "export CMAKE_PREFIX_PATH=\"$build\${CMAKE_PREFIX_PATH:+:\$CMAKE_PREFIX_PATH}\""
echo "export PATH=\"$build/bin:\$PATH\""
echo "# Python: use /usr/bin/python3 (Debian's vtkmodules live there)."
