#!/usr/bin/env python3
"""Depfiles round-trip through GNU Make and Ninja (issue 19, item 4).

usage: depfile_roundtrip_test.py PHONGC SOURCE_DIR [--make MAKE] [--ninja NINJA]

Every printable ASCII character and a tab ('/' only as a directory
separator), at the start, in the middle and at the end of a name, on both
sides of a rule:

- prerequisite: a copy of examples/studio.json named with the character,
  all of them built by ONE `phongc build --out-dir out -MD` process (targets
  out/<stem>.frag.spv, which hold the character too);
- target: `phongc build p.json -o mt/N.spv -MD -MT <target>` (warm cache).

Each depfile phongc writes must be read back unchanged, as one rule with one
prerequisite:

- GNU Make: a Makefile that includes it and has a terminal match-anything
  rule printing `$@` and `$^`, run with -B, once with the target named as the
  goal and once with the default goal (where Make picks one: not a name that
  starts with '.'). The only lines must be the prerequisite (made first, by
  the match-anything rule, with nothing before it) and then the target with
  that prerequisite.
- Ninja, deps = gcc: `ninja -t deps` lists exactly the prerequisite.
- Ninja, plain depfile mode, the target as the edge's output: after one
  build, `ninja -n -d explain` has no work to do (Ninja re-reads the depfile
  and rebuilds when its target is not the edge's output, or when a
  prerequisite it names does not exist).

What phongc refuses (SPEC below, with the reason) must be refused with exit
2, an `error: ... [P1305]` naming the path and the character with its byte, and no
depfile and no .spv for that scene; and each refusal must be necessary: a
hand-written depfile with the raw spelling and with the backslash-escaped one
is misread by Make or by Ninja, each. So the test fails on a character that
is accepted but misread, and on one refused although both tools read it.

Every file `p<c>q.json` lies in one directory, so Make's wildcard expansion
of '*', '?' or '[x]' finds real other files (pxq.json for p[x]q.json).

Prints a table, then `N passed, M failed` (checks); exits 1 on any failure.
"""
import argparse
import concurrent.futures
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

MAKE_RECORD = re.compile(r"\x01(.*?)\x02(.*?)\x03", re.S)

# ----------------------------------------------------------------------------
# The specification: what cannot be written for both readers, and why.

# Refused wherever they stand.
ALWAYS_REFUSED = {
    "\t": "Make splits the name at a tab, Ninja ends it there; Ninja keeps the backslash of '\\<tab>'",
    '"': "Ninja ends the name; Ninja keeps the backslash of '\\\"'",
    "'": "Ninja ends the name; Ninja keeps the backslash of \"\\'\"",
    "`": "Ninja ends the name; Ninja keeps the backslash of '\\`'",
    "&": "Ninja ends the name; Ninja keeps the backslash of '\\&'",
    "<": "Ninja ends the name; Ninja keeps the backslash of '\\<'",
    ">": "Ninja ends the name; Ninja keeps the backslash of '\\>'",
    "^": "Ninja ends the name; Ninja keeps the backslash of '\\^'",
    ";": "Make starts a recipe; Ninja ends the name",
    "|": "Make starts order-only prerequisites; Ninja ends the name",
    "=": "Make reads the line as a variable assignment",
    "*": "Make expands a wildcard; Ninja ends the name",
    "?": "Make expands a wildcard; Ninja ends the name",
}
# Refused where they stand as said.
POSITIONAL = {
    "~": "at the start: a home directory to Make (~/x, ~user/x); Ninja keeps the backslash of '\\~'",
    "[": "before a later ']': a wildcard bracket to Make; Ninja keeps the backslash of '\\['",
    "%": "in a target: Make makes a pattern rule; Ninja keeps the backslash of '\\%'",
    "\\end": "at the end: continues the line for Make",
    "(": "not first, with ')' at the end and a member between: NAME(MEMBER), an archive member to Make",
    "\\#:$": "before '#', ':' or '$': read differently by Make and Ninja",
}


