#!/usr/bin/env python3
"""Holds the published JSON Schemas to what the loader accepts.

Usage: check_schema.py REPO_ROOT

Every examples/*.json and tests/load/data/scene/valid/*.json must be valid
against schemas/scene.schema.json, every tests/load/data/scene/invalid/*.json
invalid (a text that is no JSON document counts as invalid), except invalid
files that declare a rule the schema cannot say (schema_rules.RULES);
likewise for samples. The same files are loaded by the C++ loader tests
(tests/load/data_files_test.cpp), and agreement.py compares the schemas with
the loader itself on every file. Also checks the schemas' own conventions: an
"$id" that is an https URL, a title and a description on every property, and
"additionalProperties": false on every object. Exits 77 (skipped under ctest)
when python3-jsonschema is missing.
"""
import json
import pathlib
import sys
import urllib.parse

try:
    from jsonschema import Draft202012Validator
except ImportError:
    print("python3-jsonschema is not installed; skipping", file=sys.stderr)
    sys.exit(77)

import schema_rules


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
    # Editors take a schema's identifier for a URL (VS Code, JetBrains: "$schema"
    # in the document names it); it need not resolve.
    schema_id = urllib.parse.urlsplit(schema.get("$id", ""))
    if schema_id.scheme != "https" or not schema_id.netloc or not schema_id.path.endswith("/" + schema_name):
        problems.append(f"{schema_path}: \"$id\" is not an https URL ending in /{schema_name}")
    walk(schema, str(schema_path) + "#", problems)
    validator = Draft202012Validator(schema)

    if not valid_files or not invalid_files:
        problems.append(f"{schema_name}: no files to check")
    checked = 0
    for path in valid_files:
        try:
            instance = schema_rules.read_instance(path)
        except schema_rules.NotJson as e:
            problems.append(f"{path}: {e}")
            continue
        for error in validator.iter_errors(instance):
            problems.append(f"{path}: rejected by {schema_name}: /{'/'.join(map(str, error.path))}: {error.message}")
        checked += 1
    for path in invalid_files:
        if schema_rules.declared_rule(path) is not None:
            continue  # The schema cannot say the rule it breaks.
        try:
            instance = schema_rules.read_instance(path)
        except schema_rules.NotJson:
            checked += 1
            continue
        if validator.is_valid(instance):
            problems.append(f"{path}: accepted by {schema_name}, which should reject it")
        checked += 1
    return checked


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
