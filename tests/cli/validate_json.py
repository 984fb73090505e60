#!/usr/bin/env python3
"""Validates every JSON output of the golden cases against the schemas in docs/schema.

usage: validate_json.py SCHEMA_DIR CASE_DIR...

A case is NAME.args (aipc's arguments) with NAME.out (its standard output) and NAME.code (its
exit status, absent when 0). The output of a case that succeeded is validated by what its
arguments ask for: `compile --target json` against plan.schema.json, `plan`, `translate` and
`agents --format json` against its definitions of the same names, and `compile --target sim -O
output=commands` against sim-commands.schema.json. Fails when a document does not validate, and
when a schema validated nothing (the cases it was written for are gone).
"""
import json
import os
import shlex
import sys

import jsonschema


def kind_of(args):
    words = shlex.split(args)
    command = next((w for w in words if w in ("compile", "plan", "translate", "agents")), None)
    def value(flag):
        for i, w in enumerate(words):
            if w == flag and i + 1 < len(words):
                return words[i + 1]
            if w.startswith(flag + "="):
                return w[len(flag) + 1:]
        return None
    if command == "compile" and value("--target") == "json":
        return ("plan", None)
    if command == "compile" and value("--target") == "sim" and "output=commands" in words:
        return ("sim-commands", None)
    if command in ("plan", "translate", "agents") and value("--format") == "json":
        return ("plan", {"plan": "plan_document", "translate": "translation_document", "agents": "agents"}[command])
    return None


def main():
    schema_dir, case_dirs = sys.argv[1], sys.argv[2:]
    schemas = {}
    for name in ("plan", "sim-commands"):
        with open(os.path.join(schema_dir, name + ".schema.json")) as f:
            schemas[name] = json.load(f)
        jsonschema.Draft7Validator.check_schema(schemas[name])
    counts = {"plan": 0, "sim-commands": 0}
    failures = 0
    for case_dir in case_dirs:
        for entry in sorted(os.listdir(case_dir)):
            if not entry.endswith(".args"):
                continue
            base = os.path.join(case_dir, entry[:-len(".args")])
            if os.path.exists(base + ".code") or not os.path.exists(base + ".out"):
                continue
            with open(base + ".args") as f:
                kind = kind_of(f.read())
            if kind is None:
                continue
            schema_name, definition = kind
            schema = schemas[schema_name]
            if definition:
                schema = {"$ref": "#/definitions/" + definition, "definitions": schema["definitions"]}
            with open(base + ".out") as f:
                try:
                    document = json.load(f)
                except json.JSONDecodeError as e:
                    print(f"{base}.out: not JSON: {e}")
                    failures += 1
                    continue
            errors = sorted(jsonschema.Draft7Validator(schema).iter_errors(document), key=lambda e: list(e.path))
            for e in errors[:5]:
                where = "/".join(str(p) for p in e.path)
                print(f"{base}.out: /{where}: {e.message}")
            failures += 1 if errors else 0
            counts[schema_name] += 1
    for name, n in counts.items():
        print(f"{name}.schema.json: {n} documents validated")
        if n == 0:
            print(f"{name}.schema.json validated no document: its golden cases are missing")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
