#!/usr/bin/env bash
# Set up and build, then render the demo offscreen to out/demo.png, and
# real data from Testing/Data with vtkdeferred-render to out/*.png.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
mkdir -p out
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/vtkDeferredDemo "$PWD/out/demo.png" >/dev/null
echo "$PWD/out/demo.png"
# Real data from the repository through the command line.
render() {
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" build/bin/vtkdeferred-render "$@" >/dev/null
}
data=Testing/Data
render "$data/bunny.ply" --ssao --anti-aliasing --elevation 20 -o out/bunny.png
render "$data/carotid.vtk" --volume --ssao --elevation 30 --azimuth 30 -o out/carotid.png
render "$data/caffeine.pdb" --ssao --anti-aliasing -o out/caffeine.png
render "$data/SainteHelens.dem" --ssao --elevation -50 -o out/st_helens.png
render "$data/gears.stl" --motion-blur --elevation 35 --turntable 4 -o out/gears.png
for picture in bunny carotid caffeine st_helens gears_0000 gears_0001 gears_0002 gears_0003; do
  echo "$PWD/out/$picture.png"
done
