#!/usr/bin/env bash
# DeferredRenderView through pvserver: the client loads the plugin on its own
# side only (CreateView fails cleanly) or on both sides (the view renders on
# the server). Run under xvfb-run (ctest does):
#   bash ParaView/Testing/TestClientServer.sh missing|both
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
mode="$1"
port=$((20000 + RANDOM % 20000))
log="$(mktemp)"
# ParaView's Python only, no plugin loaded at start: the client loads it on
# the server too ("both") or only on its own side ("missing").
env -u PV_PLUGIN_PATH \
  PYTHONPATH="$root/build/paraview-prefix/python3-paraview/usr/lib/python3/dist-packages" \
  /usr/bin/pvserver --server-port="$port" > "$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  sleep 0.1
done
timeout 120 "$root/scripts/vtkdeferred-pvpython" "$root/ParaView/Testing/TestClientServer.py" "$port" "$mode"
