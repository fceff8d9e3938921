"""check's reports against the schemas that validate them: a JUnit report
against Jenkins xunit's junit-10.xsd (by xmllint, libxml2-utils), a JSON
report against schemas/check-report.schema.json (by python3-jsonschema; the
schema itself held to the published schemas' conventions,
tests/schema/check_schema.py). One place for both, used by
check_report_test.py on real runs and by tests/cli/check_report_test.cpp on the
hand-made results.

Usage: report_schemas.py junit|json REPORT
Prints what the schema refuses and exits 1; exits 0 when it is valid.
"""
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
JUNIT_SCHEMA = ROOT / "schemas" / "junit-10.xsd"
JSON_SCHEMA_NAME = "check-report.schema.json"

sys.path.insert(0, str(ROOT / "tests" / "schema"))
import check_schema  # noqa: E402 (exits 77 when python3-jsonschema is missing)


def junit_problems(report):
    """What xmllint says against junit-10.xsd; empty when it validates."""
    run = subprocess.run(["xmllint", "--schema", JUNIT_SCHEMA, "--noout", os.fspath(report)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return [] if run.returncode == 0 else [run.stderr.decode("utf-8", "replace")]


def json_problems(report):
    """Where the report breaks schemas/check-report.schema.json, and where the
    schema breaks the conventions of every schema in schemas/."""
    problems = []
    schema_path = ROOT / "schemas" / JSON_SCHEMA_NAME
    schema = check_schema.load(schema_path)
    check_schema.Draft202012Validator.check_schema(schema)
    check_schema.walk(schema, f"{schema_path}#", problems)
    with open(report, "rb") as f:
        document = json.load(f)
    validator = check_schema.Draft202012Validator(schema)
    for error in validator.iter_errors(document):
        problems.append(f"{report}: /{'/'.join(map(str, error.path))}: {error.message}")
    return problems


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("junit", "json"):
        print(__doc__, file=sys.stderr)
        return 2
    problems = (junit_problems if sys.argv[1] == "junit" else json_problems)(sys.argv[2])
    for problem in problems:
        print(problem, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
