#!/usr/bin/env python3
"""Writes the scenes of the "Building at the light limit" table (docs/checking.md) into DIR.

Each light has RGB ambient, diffuse and specular; the material RGB constants.
Time each with: /usr/bin/time -f "%U s %M KB" build/generator/cli/phongc build DIR/NAME.json -o /dev/null
"""
import json
import math
import os
import sys


def scene(directional, point, shininess, precision):
    s = {
        "camera": [0, 1.5, 5],
        "ambient": [0.03, 0.03, 0.04],
        "material": {"ambient": [0.2, 0.2, 0.3], "diffuse": [0.7, 0.6, 0.5], "specular": [0.5, 0.5, 0.4],
                     "shininess": shininess},
        "precision": precision,
    }
    if directional:
        s["directional_lights"] = [
            {"direction": [math.cos(k * 0.1 + 0.3), -1 - 0.25 * (k % 3), math.sin(k * 0.1) - 0.5],
             "ambient": [0.001] * 3, "diffuse": [0.003] * 3, "specular": [0.002] * 3} for k in range(directional)]
    s["point_lights"] = [
        {"position": [2.5 * math.cos(j * 0.1), 0.5 * (j % 4 - 1.5), 2.5 * math.sin(j * 0.1)],
         "ambient": [0.001] * 3, "diffuse": [0.01, 0.012, 0.011], "specular": [0.005] * 3} for j in range(point)]
    return s


CASES = {
    "p256_fp32_int": (0, 256, 16, "fp32"),
    "dp256_fp32_int": (256, 256, 16, "fp32"),
    "dp256_fp32_pow": (256, 256, 12.5, "fp32"),
    "dp256_fp16_pow": (256, 256, 12.5, "fp16"),
    "dp256_fp64_pow": (256, 256, 12.5, "fp64"),
}

if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: limit_scenes.py DIR")
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, args in CASES.items():
        with open(os.path.join(sys.argv[1], name + ".json"), "w") as f:
            json.dump(scene(*args), f)
