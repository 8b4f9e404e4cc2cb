#!/usr/bin/env bash
# Make ParaView 5.11's development kit (Debian 12 paraview-dev) usable for
# building ParaView plugins, beside Debian's VTK 9.1 (libvtk9-dev and
# python3-vtk9 stay installed and untouched).
#
#   bash scripts/paraview-prefix.sh [--no-verify] [DEST]   (default DEST: build/paraview-prefix)
#
# 1. apt-get installs paraview, paraview-dev, the Qt5 dev packages, python3-mpi4py
#    and openmpi-bin where missing (never python3-paraview: it conflicts with
#    python3-vtk9 and would remove libvtk9-dev).
# 2. Downloads python3-paraview (DEST/debs), extracts it (DEST/python3-paraview)
#    and builds a shadow prefix DEST/prefix: ParaView's CMake package copied
#    into it, everything else symbolic links to /usr plus the extracted Python
#    modules and wrapping hierarchy files. find_package(ParaView) then finds
#    every file it checks for. Nothing outside DEST changes.
# 3. Unless --no-verify: builds a tiny plugin in /tmp/pvtest (a VTK module with
#    a vtkOpenGLRenderPass subclass and a view proxy TestDeferredView derived
#    from vtkPVRenderView) and loads it in pvbatch under mpirun -np 2.
# Idempotent: finished steps are skipped, so a second run takes seconds.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

verify=1
dest=""
for arg in "$@"; do
  case "$arg" in
    --no-verify) verify=0 ;;
    -h|--help) sed -n '2,19p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) dest="$arg" ;;
  esac
done
dest="${dest:-$root/build/paraview-prefix}"
mkdir -p "$dest"
dest="$(cd "$dest" && pwd)"

multiarch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
libdir="lib/$multiarch"
pvver="5.11"
t0=$SECONDS
step() { echo "paraview-prefix: [$((SECONDS - t0))s] $*"; }

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi

# --- 1. packages -------------------------------------------------------------
packages=(
  paraview paraview-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev
  qtxmlpatterns5-dev-tools libqt5opengl5-dev
  python3-mpi4py openmpi-bin
  xvfb xauth
)
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  step "installing ${missing[*]}"
  # Refuse anything that would remove a package (python3-vtk9, libvtk9-dev).
  removals="$(DEBIAN_FRONTEND=noninteractive $sudo apt-get install -s --no-install-recommends \
    "${missing[@]}" | grep '^Remv' || true)"
  if [ -n "$removals" ]; then
    echo "paraview-prefix: installing would remove packages, refusing:" >&2
    echo "$removals" >&2
    exit 1
  fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}" \
    || { $sudo apt-get update -q &&
         DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"; }
fi
step "packages ok"

