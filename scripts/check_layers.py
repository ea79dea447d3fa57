#!/usr/bin/python3
"""Checks the direction of the build graph: no target links one in a higher folder.

Folders from the bottom up (a folder may use those below it, never those above):
  core/, detect/, driver/  <  recording/, proto/  <  pipeline/  <  tools/  <  bench/  <  daemon/
Within daemon/, main.cpp's program is the top; daemon/<command>/ folders may use daemon/service/.
Usage: scripts/check_layers.py   (configures a scratch build tree and reads CMake's graph of it)
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

RANK = {"core": 0, "detect": 0, "driver": 0, "recording": 1, "proto": 1, "pipeline": 2,
        "tools": 3, "bench": 4, "daemon": 5}
# Not a link: uavtrack-bench runs the shipped `uavtrack` as a process, so it is built first.
BUILD_ORDER_ONLY = {("uavtrack-bench", "uavtrack")}


def target_folders(root):
    folders = {}
    for path in glob.glob(os.path.join(root, "**", "CMakeLists.txt"), recursive=True):
        rel = os.path.relpath(os.path.dirname(path), root)
        if rel.split(os.sep)[0] in ("build", "tests", "fuzz"):
            continue
        with open(path, encoding="utf-8") as f:
            for m in re.finditer(r"add_(?:library|executable)\(\s*([\w\-]+)", f.read()):
                folders[m.group(1)] = rel
    return folders


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    folders = target_folders(root)
    with tempfile.TemporaryDirectory() as tmp:
        dot = os.path.join(tmp, "deps.dot")
        subprocess.run(["cmake", "-S", root, "-B", os.path.join(tmp, "b"), "-G", "Ninja",
                        "-DUAVTRACK_BUILD_TESTS=OFF", "--graphviz=" + dot],
                       check=True, stdout=subprocess.DEVNULL)
        with open(dot, encoding="utf-8") as f:
            graph = f.read()
    names = dict(re.findall(r'"(node\d+)"\s*\[\s*label\s*=\s*"([^"]+)"', graph))
    wrong = []
    edges = 0
    for a, b in re.findall(r'"(node\d+)"\s*->\s*"(node\d+)"', graph):
        user, used = names.get(a), names.get(b)
        if user not in folders or used not in folders or (user, used) in BUILD_ORDER_ONLY:
            continue
        edges += 1
        fu, fd = folders[user], folders[used]
        ru, rd = RANK[fu.split(os.sep)[0]], RANK[fd.split(os.sep)[0]]
        upward = rd > ru or (fu.split(os.sep)[0] == fd.split(os.sep)[0] == "daemon" and
                             fd == "daemon" and fu != "daemon")
        if upward:
            wrong.append(f"{user} ({fu}/) links {used} ({fd}/), a higher folder")
    for w in wrong:
        print("check_layers: " + w, file=sys.stderr)
    print(f"check_layers: {edges} links between the project's targets, {len(wrong)} upward")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
