#!/usr/bin/python3
"""Validates every reflection JSON under a build folder against the committed JSON Schema
(Debian's python3-jsonschema). Usage: check_schema.py SCHEMA OUT_DIR"""
import json
import pathlib
import sys

import jsonschema

schema = json.loads(pathlib.Path(sys.argv[1]).read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
files = sorted(pathlib.Path(sys.argv[2]).glob("*/*.reflect.json"))
passed = failed = 0
for f in files:
    errors = sorted(validator.iter_errors(json.loads(f.read_text())), key=lambda e: list(e.path))
    if errors:
        failed += 1
        print(f"FAIL {f}")
        for e in errors[:10]:
            print(f"    {'/'.join(map(str, e.path)) or '(root)'}: {e.message}")
    else:
        passed += 1
        print(f"pass {f}")
if not files:
    print(f"no *.reflect.json under {sys.argv[2]}")
    failed += 1
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