def obstacles(path, side):
    """[(index, rule)] of every character that keeps `path` out of a depfile."""
    found = []
    if path.startswith("~"):
        found.append((0, "~"))
    # Make's ar_name(): the first '(' not first, ')' last, a member between.
    if path.endswith(")") and 0 < path.find("(") < len(path) - 2:
        found.append((path.index("("), "("))
    if path.endswith("\\"):
        found.append((len(path) - 1, "\\end"))
    for i, c in enumerate(path):
        if c in ALWAYS_REFUSED:
            found.append((i, c))
        elif c == "[" and "]" in path[i:]:
            found.append((i, "["))
        elif c == "%" and side == "target":
            found.append((i, "%"))
        elif c == "\\" and path[i + 1:i + 2] in ("#", ":", "$"):
            found.append((i, "\\#:$"))
    return found


def reason(rule):
    return ALWAYS_REFUSED.get(rule) or POSITIONAL[rule]


def printable(text):
    """common/printable.cpp for the text this test uses (valid UTF-8)."""
    out = []
    for ch in text:
        o = ord(ch)
        if ch == "\n":
            out.append("\\n")
        elif ch == "\r":
            out.append("\\r")
        elif ch == "\t":
            out.append("\\t")
        elif o < 0x20 or o == 0x7F:
            out.append("\\x%02X" % o)
        else:
            out.append(ch)
    return "".join(out)


def plain_escape(ch):
    """A character the escaper passes through, as it writes it."""
    return {" ": "\\ ", "#": "\\#", ":": "\\:", "$": "$$"}.get(ch, ch)


def demo_spellings(path, found):
    """Spellings of a refused path to try by hand: raw, and with a backslash
    before each obstacle (for a backslash before '#', ':' or '$', also the
    2N+1 form of the run and '$$')."""
    marks = {i for i, _ in found}
    raw, escaped, doubled = [], [], []
    for i, ch in enumerate(path):
        if i in marks:
            raw.append(ch)
            escaped.append("\\" + ch)
            doubled.append("\\\\" if ch == "\\" else "\\" + ch)
        elif ch in "#:$" and i > 0 and path[i - 1] == "\\" and (i - 1) in marks:
            # The character after an obstacle backslash: raw, then escaped.
            raw.append(ch)
            escaped.append(ch)
            doubled.append("$$" if ch == "$" else "\\" + ch)
        else:
            raw.append(plain_escape(ch) if ch not in "\\" else ch)
            escaped.append(plain_escape(ch) if ch not in "\\" else ch)
            doubled.append(plain_escape(ch) if ch not in "\\" else ch)
    spellings = [("raw", "".join(raw)), ("\\-escaped", "".join(escaped))]
    if any(rule == "\\#:$" for _, rule in found):
        spellings.append(("2N+1", "".join(doubled)))
    return spellings


def demo_path(path, found):
    """The refused path as the demonstration uses it: a leading '~' is a home
    directory only before '/' or a user's name, so it gets a '/'."""
    if any(rule == "~" for _, rule in found) and not path.startswith("~/"):
        return "~/" + path[1:]
    return path


# ----------------------------------------------------------------------------
# The readers.

