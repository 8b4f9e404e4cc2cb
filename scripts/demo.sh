#!/usr/bin/env bash
# Set up and build, then render the demo offscreen to out/demo.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
mkdir -p out
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/vtkDeferredDemo "$PWD/out/demo.png" >/dev/null
echo "$PWD/out/demo.png"
