#!/usr/bin/env python3
"""docs/tables.py: a page's table after its marker is the benchmark's, and a
stale one is named, then rewritten.

    python3 tests/scripts/docs_tables_test.py SOURCE_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE_DIR = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
SCRIPT = os.path.join(SOURCE_DIR, "docs", "tables.py")

RESULT = "Header line\n\n| a | b |\n|---|--:|\n| x | 2 |\n\nTotal run time: 1 s\n"
PAGE = "# Page\n\nBefore.\n\n<!-- table: bench/results/r.md -->\n| a | b |\n|---|--:|\n| x | 1 |\n\nAfter.\n"


def run(root, *args):
    return subprocess.run([sys.executable, SCRIPT, *args, "--root", root], capture_output=True, text=True)


class DocsTables(unittest.TestCase):
    def test_a_stale_table_is_named_then_rewritten_from_its_result(self):
        with tempfile.TemporaryDirectory(prefix="phongc_docs_tables_") as root:
            os.makedirs(os.path.join(root, "docs"))
            os.makedirs(os.path.join(root, "bench", "results"))
            with open(os.path.join(root, "bench", "results", "r.md"), "w") as f:
                f.write(RESULT)
            page = os.path.join(root, "docs", "page.md")
            with open(page, "w") as f:
                f.write(PAGE)
            stale = run(root, "--check")
            self.assertEqual(stale.returncode, 1)
            self.assertIn("docs/page.md: a table differs", stale.stdout)
            self.assertEqual(run(root, "--write").returncode, 0)
            with open(page) as f:
                self.assertEqual(f.read(), PAGE.replace("| x | 1 |", "| x | 2 |"))
            self.assertEqual(run(root, "--check").returncode, 0)

    def test_this_tree_is_up_to_date(self):
        done = subprocess.run([sys.executable, SCRIPT, "--check"], capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