class Readers:
    """GNU Make and Ninja reading depfiles. Each depfile gets a directory
    w/N (cwd for both tools is the test's root, so the relative names in the
    depfiles resolve). Make runs once per depfile; Ninja runs over all of them
    at once (a handful of processes), and one by one only where a batch
    stops on an error."""

    def __init__(self, root, make, ninja, jobs):
        self.root, self.make, self.ninja, self.jobs = root, make, ninja, jobs
        self.env = {k: v for k, v in os.environ.items()
                    if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "GNUMAKEFLAGS")}
        self.env["LC_ALL"] = "C.UTF-8"
        self.count = 0

    def run(self, args):
        return subprocess.run(args, cwd=self.root, env=self.env, capture_output=True)

    def path(self, *parts):
        return os.path.join(self.root, *parts)

    def write(self, name, data):
        os.makedirs(os.path.dirname(self.path(name)) or self.root, exist_ok=True)
        with open(self.path(name), "wb") as f:
            f.write(data if isinstance(data, bytes) else data.encode())

    def read_all(self, items):
        """items: [(depfile bytes, target, prerequisite)] -> [(make, ninja deps, ninja target)],
        each (ok, what was read or why not)."""
        dirs = []
        for text, target, prerequisite in items:
            self.count += 1
            d = f"w/{self.count}"
            os.makedirs(self.path(d))
            self.write(f"{d}/src.d", text)
            self.write(f"{d}/deps.d", text)  # deps = gcc: Ninja reads it, then deletes it
            dirs.append(d)
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            make = list(pool.map(lambda a: self.make_reads(a[0], a[1][1], a[1][2]), zip(dirs, items)))
        deps = self.ninja_deps(dirs, [i[2] for i in items])
        target = self.ninja_targets(dirs, [i[0] for i in items], [i[1] for i in items])
        return list(zip(make, deps, target))

    # GNU Make ---------------------------------------------------------------

    def make_reads(self, d, target, prerequisite):
        """The depfile is included by a Makefile whose terminal match-anything
        rule prints each target made and its prerequisites; -B makes every one.
        Named as the goal, the target must come with the one prerequisite, and
        that prerequisite (an existing file, made first) with none; and Make's
        default goal must be the target (Make never picks a name that starts
        with '.'), so the rule is an ordinary one."""
        mk = f"{d}/Makefile"
        self.write(mk, f"include {d}/src.d\n$(info \x04$(.DEFAULT_GOAL)\x05)\n{mk} {d}/src.d: ;\n"
                       f"%:: ; @:$(info \x01$@\x02$^\x03)\n")
        # A goal with '=' is a variable on Make's command line: then only the default goal.
        goals = [] if "=" in target else ["--", target]
        r = self.run([self.make, "-r", "-R", "-B", "--no-print-directory", "-f", mk, *goals])
        out = r.stdout.decode("utf-8", "replace")
        if r.returncode != 0:
            err = r.stderr.decode("utf-8", "replace").strip().splitlines()
            return False, f"exit {r.returncode}: {err[-1] if err else ''}"
        got = MAKE_RECORD.findall(out)
        default = re.search(r"\x04(.*?)\x05", out, re.S)
        default = default.group(1) if default else None
        if got != [(prerequisite, ""), (target, prerequisite)]:
            return False, " ".join(f"<{printable(t)}: {printable(p)}>" for t, p in got) or "no rule"
        if (not target.startswith(".") or "/" in target) and default != target:
            return False, f"default goal {printable(default or '')!r}"
        return True, "ok"

    # Ninja, deps = gcc --------------------------------------------------------

    def ninja_deps(self, dirs, prerequisites):
        """One build.ninja, an edge w/N/o per depfile (its depfile w/N/o.d,
        written already; the command does nothing); `ninja -t deps` then lists
        what each edge's depfile named, one per line, indented 4 spaces."""
        f = f"nd{self.count}.ninja"
        lines = [f"builddir = nd{self.count}", "rule gen", "  command = : $out", "  depfile = $out.d",
                 "  deps = gcc"]
        for d in dirs:
            os.replace(self.path(f"{d}/deps.d"), self.path(f"{d}/o.d"))
            lines.append(f"build {d}/o: gen")
        self.write(f, "\n".join(lines) + "\n")
        r = self.run([self.ninja, "-f", f, "-k", "0", f"-j{self.jobs}"])
        failed = {}
        out = (r.stdout + r.stderr).decode("utf-8", "replace").splitlines()
        for i, line in enumerate(out):
            if line.startswith("FAILED: "):
                failed[line[8:].strip()] = " ".join(x for x in out[i + 1:i + 3] if not x.startswith("[")).strip()
        listed, current = {}, None
        for line in self.run([self.ninja, "-f", f, "-t", "deps"]).stdout.decode("utf-8", "replace").split("\n"):
            m = re.match(r"(w/\d+)/o: #deps \d+", line)
            if m:
                current = listed.setdefault(m.group(1), [])
            elif line.startswith("    ") and current is not None:
                current.append(line[4:])
            elif not line:
                current = None
        results = []
        for d, prerequisite in zip(dirs, prerequisites):
            if f"{d}/o" in failed:
                results.append((False, f"ninja failed: {failed[d + '/o']}"))
            elif listed.get(d) != [prerequisite]:
                results.append((False, " ".join(f"<{printable(p)}>" for p in listed.get(d, [])) or "none"))
            else:
                results.append((True, "ok"))
        return results

    # Ninja, plain depfile ------------------------------------------------------

    def ninja_targets(self, dirs, texts, targets):
        """Each depfile as the plain depfile of an edge whose output is its
        target (batches in which no output repeats). After one build, with
        the depfiles put in place only then, `ninja -n -d explain` re-reads
        them: an edge it would run again (its depfile does not mention its
        output first, or mentions what does not exist or is newer) misread."""
        results = [None] * len(dirs)
        batches = []
        for i, t in enumerate(targets):
            if any(c in t for c in "|\n\r\0"):
                results[i] = (False, "not a build.ninja path")
                continue
            for b in batches:
                if t not in b:
                    b[t] = i
                    break
            else:
                batches.append({t: i})
        for b in batches:
            for t, i in b.items():  # every output exists, newer than every scene
                if not os.path.lexists(self.path(t)):
                    self.write(t, b"")
                else:
                    os.utime(self.path(t))
            self.target_batch([(dirs[i], texts[i], t, i) for t, i in b.items()], results)
        return results

    def target_batch(self, members, results):
        self.count += 1
        f, builddir = f"nt{self.count}.ninja", f"nt{self.count}"
        lines = [f"builddir = {builddir}", "rule gen", "  command = : $dep", "  depfile = $dep"]
        for d, _, t, _ in members:
            if os.path.lexists(self.path(f"{d}/dep.d")):
                os.remove(self.path(f"{d}/dep.d"))
            lines += [f"build {t.replace('$', '$$').replace(' ', '$ ').replace(':', '$:')}: gen",
                      f"  dep = {d}/dep.d"]
        self.write(f, "\n".join(lines) + "\n")
        first = self.run([self.ninja, "-f", f, f"-j{self.jobs}"])
        for d, text, _, _ in members:
            self.write(f"{d}/dep.d", text)
        second = self.run([self.ninja, "-f", f, "-n", "-v", "-d", "explain"])
        out = (second.stdout + second.stderr).decode("utf-8", "replace")
        if first.returncode != 0 or second.returncode != 0:
            if len(members) > 1:  # one depfile stopped Ninja: each on its own
                for m in members:
                    self.target_batch([m], results)
                return
            text = (first.stdout + first.stderr).decode("utf-8", "replace") + out
            errors = [x for x in text.splitlines() if "error" in x] or text.strip().splitlines()[-1:]
            results[members[0][3]] = (False, errors[0] if errors else "ninja failed")
            return
        again = set(re.findall(r"\] : (w/\d+)/dep\.d", out))
        for d, _, t, i in members:
            if d in again:
                why = [x.replace("ninja explain: ", "") for x in out.splitlines()
                       if "explain:" in x and (f"{d}/" in x or t in x)]
                results[i] = (False, why[0] if why else "built again")
            else:
                results[i] = (True, "ok")


