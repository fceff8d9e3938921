#!/usr/bin/env python3
"""What phongc_add_shaders costs a consumer project, BATCH against PER_SCENE.

A project of its own for each mode: find_package(phongc COMPONENTS tool) and
one phongc_add_shaders(shaders SCENES <every scene of --scenes> STAGES frag
vert HEADERS EMBED <mode>), configured with Ninja. Timed, by the wall clock,
`ninja shaders` (the shader commands only: what C++ they feed is the same
in both modes):
  clean    the first build after configuring;
  no-op    a second build, nothing changed;
  touched  one scene's time stamp changed, its bytes not;
  edited   one scene's camera moved, so its outputs change.
The repetitions are interleaved (each times both modes in turn); the median,
minimum and maximum are reported. Every build must succeed; after each, the
modes' output directories must hold the same bytes.

usage: bench_add_shaders.py --prefix PREFIX (--scenes DIR | --generate N) [--repetitions 3]
                            [--work DIR] [--jobs N] [--csv FILE] [--report FILE.md]
PREFIX is an installed phongc (cmake --install BUILD --prefix PREFIX).
"""
import argparse
import filecmp
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

MODES = ("BATCH", "PER_SCENE")
STEPS = ("clean", "no-op", "touched", "edited")

PROJECT = """cmake_minimum_required(VERSION 3.25)
project(add_shaders_bench LANGUAGES NONE)
find_package(phongc REQUIRED COMPONENTS tool)
file(GLOB scenes ${{CMAKE_CURRENT_SOURCE_DIR}}/scenes/*.json)
list(SORT scenes)
phongc_add_shaders(shaders SCENES ${{scenes}} STAGES frag vert HEADERS EMBED {mode})
add_custom_target(everything ALL DEPENDS shaders)
"""


def run(command, **kwargs):
    done = subprocess.run(command, capture_output=True, text=True, **kwargs)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(command)}\n{done.stdout}{done.stderr}")
    return done


def timed_build(build, jobs):
    start = time.monotonic()
    done = run(["ninja", "-C", build, f"-j{jobs}", "shaders"])
    seconds = time.monotonic() - start
    commands = sum(1 for line in done.stdout.splitlines() if "phongc:" in line)
    return seconds, commands


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--prefix", required=True)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--scenes", help="a directory of scene files")
    source.add_argument("--generate", type=int, metavar="N",
                        help="N scenes from bench/limit_scenes.py's generator: 0-8 directional and 1-13 point "
                             "lights, shininess 16, 12.5 and 500 and the three tiers in turn")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--work")
    parser.add_argument("--jobs", type=int, default=os.cpu_count())
    parser.add_argument("--csv")
    parser.add_argument("--report")
    args = parser.parse_args()

    if args.generate:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import limit_scenes
        args.scenes = tempfile.mkdtemp(prefix="bench_add_shaders_scenes.")
        for k in range(args.generate):
            scene = limit_scenes.scene(k % 9, 1 + k % 13, (16, 12.5, 500)[k % 3], ("fp16", "fp32", "fp64")[k // 3 % 3])
            with open(os.path.join(args.scenes, f"s{k:02d}.json"), "w") as f:
                json.dump(scene, f)
    scenes = sorted(f for f in os.listdir(args.scenes) if f.endswith(".json"))
    if not scenes:
        sys.exit(f"no scenes in {args.scenes}")
    work = args.work or tempfile.mkdtemp(prefix="bench_add_shaders.")
    env = {k: v for k, v in os.environ.items() if k != "PHONGC_CACHE_DIR"}  # Only the module's own cache.
    times = {(m, s): [] for m in MODES for s in STEPS}
    commands = {}
    for repetition in range(args.repetitions):
        for mode in MODES:
            root = os.path.join(work, mode)
            shutil.rmtree(root, ignore_errors=True)
            source, build = os.path.join(root, "src"), os.path.join(root, "build")
            os.makedirs(os.path.join(source, "scenes"))
            for s in scenes:
                shutil.copy(os.path.join(args.scenes, s), os.path.join(source, "scenes", s))
            with open(os.path.join(source, "CMakeLists.txt"), "w") as f:
                f.write(PROJECT.format(mode=mode))
            run(["cmake", "-S", source, "-B", build, "-G", "Ninja", f"-DCMAKE_PREFIX_PATH={args.prefix}"], env=env)
            victim = os.path.join(source, "scenes", scenes[len(scenes) // 2])
            for step in STEPS:
                if step == "touched":
                    os.utime(victim)
                elif step == "edited":
                    with open(victim) as f:
                        scene = json.load(f)
                    scene["camera"] = [c + 0.125 for c in scene["camera"]]
                    with open(victim, "w") as f:
                        json.dump(scene, f)
                seconds, ran = timed_build(build, args.jobs)
                times[(mode, step)].append(seconds)
                commands[(mode, step)] = ran
        outputs = [os.path.join(work, m, "build", "phongc") for m in MODES]
        # PER_SCENE's depfiles (<stem>.d) are its own; everything else must match.
        depfiles = [f for f in os.listdir(outputs[1]) if f.endswith(".d")]
        compared = filecmp.dircmp(*outputs, ignore=depfiles)
        if compared.diff_files or compared.left_only or compared.right_only:
            sys.exit(f"the modes wrote different files: {compared.diff_files + compared.left_only + compared.right_only}")

    load = os.getloadavg()[0]
    version = run([os.path.join(args.prefix, "bin", "phongc"), "--version"]).stdout.strip().splitlines()[0]
    lines = [
        f"{len(scenes)} scenes from {f'--generate {args.generate}' if args.generate else args.scenes}; STAGES frag vert HEADERS EMBED; `ninja -j{args.jobs} shaders`; "
        f"median of {args.repetitions} interleaved repetitions; PHONGC_CACHE_DIR unset (BATCH uses the build "
        f"tree's cache, which it fills in its clean build)",
        f"Host: {os.cpu_count()} hardware threads; 1-minute load average {load:.2f} at end; {version}",
        "",
        "| step | mode | phongc processes | wall s (median) | min | max |",
        "|---|---|--:|--:|--:|--:|",
    ]
    csv = ["step,mode,processes,median_s,min_s,max_s"]
    for step in STEPS:
        for mode in MODES:
            t = times[(mode, step)]
            row = (step, mode, commands[(mode, step)], statistics.median(t), min(t), max(t))
            lines.append("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} |".format(*row))
            csv.append("{},{},{},{:.4f},{:.4f},{:.4f}".format(*row))
    lines.append("")
    lines.append("The two modes wrote the same files, byte for byte, after every repetition.")
    report = "\n".join(lines) + "\n"
    print(report, end="")
    if args.report:
        with open(args.report, "w") as f:
            f.write(report)
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("\n".join(csv) + "\n")
    if not args.work:
        shutil.rmtree(work)
    return 0


if __name__ == "__main__":
    sys.exit(main())
