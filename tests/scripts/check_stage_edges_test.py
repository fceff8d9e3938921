#!/usr/bin/env python3
"""scripts/check_stage_edges.py on small trees: it accepts edges that say
what the code includes and names each one that does not.

    python3 tests/scripts/check_stage_edges_test.py SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
SCRIPT = os.path.join(SOURCE_DIR, "scripts", "check_stage_edges.py")


def tree(root, stages):
    """stages: name -> (cmake arguments after SOURCES, {relative path: text})."""
    for name, (edges, files) in stages.items():
        base = os.path.join(root, "generator", name)
        os.makedirs(os.path.join(base, "include", name), exist_ok=True)
        with open(os.path.join(base, "CMakeLists.txt"), "w") as f:
            f.write(f"phongc_stage({name} SOURCES {name}.cpp {edges})\n")
        for path, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(base, path)), exist_ok=True)
            with open(os.path.join(base, path), "w") as f:
                f.write(text)


def check(stages):
    with tempfile.TemporaryDirectory(prefix="phongc_stage_edges_") as root:
        tree(root, stages)
        done = subprocess.run([sys.executable, SCRIPT, root], capture_output=True, text=True)
    return done.returncode, done.stdout


BASE = {"scene": ("", {"include/scene/scene.h": "#pragma once\n"})}


class StageEdges(unittest.TestCase):
    def test_edges_that_say_what_is_included_pass(self):
        code, out = check({**BASE, "load": ("PUBLIC phongc_scene PRIVATE fmt::fmt", {
            "include/load/load.h": '#include "scene/scene.h"\n',
            "load.cpp": '#include "load/load.h"\n#include <fmt/format.h>\n'})})
        self.assertEqual(code, 0, out)

    def test_an_include_without_an_edge_is_named_where_it_is(self):
        code, out = check({**BASE, "load": ("", {"load.cpp": '#include "scene/scene.h"\n'})})
        self.assertEqual(code, 1)
        self.assertIn("generator/load/load.cpp:1: error: load includes scene but declares no edge to it", out)

    def test_a_public_header_needs_a_public_edge(self):
        code, out = check({**BASE, "load": ("PRIVATE phongc_scene", {
            "include/load/load.h": '\n#include "scene/scene.h"\n'})})
        self.assertEqual(code, 1)
        self.assertIn("load's edge to scene must be PUBLIC: its public header generator/load/include/load/load.h:2", out)

    def test_an_edge_only_sources_use_is_private(self):
        code, out = check({**BASE, "load": ("PUBLIC phongc_scene", {"load.cpp": '#include "scene/scene.h"\n'})})
        self.assertEqual(code, 1)
        self.assertIn("load's edge to scene must be PRIVATE", out)

    def test_an_unused_edge_is_refused(self):
        code, out = check({**BASE, "load": ("PRIVATE phongc_scene nlohmann_json::nlohmann_json", {
            "load.cpp": '#include "scene/scene.h"\n'})})
        self.assertEqual(code, 1)
        self.assertIn("load declares an edge to nlohmann_json but includes nothing of it", out)

    def test_this_tree_passes(self):
        done = subprocess.run([sys.executable, SCRIPT, SOURCE_DIR], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
