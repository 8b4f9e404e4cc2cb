"""The scripts' hints: scripts/test-vtk.sh in a clone with nothing beside it.

    TestScripts.py SOURCE_DIR WORK_DIR

With no argument and no ../shared/vtk tarball beside the clone, test-vtk.sh
exits 2 and says what to pass, before installing anything; given a path
that does not exist, it exits 2 and names it.
"""
import os
import shutil
import subprocess
import sys

source, work = sys.argv[1], sys.argv[2]
failures = 0


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += 0 if ok else 1


clone = os.path.join(work, "clone")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(clone, "scripts"))
script = os.path.join(clone, "scripts", "test-vtk.sh")
shutil.copy(os.path.join(source, "scripts", "test-vtk.sh"), script)


def run(*args):
    p = subprocess.run(["bash", script] + list(args), capture_output=True, text=True, timeout=60)
    return p.returncode, p.stderr


code, err = run()
check(code == 2 and "pass a VTK install prefix" in err and "tarball" in err,
      "no argument, nothing beside the clone: exit 2 and what to pass (got %d: %r)" % (code, err))
missing = os.path.join(work, "no-such-vtk.tar.xz")
code, err = run(missing)
check(code == 2 and missing in err,
      "a path that does not exist: exit 2 and its name (got %d: %r)" % (code, err))
print("%d failures" % failures)
sys.exit(1 if failures else 0)