# --- 2. python3-paraview, extracted ------------------------------------------
version="$(dpkg-query -W -f='${Version}' paraview)"
mkdir -p "$dest/debs"
deb="$(ls "$dest/debs"/python3-paraview_*"${version#*:}"*_*.deb 2>/dev/null | head -n 1 || true)"
if [ -z "$deb" ]; then
  step "downloading python3-paraview=$version"
  # apt-get download writes to the current folder; _apt may not be able to
  # write there (harmless warning), so download into a temp dir it can use.
  tmp="$(mktemp -d)"
  chmod 777 "$tmp"
  (cd "$tmp" && apt-get download "python3-paraview=$version")
  mv "$tmp"/python3-paraview_*.deb "$dest/debs/"
  rmdir "$tmp"
  deb="$(ls "$dest/debs"/python3-paraview_*.deb | head -n 1)"
fi
extract="$dest/python3-paraview"
if [ "$(cat "$extract/.stamp" 2>/dev/null)" != "$(basename "$deb")" ]; then
  step "extracting $(basename "$deb")"
  rm -rf "$extract"
  mkdir -p "$extract"
  dpkg-deb -x "$deb" "$extract"
  basename "$deb" > "$extract/.stamp"
fi
pythonpath="$extract/usr/lib/python3/dist-packages"

# --- 2b. shadow prefix -------------------------------------------------------
# The copied CMake package computes its prefix from its own location
# (prefix/lib/<multiarch>/cmake/paraview-5.11 -> prefix), so every file its
# targets name must exist under the prefix; links to /usr provide them, the
# extracted python3-paraview provides the Python modules and hierarchy files.
prefix="$dest/prefix"
pvcmake="$prefix/$libdir/cmake/paraview-$pvver"
stamp="$version $(basename "$deb") v1"
if [ "$(cat "$prefix/.stamp" 2>/dev/null)" != "$stamp" ]; then
  step "building shadow prefix $prefix"
  rm -rf "$prefix"
  mkdir -p "$prefix/bin" "$prefix/lib" "$prefix/$libdir/cmake" "$prefix/$libdir/vtk/hierarchy"
  ln -s /usr/include "$prefix/include"
  ln -s /usr/share "$prefix/share"
  # Programs: all of /usr/bin, then pvpython from the extracted package.
  ln -s /usr/bin/* "$prefix/bin/"
  for f in "$extract"/usr/bin/*; do ln -sfn "$f" "$prefix/bin/"; done
  ln -sfn "$extract/usr/bin/pvpython3.11" "$prefix/bin/pvpython"
  # Python modules (ParaView's own vtkmodules 9.2 included).
  ln -s "$extract/usr/lib/python3" "$prefix/lib/python3"
  # Libraries: link every entry of /usr/lib/<multiarch> except cmake/ and vtk/.
  find "/usr/$libdir" -mindepth 1 -maxdepth 1 ! -name cmake ! -name vtk \
    -exec ln -s -t "$prefix/$libdir/" {} +
  find "/usr/$libdir/cmake" -mindepth 1 -maxdepth 1 ! -name "paraview-$pvver" \
    -exec ln -s -t "$prefix/$libdir/cmake/" {} +
  cp -a "/usr/$libdir/cmake/paraview-$pvver" "$pvcmake"
  # Wrapping hierarchy files: the system's (VTK 9.1) and ParaView's.
  for d in "/usr/$libdir/vtk/hierarchy"/* "$extract/usr/$libdir/vtk/hierarchy"/*; do
    [ -e "$d" ] && ln -sfn "$d" "$prefix/$libdir/vtk/hierarchy/"
  done
  # Every file the CMake package names must now exist.
  absent="$(grep -rhoE '\$\{_(IMPORT|vtk_module_import)_PREFIX\}/[^";) ]+' "$pvcmake" \
    | sed -E 's/^\$\{[^}]*\}//' | sort -u | while read -r p; do
        [ -e "$prefix$p" ] || echo "$p"; done)"
  if [ -n "$absent" ]; then
    echo "paraview-prefix: note: $(echo "$absent" | wc -l) paths named by the CMake package are absent, e.g.:"
    echo "$absent" | head -n 5 | sed 's/^/  /'
  fi
  echo "$stamp" > "$prefix/.stamp"
fi
step "prefix ok"

# --- 3. verification plugin --------------------------------------------------
if [ "$verify" -eq 1 ]; then
  pvtest=/tmp/pvtest
  put() { # write stdin to $1 only if it differs (keeps rebuilds incremental)
    local tmp; tmp="$(mktemp)"; cat > "$tmp"
    mkdir -p "$(dirname "$1")"
    if cmp -s "$tmp" "$1"; then rm -f "$tmp"; else mv "$tmp" "$1"; chmod 644 "$1"; fi
  }
  put "$pvtest/CMakeLists.txt" <<'EOF'
cmake_minimum_required(VERSION 3.12)
project(PVTest C CXX)
include(GNUInstallDirs)
find_package(ParaView REQUIRED)
set(BUILD_SHARED_LIBS ON)
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(PLUGINS ${plugins})
EOF
  put "$pvtest/Plugin/paraview.plugin" <<'EOF'
NAME
  TestDeferred
DESCRIPTION
  Test plugin: a vtkOpenGLRenderPass and a TestDeferredView render view.
REQUIRES_MODULES
  ParaView::RemotingViews
  VTK::RenderingOpenGL2
EOF
  put "$pvtest/Plugin/CMakeLists.txt" <<'EOF'
paraview_add_plugin(TestDeferred
  REQUIRED_ON_SERVER
  VERSION "1.0"
  XML_DOCUMENTATION OFF
  MODULES TestDeferred::TestDeferredView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/View/vtk.module")
EOF
  put "$pvtest/Plugin/View/vtk.module" <<'EOF'
NAME
  TestDeferred::TestDeferredView
LIBRARY_NAME
  vtkTestDeferredView
DEPENDS
  ParaView::RemotingViews
  VTK::RenderingOpenGL2
PRIVATE_DEPENDS
  VTK::CommonCore
  VTK::RenderingCore
EOF
  put "$pvtest/Plugin/View/CMakeLists.txt" <<'EOF'
vtk_module_add_module(TestDeferred::TestDeferredView
  CLASSES vtkTestPass vtkTestDeferredView)
paraview_add_server_manager_xmls(XMLS TestDeferredView.xml)
EOF
  put "$pvtest/Plugin/View/TestDeferredView.xml" <<'EOF'
<ServerManagerConfiguration>
  <ProxyGroup name="views">
    <RenderViewProxy name="TestDeferredView" class="vtkTestDeferredView"
        label="Test Deferred View"
        processes="client|renderserver|dataserver"
        base_proxygroup="views" base_proxyname="RenderView">
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
EOF
  put "$pvtest/Plugin/View/vtkTestPass.h" <<'EOF'
#ifndef vtkTestPass_h
#define vtkTestPass_h
#include "vtkOpenGLRenderPass.h"
#include "vtkTestDeferredViewModule.h"

class vtkRenderPass;

/// A render pass that delegates to vtkRenderStepsPass and counts its calls.
class VTKTESTDEFERREDVIEW_EXPORT vtkTestPass : public vtkOpenGLRenderPass
{
public:
  static vtkTestPass* New();
  vtkTypeMacro(vtkTestPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;
  vtkGetMacro(RenderCount, int);

protected:
  vtkTestPass();
  ~vtkTestPass() override;
  vtkRenderPass* Delegate;
  int RenderCount = 0;

private:
  vtkTestPass(const vtkTestPass&) = delete;
  void operator=(const vtkTestPass&) = delete;
};
#endif
EOF
  put "$pvtest/Plugin/View/vtkTestPass.cxx" <<'EOF'
#include "vtkTestPass.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include <iostream>

vtkStandardNewMacro(vtkTestPass);

vtkTestPass::vtkTestPass() { this->Delegate = vtkRenderStepsPass::New(); }
vtkTestPass::~vtkTestPass() { this->Delegate->Delete(); }

void vtkTestPass::Render(const vtkRenderState* s)
{
  this->PreRender(s);
  this->NumberOfRenderedProps = 0;
  this->Delegate->Render(s);
  this->NumberOfRenderedProps = this->Delegate->GetNumberOfRenderedProps();
  this->PostRender(s);
  if (this->RenderCount++ == 0)
  {
    auto* c = vtkMultiProcessController::GetGlobalController();
    std::cout << "vtkTestPass: first render on rank " << (c ? c->GetLocalProcessId() : 0)
              << " of " << (c ? c->GetNumberOfProcesses() : 1) << ", "
              << this->NumberOfRenderedProps << " props" << std::endl;
  }
}

void vtkTestPass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Delegate->ReleaseGraphicsResources(w);
}

void vtkTestPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderCount: " << this->RenderCount << "\n";
}
EOF
  put "$pvtest/Plugin/View/vtkTestDeferredView.h" <<'EOF'
#ifndef vtkTestDeferredView_h
#define vtkTestDeferredView_h
#include "vtkPVRenderView.h"
#include "vtkTestDeferredViewModule.h"

/// A render view whose geometry pass is vtkTestPass (like vtkPVRenderViewWithEDL).
class VTKTESTDEFERREDVIEW_EXPORT vtkTestDeferredView : public vtkPVRenderView
{
public:
  static vtkTestDeferredView* New();
  vtkTypeMacro(vtkTestDeferredView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkTestDeferredView();
  ~vtkTestDeferredView() override;

private:
  vtkTestDeferredView(const vtkTestDeferredView&) = delete;
  void operator=(const vtkTestDeferredView&) = delete;
};
#endif
EOF
  put "$pvtest/Plugin/View/vtkTestDeferredView.cxx" <<'EOF'
#include "vtkTestDeferredView.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkTestPass.h"

vtkStandardNewMacro(vtkTestDeferredView);

vtkTestDeferredView::vtkTestDeferredView()
{
  vtkNew<vtkTestPass> pass;
  this->SynchronizedRenderers->SetRenderPass(pass);
}

vtkTestDeferredView::~vtkTestDeferredView() = default;

void vtkTestDeferredView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
EOF
  put "$pvtest/test.py" <<'EOF'
import glob, os, sys
from paraview.simple import *
so = os.environ.get("PVTEST_PLUGIN") or glob.glob("/tmp/pvtest/build/**/TestDeferred.so", recursive=True)[0]
remote = os.environ.get("PVTEST_REMOTE", "0") == "1"
LoadPlugin(so, remote=remote, ns=globals())
w = Wavelet()
Show(w)
Render()
SaveScreenshot('/tmp/x.png')
v = CreateView('TestDeferredView')
print("view:", v.GetXMLName(), v.GetClientSideObject().GetClassName())
Show(Contour(Input=w, ContourBy=['POINTS', 'RTData'], Isosurfaces=[150.0]), v)
ResetCamera(v)
Render(v)
SaveScreenshot('/tmp/y.png', v)
print("pvtest: OK")
EOF
  step "configuring and building $pvtest (-j1)"
  generator=()
  if [ ! -e "$pvtest/build/CMakeCache.txt" ] && command -v ninja > /dev/null; then generator=(-G Ninja); fi
  cmake -S "$pvtest" -B "$pvtest/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DParaView_DIR="$pvcmake" > "$pvtest/build-configure.log" 2>&1 \
    || { tail -n 40 "$pvtest/build-configure.log"; exit 1; }
  cmake --build "$pvtest/build" -j1 > "$pvtest/build.log" 2>&1 \
    || { tail -n 40 "$pvtest/build.log"; exit 1; }
  plugin="$(find "$pvtest/build" -name TestDeferred.so | head -n 1)"
  step "running pvbatch at 2 ranks with $plugin"
  rm -f /tmp/x.png /tmp/y.png
  export PYTHONPATH="$pythonpath" PVTEST_PLUGIN="$plugin"
  out="$(timeout 300 xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
    mpirun --allow-run-as-root --oversubscribe -x PYTHONPATH -x PVTEST_PLUGIN -np 2 \
    pvbatch "$pvtest/test.py" 2>&1)" || { echo "$out" | tail -n 40; exit 1; }
  echo "$out" | grep -E "vtkTestPass|view:|pvtest" || true
  echo "$out" | grep -q "pvtest: OK" && [ -s /tmp/x.png ] && [ -s /tmp/y.png ] \
    || { echo "$out" | tail -n 40; echo "paraview-prefix: verification failed" >&2; exit 1; }
  unset PYTHONPATH PVTEST_PLUGIN
  step "verification ok"
fi

# --- 4. the system's VTK 9.1 is still what /usr/bin/python3 imports -----------
sysvtk="$(env -u PYTHONPATH /usr/bin/python3 -c 'import vtkmodules, vtkmodules.vtkCommonCore as c; print(vtkmodules.__file__, c.vtkVersion.GetVTKVersion())')"
case "$sysvtk" in
  /usr/lib/python3/dist-packages/vtkmodules/*" 9.1"*) ;;
  *) echo "paraview-prefix: system vtkmodules is not VTK 9.1: $sysvtk" >&2; exit 1 ;;
esac
step "system python3 vtkmodules: $sysvtk"

cat <<EOF
ParaView_DIR=$pvcmake
PYTHONPATH=$pythonpath
# configure a plugin:  cmake -S SRC -B BUILD -DParaView_DIR=$pvcmake
# run it:  PYTHONPATH=$pythonpath xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \\
#            mpirun --allow-run-as-root --oversubscribe -x PYTHONPATH -np 2 pvbatch script.py
EOF
