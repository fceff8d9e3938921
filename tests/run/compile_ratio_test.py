#!/usr/bin/env python3
"""The driver's compile of an fp64 probe stays within a small factor of its
fp32 twin's: a 16 + 16-light scene (bench/limit_scenes.py's generator,
shininess 500, so fp64 takes the stable power: phongc's own exp and log1p),
each tier run by `phongc run` in turn, a fresh process each time with Mesa's
disk cache off, so that every creation is cold; the median of each tier's
driver compile (vkCreateComputePipelines + the first dispatch, where lavapipe
generates the machine code), their ratio at most 3. Loops in the fp64
library once made this ratio over 100 (the compile grew with loops times
function size); the ratio, not a time, so that a slower machine passes.

Usage: compile_ratio_test.py PHONGC SOURCE_DIR
Exits 77 (skipped under ctest) where the driver's disk cache is not Mesa's:
phongc cannot turn another driver's off, so its creations may not be cold.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

PHONGC, SOURCE_DIR = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(SOURCE_DIR, "bench"))
import limit_scenes  # noqa: E402

LIGHTS = 16
SHININESS = 500  # The stable power in fp64; fp32 takes it too.
ROUNDS = 3       # Each tier this many times, alternating: a busy stretch of the machine slows both alike.
MAX_RATIO = 3
SAMPLES = {"samples": [{"position": [0.1, 0.2, 0.3], "normal": [0, 1, 0]}]}

# Cold: Mesa's disk cache off. Without the validation layer, which would
# time its own checks with the driver's.
ENVIRONMENT = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true", PHONGC_VALIDATION="0")


def compile_seconds(scene, samples):
    """`phongc run`'s pipeline creation, checked cold: (total, create, first use)."""
    run = subprocess.run([PHONGC, "run", scene, "--samples", samples], env=ENVIRONMENT, capture_output=True,
                         text=True, timeout=600)
    if run.returncode != 0:
        sys.exit(f"phongc run {scene} failed ({run.returncode}):\n{run.stderr}")
    out = json.loads(run.stdout)
    cache = out["driver_shader_cache"]
    if cache["disk"] != "off":
        print(f"the driver's disk cache is {cache['disk']} ({cache['reason']}): not Mesa's, so not turned off; "
              "skipping", file=sys.stderr)
        sys.exit(77)
    creation = out["pipeline_creation"]
    if not creation["cold"]:
        sys.exit(f"{scene}: not a cold creation: {creation}")
    return creation["seconds"], creation["create_seconds"], creation["first_use_seconds"]


def main():
    with tempfile.TemporaryDirectory(prefix="phongc_compile_ratio_") as tmp:
        samples = os.path.join(tmp, "samples.json")
        with open(samples, "w") as f:
            json.dump(SAMPLES, f)
        scenes = {}
        for tier in ("fp32", "fp64"):
            scenes[tier] = os.path.join(tmp, f"lights_{LIGHTS}_{LIGHTS}_{tier}.json")
            with open(scenes[tier], "w") as f:
                json.dump(limit_scenes.scene(LIGHTS, LIGHTS, SHININESS, tier), f)
        times = {"fp32": [], "fp64": []}
        for _ in range(ROUNDS):
            for tier in times:
                times[tier].append(compile_seconds(scenes[tier], samples))
    medians = {tier: statistics.median(t[0] for t in runs) for tier, runs in times.items()}
    ratio = medians["fp64"] / medians["fp32"]
    for tier, runs in times.items():
        parts = ", ".join(f"{total * 1e3:.0f} ms ({create * 1e3:.0f} + {first * 1e3:.0f})"
                          for total, create, first in runs)
        print(f"{tier}: driver compile {parts}; median {medians[tier] * 1e3:.0f} ms")
    print(f"fp64 / fp32 = {ratio:.2f} (at most {MAX_RATIO})")
    if ratio > MAX_RATIO:
        print(f"FAIL: the fp64 probe of {LIGHTS} + {LIGHTS} lights takes {ratio:.1f} times its fp32 twin's compile",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
