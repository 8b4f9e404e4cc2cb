#!/usr/bin/env python3
"""Make a VTK install prefix that has only some modules and what they need.

  vtk-minimal-prefix.py PREFIX OUT MODULE...

PREFIX is a VTK install prefix (lib/cmake/vtk-X.Y, lib/, include/, as the
9.7 tarball in ../shared/vtk); OUT is written anew: its lib/ holds the
libraries of MODULE... and of every module they depend on (public, private
and optional dependencies, and the targets their link interfaces name), its
CMake package declares those targets only, and its include/ is PREFIX's (a
header of a missing module cannot be linked against). So
find_package(VTK COMPONENTS X) in OUT behaves as in a VTK built with those
modules alone: what a user with a minimal VTK has. Prints the modules kept
and left out. Used by scripts/test-vtk.sh to configure vtkDeferred against
a VTK that has only the module's dependencies.
"""
import glob
import os
import re
import shutil
import sys


def fail(message):
    sys.stderr.write("vtk-minimal-prefix: %s\n" % message)
    sys.exit(2)


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    prefix, out, wanted = os.path.abspath(argv[1]), os.path.abspath(argv[2]), argv[3:]
    cmake_dirs = glob.glob(os.path.join(prefix, "lib*", "cmake", "vtk-*"))
    if len(cmake_dirs) != 1:
        fail("no single lib/cmake/vtk-* in %s" % prefix)
    cmake_dir = cmake_dirs[0]
    targets_file = os.path.join(cmake_dir, "VTK-targets.cmake")
    properties_file = os.path.join(cmake_dir, "VTK-vtk-module-properties.cmake")
    config_file = os.path.join(cmake_dir, "vtk-config.cmake")
    release_files = glob.glob(os.path.join(cmake_dir, "VTK-targets-*.cmake"))
    for path in [targets_file, properties_file, config_file] + release_files:
        if not os.path.exists(path):
            fail("%s is missing" % path)

    # Every target's dependencies: the module system's lists and the link
    # interface of the exported target.
    depends = {}
    target_re = re.compile(r'VTK::[A-Za-z0-9_\-]+')
    for line in open(properties_file):
        m = re.match(r'set_property\(TARGET "(VTK::[^"]+)" PROPERTY '
                     r'"INTERFACE_vtk_module_(depends|private_depends|optional_depends)" "([^"]*)"',
                     line)
        if m:
            depends.setdefault(m.group(1), set()).update(target_re.findall(m.group(3)))
    targets_text = open(targets_file).read()
    blocks = re.split(r'(?=^# Create imported target )', targets_text, flags=re.M)
    head, blocks = blocks[0], blocks[1:]
    tail_marker = "# Load information for each installed configuration."
    tail = ""
    if blocks and tail_marker in blocks[-1]:
        last, tail = blocks[-1].split(tail_marker, 1)
        blocks[-1] = last
        tail = tail_marker + tail
    block_of = {}
    for block in blocks:
        name = re.match(r'# Create imported target (\S+)', block).group(1)
        block_of[name] = block
        depends.setdefault(name, set()).update(
            t for t in target_re.findall(block) if t != name)
    all_targets = list(block_of)

    # Targets without module properties (the wrapping tools, vtkbuild,
    # vtkplatform, kit links) stay; modules stay when needed.
    properties_text = open(properties_file).read()
    modules = {t for t in all_targets if
               'TARGET "%s" PROPERTY "INTERFACE_vtk_module_library_name"' % t in properties_text}
    keep = set(t for t in all_targets if t not in modules)
    todo = []
    for name in wanted:
        target = name if name.startswith("VTK::") else "VTK::" + name
        if target not in block_of:
            fail("%s has no module %s" % (prefix, target))
        todo.append(target)
    while todo:
        target = todo.pop()
        if target in keep and target in modules:
            continue
        keep.add(target)
        todo.extend(d for d in depends.get(target, ()) if d in block_of and d not in keep)
    kept_modules = sorted(t for t in modules if t in keep)
    dropped = sorted(t for t in modules if t not in keep)

    if os.path.exists(out):
        shutil.rmtree(out)
    out_cmake = os.path.join(out, os.path.relpath(cmake_dir, prefix))
    os.makedirs(out_cmake)
    # The CMake package: every file as it is, but the four that name targets.
    for path in glob.glob(os.path.join(cmake_dir, "*")):
        if os.path.isdir(path):
            shutil.copytree(path, os.path.join(out_cmake, os.path.basename(path)))
        else:
            shutil.copy2(path, out_cmake)

    def expected_line(match):
        names = [t for t in match.group(1).split() if t in keep]
        return "foreach(_cmake_expected_target IN ITEMS %s)" % " ".join(names)

    head = re.sub(r'foreach\(_cmake_expected_target IN ITEMS ([^)]*)\)', expected_line, head)
    with open(os.path.join(out_cmake, "VTK-targets.cmake"), "w") as f:
        f.write(head + "".join(block_of[t] for t in all_targets if t in keep) + tail)
    for path in release_files:
        text = open(path).read()
        parts = re.split(r'(?=^# Import target ")', text, flags=re.M)
        kept = [parts[0]]
        for part in parts[1:]:
            m = re.match(r'# Import target "([^"]+)"', part)
            if m.group(1) in keep:
                kept.append(part)
            elif "# Commands beyond this point" in part:
                kept.append(part[part.index("# Commands beyond this point"):])
        with open(os.path.join(out_cmake, os.path.basename(path)), "w") as f:
            f.write("".join(kept))
    with open(os.path.join(out_cmake, "VTK-vtk-module-properties.cmake"), "w") as f:
        for line in open(properties_file):
            m = re.match(r'set_property\(TARGET "(VTK::[^"]+)"', line)
            if not m or m.group(1) in keep:
                f.write(line)
    config = open(config_file).read()

    def available(match):
        names = [c for c in match.group(2).split(";") if "VTK::" + c in keep]
        return '%s"%s")' % (match.group(1), ";".join(names))

    config = re.sub(r'(set\("\$\{CMAKE_FIND_PACKAGE_NAME\}_AVAILABLE_COMPONENTS" )"([^"]*)"\)',
                    available, config)
    with open(os.path.join(out_cmake, "vtk-config.cmake"), "w") as f:
        f.write(config)

    # The files the kept targets name (libraries, tools), and the headers.
    files = set()
    for path in release_files:
        for m in re.finditer(r'_cmake_import_check_files_for_(\S+) ([^)]*)\)', open(path).read()):
            if m.group(1) in keep:
                files.update(re.findall(r'"\$\{_IMPORT_PREFIX\}/([^"]+)"', m.group(2)))
    for relative in sorted(files):
        source = os.path.join(prefix, relative)
        target = os.path.join(out, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        # The library and the links to it (libX.so.1 -> libX.so.9.7).
        stem = re.sub(r'\.so(\..*)?$', '.so', source)
        for candidate in glob.glob(stem + "*") if stem != source or stem.endswith(".so") else [source]:
            destination = os.path.join(os.path.dirname(target), os.path.basename(candidate))
            if os.path.islink(candidate):
                os.symlink(os.readlink(candidate), destination)
            elif not os.path.exists(destination):
                os.symlink(candidate, destination)
    # The wrapping hierarchies and other data folders next to the libraries.
    lib = os.path.dirname(os.path.dirname(cmake_dir))
    for entry in os.listdir(lib):
        source = os.path.join(lib, entry)
        target = os.path.join(out, os.path.relpath(source, prefix))
        if os.path.isdir(source) and entry != "cmake" and not os.path.exists(target):
            os.symlink(source, target)
    for folder in ("include", "share"):
        if os.path.isdir(os.path.join(prefix, folder)):
            os.symlink(os.path.join(prefix, folder), os.path.join(out, folder))
    print("vtk-minimal-prefix: %s: %d modules kept (%s)" %
          (out, len(kept_modules), " ".join(t[5:] for t in kept_modules)))
    print("vtk-minimal-prefix: %d modules left out (%s)" %
          (len(dropped), " ".join(t[5:] for t in dropped)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
