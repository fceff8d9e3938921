#!/usr/bin/env python3
"""Holds the published JSON Schemas to what the loader accepts.

Usage: check_schema.py REPO_ROOT

Every examples/*.json and tests/load/data/scene/valid/*.json must be valid
against schemas/scene.schema.json, every tests/load/data/scene/invalid/*.json
invalid; likewise for samples. The same files are loaded by the C++ loader
tests (tests/load/data_files_test.cpp), so the schema and the loader agree on
them. Also checks the schemas' own conventions: "$id", a title and a
description on every property, and "additionalProperties": false on every
object. Exits 77 (skipped under ctest) when python3-jsonschema is missing.
"""
import json
import pathlib
import sys

try:
    from jsonschema import Draft202012Validator
except ImportError:
    print("python3-jsonschema is not installed; skipping", file=sys.stderr)
    sys.exit(77)


# Subschemas under these keywords test an instance; they declare nothing.
CONDITIONS = {"if", "then", "else", "not"}


def walk(node, path, problems):
    """Reports declared properties without title/description and open objects."""
    if isinstance(node, dict):
        if node.get("type") == "object" and node.get("additionalProperties") is not False:
            problems.append(f"{path}: object without \"additionalProperties\": false")
        for name, child in node.get("properties", {}).items():
            for field in ("title", "description"):
                if field not in child:
                    problems.append(f"{path}/properties/{name}: no \"{field}\"")
        for key, child in node.items():
            if key not in CONDITIONS:
                walk(child, f"{path}/{key}", problems)
    elif isinstance(node, list):
        for i, child in enumerate(node):
            walk(child, f"{path}/{i}", problems)


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def check(root, schema_name, valid_files, invalid_files, problems):
    schema_path = root / "schemas" / schema_name
    schema = load(schema_path)
    Draft202012Validator.check_schema(schema)
    if "$id" not in schema:
        problems.append(f"{schema_path}: no \"$id\"")
    walk(schema, str(schema_path) + "#", problems)
    validator = Draft202012Validator(schema)

    if not valid_files or not invalid_files:
        problems.append(f"{schema_name}: no files to check")
    for path in valid_files:
        for error in validator.iter_errors(load(path)):
            problems.append(f"{path}: rejected by {schema_name}: /{'/'.join(map(str, error.path))}: {error.message}")
    for path in invalid_files:
        if validator.is_valid(load(path)):
            problems.append(f"{path}: accepted by {schema_name}, which should reject it")
    return len(valid_files) + len(invalid_files)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1])
    data = root / "tests" / "load" / "data"
    problems = []
    checked = check(root, "scene.schema.json",
                    sorted((root / "examples").glob("*.json")) + sorted((data / "scene" / "valid").glob("*.json")),
                    sorted((data / "scene" / "invalid").glob("*.json")), problems)
    checked += check(root, "samples.schema.json",
                     sorted((data / "samples" / "valid").glob("*.json")),
                     sorted((data / "samples" / "invalid").glob("*.json")), problems)
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        return 1
    print(f"schemas agree with {checked} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
