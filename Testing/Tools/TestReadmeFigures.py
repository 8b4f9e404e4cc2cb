"""The README's counts, re-measured: the suite table's row for the VTK this
build uses names as many C++ tests, and as many tests in all, as ctest
lists here (the build folder's CTestTestfile.cmake files); the fuzz's case count is the
one TestRenderFuzz.py makes (it asserts that itself); the formats the CLI
section lists are those `vtkdeferred-render --formats` prints.

  python3 TestReadmeFigures.py README.md BUILD_DIR SUITE [VTKDEFERRED_RENDER]

SUITE is the table's first column for this build ("9.1.0", "9.7.0", or
"9.2" for the ParaView plugin's suite).
"""
import os
import re
import subprocess
import sys

readme_path, build, suite = sys.argv[1:4]
render = sys.argv[4] if len(sys.argv) > 4 else None
readme = open(readme_path).read()
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def registered(folder):
    """The tests ctest lists in `folder`: its CTestTestfile.cmake's add_test()
    and those of its subdirs(), read rather than asked of ctest -N (which
    would rewrite the running suite's LastTest.log)."""
    try:
        text = open(os.path.join(folder, "CTestTestfile.cmake")).read()
    except OSError:
        return []
    found = re.findall(r'^add_test\(\[?=?\[?"?([^" \]]+)', text, re.M)
    for sub in re.findall(r'^subdirs\("([^"]+)"\)', text, re.M):
        found += registered(os.path.join(folder, sub))
    return found


names = registered(build)
total = len(names)
cxx = sum(1 for name in names if "Cxx-" in name)
row = next((line for line in readme.splitlines() if line.startswith("| %s " % suite)), None)
check(row is not None, "the README's suite table has a row for %s" % suite)
if row is not None:
    passing = re.findall(r"(\d+) / (\d+)", row)
    check(passing and all(int(a) == total and int(b) == total for a, b in passing),
          "the %s row's passing counts %s are the %d tests ctest lists" % (suite, passing, total))
    python = sum(1 for name in names if name.startswith("vtkDeferredPython-"))
    stated_python = re.search(r"(\d+) Python", row)
    if python or stated_python:
        check(stated_python is not None and int(stated_python.group(1)) == python,
              "the %s row's Python tests (%s) are the %d ctest lists" %
              (suite, stated_python.group(1) if stated_python else None, python))
    stated = re.search(r"(\d+) C\+\+ tests", row)
    if cxx:
        check(stated is not None and int(stated.group(1)) == cxx,
              "the %s row's C++ tests (%s) are the %d ctest lists" %
              (suite, stated.group(1) if stated else None, cxx))
if render:
    table = subprocess.run([render, "--formats"], capture_output=True, text=True).stdout
    extensions = set(re.findall(r"(?<![\w.])\.[a-z0-9]+\b", table.replace("(MNI)", "")))
    section = readme.split("## vtkdeferred-render", 1)[-1].split("\n## ", 1)[0]
    said = re.search(r"Reads(.*?)\n\n", section, re.S)
    named = set(re.findall(r"(?<![\w.])\.[a-z0-9]+\b", said.group(1))) if said else set()
    check(extensions and extensions <= named,
          "the README's CLI section names every extension --formats lists (missing: %s)" %
          " ".join(sorted(extensions - named)))
print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
