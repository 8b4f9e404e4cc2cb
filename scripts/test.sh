#!/usr/bin/env bash
# Set up and build, then run every test (C++ image and numeric tests, Python,
# the downstream find_package project) with ctest under a virtual X server;
# then install what the ParaView plugin needs, build it (scripts/paraview-build.sh,
# VTKDEFERRED_PARAVIEW_JOBS jobs, default 2) and run its ctest cases (pvbatch
# and pvpython under MPI, one at a time: the 4-rank cases oversubscribe).
# Arguments go to both ctest runs. The exit code is the first failing ctest's
# (the plugin's tests run even when the module's fail).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
# -noreset: by default Xvfb resets itself whenever its last client leaves,
# and refuses connections while it does, so a test that closed its last
# window and opens the next one now and then died with "bad X server
# connection" (12 of 60 runs of TestMotionBlurStatic; 0 of 60 with it).
xvfb=(xvfb-run -a -s "-screen 0 1920x1080x24 -noreset")
status=0
# Debian's VTK draws in GLX windows only (TestRenderWindowSystem checks it).
(cd build && VTKDEFERRED_EXPECTED_WINDOW=vtkXOpenGLRenderWindow \
  "${xvfb[@]}" ctest -j2 --output-on-failure "$@") || status=$?

bash scripts/paraview-build.sh
paraview_status=0
"${xvfb[@]}" ctest --test-dir build/paraview --output-on-failure "$@" || paraview_status=$?
if [ "$status" -eq 0 ]; then status=$paraview_status; fi
exit "$status"
