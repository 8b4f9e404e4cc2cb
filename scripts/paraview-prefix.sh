#!/usr/bin/env bash
# Make ParaView 5.11's development kit usable beside Debian's VTK 9.1.
# (draft: step 1 only)
set -euo pipefail
packages=(
  paraview paraview-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev
  qtxmlpatterns5-dev-tools libqt5opengl5-dev
  python3-mpi4py openmpi-bin
)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
