"""Every diagnostic phongc prints is in GCC's form, which editors and CI
parse: VS Code's `$gcc` problem matcher (and the GitHub matcher phongc ships,
.github/phongc-problem-matcher.json) reads each located line with the right
file, line and column, and every line ends with its code. The inputs are the
malformed scenes and samples of tests/load/data, a mesh and command lines
that reach each id range, and the table itself (`phongc diagnostics --json`,
named as the JSON diagnostics name their fields).

Usage: gcc_form_test.py PHONGC SOURCE_DIR
"""
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

PHONGC = sys.argv[1]
SOURCE_DIR = sys.argv[2]
STUDIO = os.path.join(SOURCE_DIR, "examples", "studio.json")

# VS Code's $gcc problem matcher, as VS Code defines it.
VSCODE_GCC = re.compile(r"^(.*):(\d+):(\d+):\s+(warning|error):\s+(.*)$")
# A diagnostic without a position: `file: error: ...` or `phongc: error: ...`.
UNLOCATED = re.compile(r"^(.*?):\s+(warning|error):\s+(.*) \[P\d{4}\]$")
CODE_LAST = re.compile(r" \[(P\d{4})\]$")


def github_matcher():
    with open(os.path.join(SOURCE_DIR, ".github", "phongc-problem-matcher.json")) as f:
        [matcher] = json.load(f)["problemMatcher"]
    [pattern] = matcher["pattern"]
    return re.compile(pattern["regexp"]), pattern


def phongc(*args, cwd=None):
    return subprocess.run([PHONGC, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          errors="replace", timeout=600, cwd=cwd)


class GccForm(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="phongc_gcc_form_")
        self.seen = []  # (code, located) of every diagnostic checked.

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def check_lines(self, run, file):
        """Each stderr line of a refused `run` is one diagnostic about `file`
        (None: about no file), read as the matchers read it."""
        self.assertNotEqual(run.returncode, 0, run.stderr)
        lines = run.stderr.splitlines()
        self.assertTrue(lines, f"no diagnostic for {file}")
        github, pattern = github_matcher()
        for line in lines:
            code = CODE_LAST.search(line)
            self.assertIsNotNone(code, f"no [Pxxxx] at the end: {line!r}")
            located = VSCODE_GCC.match(line)
            if located:
                self.assertEqual(located.group(1), file, line)
                self.assertGreater(int(located.group(2)), 0, line)
                self.assertGreater(int(located.group(3)), 0, line)
                matched = github.match(line)
                self.assertIsNotNone(matched, f"the GitHub matcher misses {line!r}")
                self.assertEqual([matched.group(pattern[k]) for k in ("file", "line", "column", "severity")],
                                 list(located.group(1, 2, 3, 4)), line)
                self.assertEqual(matched.group(pattern["code"]), code.group(1), line)
            else:
                unlocated = UNLOCATED.match(line)
                self.assertIsNotNone(unlocated, f"neither located nor unlocated: {line!r}")
                self.assertEqual(unlocated.group(1), file or "phongc", line)
            self.seen.append((code.group(1), located is not None))

    def ranges(self, located):
        return {code[:3] for code, at in self.seen if at == located}

    def test_malformed_scenes_samples_and_meshes(self):
        scenes = sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "load", "data", "scene", "invalid", "*.json")))
        self.assertGreater(len(scenes), 10)
        for scene in scenes:
            self.check_lines(phongc("explain", scene), scene)
        samples = sorted(glob.glob(os.path.join(SOURCE_DIR, "tests", "load", "data", "samples", "invalid", "*.json")))
        self.assertGreater(len(samples), 5)
        for sample in samples:
            self.check_lines(phongc("run", STUDIO, "--samples", sample), sample)
        # The analysis refuses a located value (12xx); a warning (14xx) made an error.
        self.check_lines(phongc("build", STUDIO, "--uber", "--uber-point", "0", "-o", os.path.join(self.dir, "x.spv")),
                         STUDIO)
        sharp = self.write("sharp.json", '{"camera": [0, 0, 5], "material": {"specular": 1, "shininess": 10000},\n'
                           ' "directional_lights": [{"direction": [0, 0, -1], "specular": [1, 1, 1]}]}')
        self.check_lines(phongc("build", sharp, "--precision", "fp16", "--mixed", "none", "-Werror",
                                "-o", os.path.join(self.dir, "s.spv")), sharp)
        # A mesh file's refusal names the mesh, not the scene.
        mesh = self.write("holes.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
        self.check_lines(phongc("render", STUDIO, "--mesh", mesh, "-o", os.path.join(self.dir, "r.png")), mesh)
        self.assertLessEqual({"P10", "P11", "P12", "P14"}, self.ranges(located=True), self.seen)

    def test_diagnostics_without_a_position(self):
        # Usage (CLI11's own errors too): about no file.
        self.check_lines(phongc("--bogus"), None)
        self.check_lines(phongc("build", STUDIO), None)
        # A file that cannot be read or written: named, without a position.
        missing = os.path.join(self.dir, "missing.json")
        self.check_lines(phongc("explain", missing), missing)
        unwritable = os.path.join(self.dir, "no", "such", "dir", "x.spv")
        self.check_lines(phongc("build", STUDIO, "-o", unwritable), unwritable)
        self.assertLessEqual({"P10", "P13", "P20"}, self.ranges(located=False), self.seen)

    def test_the_table_names_its_fields_as_the_diagnostics_do(self):
        run = phongc("diagnostics", "--json")
        self.assertEqual(run.returncode, 0, run.stderr)
        entries = [json.loads(line) for line in run.stdout.splitlines()]
        self.assertGreater(len(entries), 50)
        for entry in entries:
            self.assertEqual(sorted(entry), ["code", "exit_status", "format", "id", "kind", "name"], entry)
            self.assertEqual(entry["code"], f"P{entry['id']:04}", entry)
        refused = phongc("--diagnostics-format", "json", "explain", os.path.join(self.dir, "missing.json"))
        [diagnostic] = [json.loads(line) for line in refused.stderr.splitlines()]
        self.assertEqual((diagnostic["code"], diagnostic["id"], diagnostic["name"]), ("P1001", 1001, "CannotReadInput"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
