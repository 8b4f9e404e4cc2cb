#!/usr/bin/env bash
# Set up and build, then run every test (C++ image and numeric tests, Python,
# the downstream find_package project) with ctest under a virtual X server.
# The exit code is ctest's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cd build
# -noreset: by default Xvfb resets itself whenever its last client leaves,
# and refuses connections while it does, so a test that closed its last
# window and opens the next one now and then died with "bad X server
# connection" (12 of 60 runs of TestMotionBlurStatic; 0 of 60 with it).
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest -j2 --output-on-failure "$@"
