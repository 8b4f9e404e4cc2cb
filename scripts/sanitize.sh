#!/usr/bin/env bash
# Build the module and its C++ tests with AddressSanitizer and
# UndefinedBehaviorSanitizer into build-sanitize/ and run them under Xvfb.
# Exit code: the tests' result. Leaks inside the system's GL, X and VTK
# libraries are suppressed by scripts/lsan.supp (each named); none inside
# the module is.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh >/dev/null # the packages (and the normal build)
sanitizers="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$sanitizers" -DCMAKE_C_FLAGS="$sanitizers" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DVTKDEFERRED_WRAP_PYTHON=OFF -DVTKDEFERRED_BUILD_EXAMPLES=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)" --target vtkDeferredCxxTests
# Mesa unloads its driver at exit, which leaves its leaks without a module
# name to suppress by: keep it loaded (preloaded after ASan's runtime).
dri="$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:detect_odr_violation=0:verify_asan_link_order=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/ubsan.supp"
cd build-sanitize
LD_PRELOAD="${dri}" xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
  ctest -R "RenderingDeferredCxx" -j"$(nproc)" --output-on-failure --timeout 900
