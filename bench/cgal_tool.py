"""The CGAL programs of the comparison scripts (bench/tools/NAME.cpp) are not
part of the CMake build: each script compiles its own on first use, and
again when the source is newer, next to the vdt binary it compares."""
import os
import subprocess
import sys

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tools")


def cgal_tool(build_dir, name):
    src = os.path.join(TOOLS, name + ".cpp")
    exe = os.path.join(build_dir, name)
    if not os.path.exists(exe) or os.path.getmtime(exe) < os.path.getmtime(src):
        r = subprocess.run(["g++", "-O2", "-std=c++17", "-DNDEBUG", src, "-o", exe, "-lgmp", "-lmpfr"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("cannot compile %s:\n%s" % (src, r.stderr[-3000:]))
    return exe