# ----------------------------------------------------------------------------

class Checks:
    def __init__(self):
        self.passed, self.failures = 0, []

    def check(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failures.append(what)


def label(ch):
    return {"\t": "TAB", " ": "SPACE"}.get(ch, ch)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("phongc")
    ap.add_argument("source_dir")
    ap.add_argument("--make", default=shutil.which("make"))
    ap.add_argument("--ninja", default=shutil.which("ninja"))
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory")
    args = ap.parse_args()
    start = time.monotonic()
    phongc = os.path.abspath(args.phongc)
    studio = os.path.join(args.source_dir, "examples", "studio.json")
    for tool in (args.make, args.ninja):
        if not tool:
            sys.exit("depfile_roundtrip: needs GNU Make and Ninja on PATH (or --make/--ninja)")
    make_version = subprocess.run([args.make, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    ninja_version = subprocess.run([args.ninja, "--version"], capture_output=True, text=True).stdout.strip()
    print(f"depfile round trip: {make_version}, Ninja {ninja_version} (the classification is GNU Make 4.3's "
          f"and Ninja 1.11's)")

    root = tempfile.mkdtemp(prefix="phongc-depfile-")
    checks = Checks()
    jobs = max(2, 2 * (os.cpu_count() or 1))
    readers = Readers(root, args.make, args.ninja, jobs)
    try:
        os.mkdir(os.path.join(root, "cache"), 0o700)
        cache = ["--cache-dir", os.path.join(root, "cache")]
        for sub in ("d", "mt", "w"):
            os.mkdir(os.path.join(root, sub))
        shutil.copyfile(studio, os.path.join(root, "p.json"))

        chars = [chr(c) for c in range(0x20, 0x7F) if chr(c) != "/"] + ["\t"]
        positions = ("start", "mid", "end")
        # Names: <c>zz.json, p<c>q.json, yy<c>.json; -MT targets <c>vv, ww<c> (no two alike).
        pre_names = {"start": lambda c: c + "zz", "mid": lambda c: "p" + c + "q", "end": lambda c: "yy" + c}
        tgt_names = {"start": lambda c: c + "vv", "end": lambda c: "ww" + c}
        cases = []  # dict(kind, key, path or target)
        for c in chars:
            for pos in positions:
                cases.append({"kind": "prereq", "key": (c, pos), "scene": pre_names[pos](c) + ".json"})
            # In the middle of a target: out/p<c>q.frag.spv, the target of p<c>q.json.
            for pos in tgt_names:
                cases.append({"kind": "target", "key": (c, pos), "target": tgt_names[pos](c)})
        multi_prereq = ["a\\ b.json", "a\\\\ b.json", "a\\\\\\ b.json", "a\\b.json", "a\\\\b.json", "pé.json",
                        "p  q.json", "d/dir.json", "p[x]q.json", "p\\#q.json", "p\\:q.json", "p\\$q.json",
                        "p(q).json", "p #:$ q.json", "\\qq2.json"]
        multi_target = ["a\\ b", "a\\\\ b", "a\\b", "té", "a  b", "d/t", "a(b)", "lib(m.o)", "t\\", "t\\\\",
                        "t\\#u", "t\\:u", "t\\$u", "t[x]u", "x:y", "$$u", "~/u", "(b)", "a()", "t*u"]
        for s in multi_prereq:
            cases.append({"kind": "prereq", "key": ("multi", s), "scene": s})
        for t in multi_target:
            cases.append({"kind": "target", "key": ("multi", t), "target": t})

        stems = [os.path.basename(x["scene"])[:-5] for x in cases if x["kind"] == "prereq"]
        assert len(set(stems)) == len(stems), "two scenes with one stem"
        for x in cases:
            if x["kind"] == "prereq":
                x["target"] = "out/" + os.path.basename(x["scene"])[:-5] + ".frag.spv"
                x["depfile"] = "out/" + os.path.basename(x["scene"])[:-5] + ".d"
                x["outputs"] = [x["target"], x["depfile"]]
                shutil.copyfile(studio, os.path.join(root, x["scene"]))
            else:
                x["scene"] = "p.json"
            x["found"] = obstacles(x["scene"], "prerequisite") + obstacles(x["target"], "target")

        # A warm cache: every -MT process then takes milliseconds.
        warm = readers.run([phongc, "build", "p.json", "-o", "warm.spv", *cache])
        checks.check(warm.returncode == 0, f"warm-up build failed: {warm.stderr.decode(errors='replace')}")

        # One process for every prerequisite-side scene.
        batch = [x for x in cases if x["kind"] == "prereq"]
        r = readers.run([phongc, "build", "--out-dir", "out", "-MD", *cache, "--", *[x["scene"] for x in batch]])
        batch_err = r.stderr.decode("utf-8", "replace")
        any_refused = any(x["found"] for x in batch)
        checks.check(r.returncode == (2 if any_refused else 0),
                     f"build --out-dir of {len(batch)} scenes: exit {r.returncode}, expected "
                     f"{2 if any_refused else 0}\n{batch_err[-2000:]}")
        for x in batch:
            x["stderr"], x["rc"] = batch_err, r.returncode

        # One process per target, in parallel.
        def build_target(i_x):
            i, x = i_x
            x["outputs"] = [f"mt/{i}.spv", f"mt/{i}.spv.d"]
            x["depfile"] = x["outputs"][1]
            r = readers.run([phongc, "build", "p.json", "-o", x["outputs"][0], "-MD", f"--MT={x['target']}", *cache])
            x["stderr"], x["rc"] = r.stderr.decode("utf-8", "replace"), r.returncode

        with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
            list(pool.map(build_target, [(i, x) for i, x in enumerate(cases) if x["kind"] == "target"]))

        built = time.monotonic() - start
        # What phongc decided, against SPEC; the readers' work is prepared here
        # and run in parallel below.
        work = []  # (case, what, depfile text, target, prerequisite)
        for x in cases:
            name = x["scene"] if x["kind"] == "prereq" else x["target"]
            where = f"{x['kind']} {printable(name)!r}"
            written = [o for o in x["outputs"] if os.path.lexists(os.path.join(root, o))]
            accepted = os.path.exists(os.path.join(root, x["depfile"]))
            x["accepted"] = accepted
            if not x["found"]:
                checks.check(accepted, f"{where}: refused, but SPEC accepts it\n{x['stderr'][-600:]}")
                if x["kind"] == "target":
                    checks.check(x["rc"] == 0, f"{where}: exit {x['rc']}\n{x['stderr'][-600:]}")
                if accepted:
                    with open(os.path.join(root, x["depfile"]), "rb") as f:
                        x["text"] = f.read()
                    work.append((x, "phongc", x["text"], x["target"], x["scene"]))
                continue
            rules = ", ".join(sorted({r for _, r in x["found"]}))
            checks.check(not accepted, f"{where}: accepted, but SPEC refuses it ({rules})")
            checks.check(x["rc"] == 2, f"{where}: exit {x['rc']}, expected 2")
            checks.check(not written, f"{where}: refused, yet wrote {written}")
            # One P1305 per refused path, naming it and one of its characters with its byte.
            demonstrated = False
            for side, path in (("prerequisite", x["scene"]), ("target", x["target"])):
                found = obstacles(path, side)
                if not found:
                    continue
                pattern = "|".join(re.escape(f"'{printable(path[i])}' (byte {i + 1})") for i, _ in found)
                line = re.compile(r"error: " + re.escape(f"'{printable(path)}' cannot be written in a depfile: ")
                                  + f"(?:{pattern}).* \\[P1305\\]$", re.M)
                checks.check(line.search(x["stderr"]) is not None,
                             f"{where}: no 'error: ... [P1305]' naming {printable(path)!r} and its character:\n"
                             f"{x['stderr'][-600:]}")
                if demonstrated:  # the scene's own path shows the character; its target holds the same
                    continue
                demonstrated = True
                # The refusal is needed: no spelling is read right by both.
                demo = demo_path(path, found)
                dfound = obstacles(demo, side)
                for how, spelling in demo_spellings(demo, dfound):
                    if side == "target":
                        text, tgt, pre = f"{spelling}: p.json\n", demo, "p.json"
                    else:
                        text, tgt, pre = f"h{len(work)}: {spelling}\n", f"h{len(work)}", demo
                    work.append((x, ("demo", side, how, demo, spelling), text.encode(), tgt, pre))
                # What Make's wildcards would find, so that a glob shows.
                decoy = re.sub(r"\[(.)[^\]]*\]", r"\1", demo.replace("*", "X").replace("?", "X"))
                if decoy != demo and not os.path.lexists(os.path.join(root, decoy)):
                    readers.write(decoy, b"")

        # A demonstration's prerequisite exists, as the scenes do, so that
        # only its spelling can make Ninja build again.
        for _, what, _, _, pre in work:
            if what != "phongc" and not os.path.lexists(os.path.join(root, pre)):
                readers.write(pre, b"")
        results = list(zip(work, readers.read_all([(w[2], w[3], w[4]) for w in work])))

        for (x, what, text, target, prerequisite), (make, deps, tgt) in results:
            name = x["scene"] if x["kind"] == "prereq" else x["target"]
            where = f"{x['kind']} {printable(name)!r}"
            if what == "phongc":
                x["make"], x["ninja"] = make, (deps[0] and tgt[0], deps[1] if not deps[0] else tgt[1])
                shown = printable(text.decode("utf-8", "replace").rstrip("\n"))
                checks.check(make[0], f"{where}: GNU Make misreads the depfile {shown!r}: {make[1]}")
                checks.check(deps[0], f"{where}: ninja -t deps misreads the depfile {shown!r}: {deps[1]}")
                checks.check(tgt[0], f"{where}: Ninja (depfile mode) misreads {shown!r}: {tgt[1]}")
            else:
                _, side, how, demo, spelling = what
                both = make[0] and deps[0] and tgt[0]
                x.setdefault("demos", []).append((how, make[0], deps[0] and tgt[0]))
                checks.check(not both, f"{where}: refused, yet GNU Make and Ninja both read the {how} spelling "
                                       f"{printable(spelling)!r} of {printable(demo)!r} ({side})")

        # The table: one row per character, then the multi-character cases.
        def cell(x):
            if x["accepted"]:
                return "acc"
            return "REF"

        def reads(xs, tool):
            out = []
            for x in xs:
                if x["accepted"] and "make" in x:
                    ok = x["make"][0] if tool == "make" else x["ninja"][0]
                    out.append("yes" if ok else "NO")
                elif x.get("demos"):
                    raw = [d for d in x["demos"] if d[0] == "raw"]
                    esc = [d for d in x["demos"] if d[0] != "raw"]
                    idx = 1 if tool == "make" else 2
                    out.append("raw:" + ("yes" if all(d[idx] for d in raw) else "no") + ",\\:" +
                               ("yes" if all(d[idx] for d in esc) else "no"))
                else:
                    out.append("-")
            uniq = []
            for o in out:
                if o not in uniq:
                    uniq.append(o)
            return "/".join(uniq)

        by_key = {}
        for x in cases:
            by_key.setdefault(x["key"][0], []).append(x)
        print()
        print(f"{'char':6} {'prereq s m e':13} {'-MT s e':9} {'make reads':24} {'ninja reads':24} refused because")
        for c in chars:
            xs = by_key[c]
            pre = [next(x for x in xs if x["kind"] == "prereq" and x["key"][1] == p) for p in positions]
            tgt = [next(x for x in xs if x["kind"] == "target" and x["key"][1] == p) for p in tgt_names]
            rules = sorted({r for x in pre + tgt for _, r in x["found"]})
            why = "; ".join(f"{'backslash' if r.startswith(chr(92)) else label(r)}: {reason(r)}" for r in rules)
            print(f"{label(c):6} {' '.join(cell(x) for x in pre):13} {' '.join(cell(x) for x in tgt):9} "
                  f"{reads(pre + tgt, 'make'):24} {reads(pre + tgt, 'ninja'):24} {why}")
        print()
        print(f"{'multi-character case':26} {'':5} {'make reads':24} {'ninja reads':24}")
        for x in by_key["multi"]:
            name = x["scene"] if x["kind"] == "prereq" else x["target"]
            print(f"{x['kind'][:6] + ' ' + printable(name):26} {cell(x):5} {reads([x], 'make'):24} "
                  f"{reads([x], 'ninja'):24}")
        print()
    finally:
        if args.keep:
            print(f"kept {root}")
        else:
            shutil.rmtree(root, ignore_errors=True)

    for f in checks.failures:
        print("FAIL:", f)
    elapsed = time.monotonic() - start
    print(f"({len(cases)} names, {len(work)} depfiles read; {elapsed:.1f} s, of which phongc {built:.1f} s)")
    print(f"{checks.passed} passed, {len(checks.failures)} failed")
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
