#!/usr/bin/env python3
"""What glslang's start-up costs one `phongc build` process, by #version.

glslang builds the built-in symbol tables of every stage its #version has
before it parses a line, in every process. Timed, by the wall clock,
interleaved, R times each:
  - glslangValidator -V on the scene's fragment shader as phongc emits it
    (#version 430) and the same text at #version 450;
  - one `phongc build SCENE -o /dev/null --no-cache` (the whole build);
  - `phongc --version` (the process and its libraries, no glslang).

usage: glslang_startup.py --phongc build/generator/cli/phongc [--scene examples/studio.json]
                          [--repetitions 10] [--report FILE.md]
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--phongc", required=True)
    parser.add_argument("--scene", default=os.path.join(os.path.dirname(__file__), "..", "examples", "studio.json"))
    parser.add_argument("--repetitions", type=int, default=10)
    parser.add_argument("--report")
    args = parser.parse_args()

    with tempfile.TemporaryDirectory() as work:
        emitted = os.path.join(work, "emitted.frag")
        subprocess.run([args.phongc, "build", args.scene, "-o", os.devnull, "--no-cache", "--glsl", emitted],
                       check=True)
        with open(emitted) as f:
            text = f.read()
        version = text.splitlines()[0]
        other = "#version 450" if version != "#version 450" else "#version 430"
        relabelled = os.path.join(work, "relabelled.frag")
        with open(relabelled, "w") as f:
            f.write(text.replace(version, other, 1))
        rows = {
            f"glslangValidator -V, {version} (as emitted)": ["glslangValidator", "-V", emitted, "-o", os.devnull],
            f"glslangValidator -V, {other}": ["glslangValidator", "-V", relabelled, "-o", os.devnull],
            "phongc build SCENE -o /dev/null --no-cache": [args.phongc, "build", args.scene, "-o", os.devnull,
                                                           "--no-cache"],
            "phongc --version": [args.phongc, "--version"],
        }
        times = {name: [] for name in rows}
        for _ in range(args.repetitions):
            for name, command in rows.items():
                times[name].append(timed(command))

    lines = [
        f"Scene {os.path.relpath(args.scene)}; wall clock, median of {args.repetitions} interleaved runs",
        f"Host: {os.cpu_count()} hardware threads; 1-minute load average {os.getloadavg()[0]:.2f} at end",
        "",
        "| process | median ms | min | max |",
        "|---|--:|--:|--:|",
    ]
    for name, t in times.items():
        lines.append(f"| {name} | {statistics.median(t) * 1e3:.0f} | {min(t) * 1e3:.0f} | {max(t) * 1e3:.0f} |")
    report = "\n".join(lines) + "\n"
    print(report, end="")
    if args.report:
        with open(args.report, "w") as f:
            f.write(report)
    return 0


if __name__ == "__main__":
    sys.exit(main())
