#!/usr/bin/env python3
"""The published schemas and the loader give every file the same verdict.

Usage: agreement.py REPO_ROOT LOAD_VERDICT [-v]

Runs every scene and samples file under tests/ and examples/ (any *.json;
a file is a samples file when a folder on its path is named "samples", a
scene otherwise), and a few made here (files too large to keep in the
repository), through python3-jsonschema with schemas/scene.schema.json or
schemas/samples.schema.json and through the loader (LOAD_VERDICT, built from
tests/schema/load_verdict.cpp), and requires the same verdict: accepted by
both, or refused by both. A text that is no JSON document counts as refused
by the schema. The exceptions are files that declare, by their name, a rule
the schema cannot say (schema_rules.RULES, each with its reason): the loader
must refuse those. Every such rule must be exercised by at least one file.
-v lists every file's verdicts. Exits 77 (skipped under ctest) when
python3-jsonschema is missing.
"""
import json
import pathlib
import subprocess
import sys
import tempfile

try:
    from jsonschema import Draft202012Validator
    from jsonschema.exceptions import best_match
except ImportError:
    print("python3-jsonschema is not installed; skipping", file=sys.stderr)
    sys.exit(77)

import schema_rules

MIB = 1 << 20
MAX_SAMPLES = 65536


def kind_of(path):
    return "samples" if "samples" in pathlib.Path(path).parent.parts else "scene"


def found_files(root):
    files = sorted((root / "examples").rglob("*.json")) + sorted((root / "tests").rglob("*.json"))
    return [path for path in files if path.is_file()]


def padded(text, size):
    """`text` (a JSON object) padded with spaces before its closing brace to `size` bytes."""
    data = text.encode()
    assert data.endswith(b"}") and len(data) <= size
    return data[:-1] + b" " * (size - len(data)) + b"}"


def made_files(folder):
    """Files too large to keep in the repository, at the limits; their paths."""
    folder = pathlib.Path(folder)
    scene = '{"camera": [0, 0, 1], "material": {"diffuse": 1}}'
    sample = '{"position": [0, 0, 0], "normal": [0, 0, 1]}'

    def samples(n):
        return '{"samples": [\n' + ",\n".join([sample] * n) + "\n]}\n"

    made = {
        "scene/valid/file_size_1mib.json": padded(scene, MIB),
        "scene/invalid/file_size_over_1mib.json": padded(scene, MIB + 1),
        "samples/valid/samples_65536.json": samples(MAX_SAMPLES).encode(),
        "samples/invalid/samples_65537.json": samples(MAX_SAMPLES + 1).encode(),
    }
    out = []
    for name, data in made.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
        out.append(path)
    return out


def loader_verdicts(load_verdict, kind, paths):
    """{path: (accepted, first diagnostic)} from the loader."""
    verdicts = {}
    chunk = 100
    for start in range(0, len(paths), chunk):
        batch = [str(p) for p in paths[start:start + chunk]]
        result = subprocess.run([load_verdict, kind] + batch, capture_output=True, check=True)
        for line in result.stdout.decode("utf-8", "backslashreplace").splitlines():
            fields = line.split("\t")
            verdicts[fields[0]] = (fields[1] == "ok", fields[2] if len(fields) > 2 else "")
    missing = set(map(str, paths)) - set(verdicts)
    if missing:
        raise RuntimeError(f"load_verdict gave no verdict for {sorted(missing)}")
    return verdicts


def schema_verdict(validator, path):
    """(accepted, why not) from the schema."""
    try:
        instance = schema_rules.read_instance(path)
    except schema_rules.NotJson as e:
        return False, str(e)
    # The first error is enough to explain a refusal; looking for all of them
    # can take long (a list of 65537 samples).
    error = next(validator.iter_errors(instance), None)
    if error is None:
        return True, ""
    error = best_match([error])  # Into a oneOf's or anyOf's own errors.
    message = error.message if len(error.message) <= 200 else error.message[:200] + "..."
    return False, f"{error.json_path}: {message}"


def show(accepted, why):
    return "accepted" if accepted else f"refused ({why})"


def main():
    args = [a for a in sys.argv[1:] if a != "-v"]
    verbose = "-v" in sys.argv[1:]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(args[0]).resolve()
    load_verdict = args[1]
    validators = {}
    for kind in ("scene", "samples"):
        schema = json.loads((root / "schemas" / f"{kind}.schema.json").read_text(encoding="utf-8"))
        Draft202012Validator.check_schema(schema)
        validators[kind] = Draft202012Validator(schema)

    with tempfile.TemporaryDirectory(prefix="phongc-agreement-") as made:
        files = [(path, kind_of(path.relative_to(root))) for path in found_files(root)]
        files += [(path, kind_of(path.relative_to(made))) for path in made_files(made)]
        problems = []
        exercised = set()
        agreed = declared = 0
        for kind in ("scene", "samples"):
            paths = [path for path, k in files if k == kind]
            loader = loader_verdicts(load_verdict, kind, paths)
            for path in paths:
                name = path.relative_to(root) if path.is_relative_to(root) else path.relative_to(made)
                loader_ok, loader_why = loader[str(path)]
                schema_ok, schema_why = schema_verdict(validators[kind], path)
                rule = schema_rules.declared_rule(path)
                if verbose:
                    print(f"{name} [{kind}]{f' ({rule.name})' if rule else ''}: loader {show(loader_ok, loader_why)}; "
                          f"schema {show(schema_ok, schema_why)}")
                if rule is not None:
                    declared += 1
                    exercised.add(rule.name)
                    if loader_ok:
                        problems.append(f"{name}: declared to exercise '{rule.name}', but the loader accepts it "
                                        f"(the schema: {show(schema_ok, schema_why)})")
                    elif "valid" in path.parent.parts:
                        problems.append(f"{name}: declares '{rule.name}', a rule it breaks, from a valid/ folder")
                elif loader_ok != schema_ok:
                    problems.append(f"{name}: the loader and {kind}.schema.json disagree: loader "
                                    f"{show(loader_ok, loader_why)}; schema {show(schema_ok, schema_why)}")
                else:
                    agreed += 1
        for rule in schema_rules.RULES:
            if rule.name not in exercised:
                problems.append(f"rule '{rule.name}': no file exercises it (a file named {rule.prefixes[0]}*.json)")

    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print(f"{len(problems)} problem(s) in {len(files)} files", file=sys.stderr)
        return 1
    print(f"the schemas and the loader agree on {agreed} files; {declared} more exercise rules the schemas cannot say: "
          + ", ".join(rule.name for rule in schema_rules.RULES))
    return 0


if __name__ == "__main__":
    sys.exit(main())
