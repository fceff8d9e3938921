"""The loader's rules that the published JSON Schemas cannot say, and how a
file is read into the instance a schema validates.

Shared by check_schema.py (the schemas against the data files' verdicts) and
agreement.py (the schemas against the loader). A file declares the rule it
exercises by its name: a file whose name (without ".json") starts with one of
a rule's prefixes exercises that rule. The loader must refuse such a file;
what the schema makes of it is not compared, since the schema cannot say the
rule. Every other file must get the same verdict from both.
"""
import json
import pathlib
from dataclasses import dataclass


@dataclass(frozen=True)
class Rule:
    name: str
    reason: str  # Why JSON Schema 2020-12 cannot say it.
    prefixes: tuple  # File-name prefixes that declare the rule.


RULES = (
    Rule("count-values-agree",
         "a light list's 'count' must equal the number of its 'values': JSON Schema has no keyword relating a "
         "number to an array's length. (With 'count' bounded to 0..256 it could be spelt out as 257 if/then "
         "cases, one per count, at the price of a schema several times larger and editor messages that list "
         "257 alternatives; the loader says it instead.)",
         ("count_values_disagree",)),
    Rule("duplicate-keys",
         "a key may appear once in an object: a schema validates the parsed value, in which the parser has "
         "already kept one of the repeated members (Python's json keeps the last).",
         ("duplicate_key",)),
    Rule("nul-byte",
         "the text must hold no NUL byte: a rule on bytes, beneath the JSON value a schema sees (an unescaped "
         "NUL is no JSON text either, so a validator's parser refuses it too).",
         ("nul_byte",)),
    Rule("trailing-content",
         "nothing but whitespace may follow the top-level value: a rule on the text, not on the value (a "
         "validator's parser refuses it too: Python's json reports 'Extra data').",
         ("trailing_content",)),
    Rule("nesting-depth",
         "at most 64 nested arrays and objects: JSON Schema has no keyword for depth (the schemas' structure "
         "nests a few levels only, so a deeper document fails them anyway, for another reason).",
         ("nesting_too_deep",)),
    Rule("file-size",
         "a scene file holds at most 1 MiB (1048576 bytes): JSON Schema constrains values, not the length of "
         "the text (the file is made by agreement.py, to keep 1 MiB out of the repository).",
         ("file_size_over",)),
    Rule("unpaired-surrogate",
         "a \\u escape of an unpaired UTF-16 surrogate (\"\\ud800\") is well-formed JSON text but no Unicode "
         "string (RFC 8259 section 8.2); the loader's parser refuses it, a validator sees whatever its parser "
         "made of it (Python's json keeps the lone surrogate, a string like any other).",
         ("unpaired_surrogate",)),
)


def declared_rule(path):
    """The rule a file declares it exercises, or None."""
    stem = pathlib.Path(path).stem
    for rule in RULES:
        if stem.startswith(rule.prefixes):
            return rule
    return None


class NotJson(Exception):
    """The text is no JSON document a schema could validate."""


def _refuse_constant(name):
    raise NotJson(f"{name} is not JSON")


def read_instance(path):
    """The JSON value in the file, as a validator reading it would see it.

    UTF-8, with an optional byte order mark (which the loader skips too);
    NaN and Infinity, which Python's json accepts, are not JSON. Raises
    NotJson when there is no JSON value to validate.
    """
    data = pathlib.Path(path).read_bytes()
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return json.loads(data.decode("utf-8"), parse_constant=_refuse_constant)
    except UnicodeDecodeError as e:
        raise NotJson(f"not UTF-8: {e}") from None
    except json.JSONDecodeError as e:
        raise NotJson(f"invalid JSON: {e}") from None
    except RecursionError:
        raise NotJson("nested too deeply for Python's json") from None
