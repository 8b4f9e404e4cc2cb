#!/usr/bin/env bash
# Set up and build, then run every test (C++ image and numeric tests, Python,
# the downstream find_package project) with ctest under a virtual X server.
# The exit code is ctest's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
cd build
# Serially: with two test processes opening windows at once, Xvfb now and
# then refuses a connection ("bad X server connection").
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure "$@"
