#!/usr/bin/env python3
"""Per-model results of the function tests on several backends, as a Markdown table
(docs/browser-backend.md). Each input is `LABEL=FILE`, FILE the output of
`shadekit test --format json ...`; a model's row gathers its test files (lambert.toml,
metamorphic_lambert.toml, ...) and, per input and target, says tests passed / run and the
largest E (error in units of the input sensitivity S, docs/function-tests.md).

  model_table.py "ANGLE/SwiftShader=browser.json" "llvmpipe=egl.json" > table.md
"""
import json
import re
import sys
from collections import defaultdict


def model_of(path):
    stem = re.sub(r"\.toml$", "", path.rsplit("/", 1)[-1])
    return re.sub(r"^metamorphic_", "", stem)


def main(args):
    if not args:
        sys.exit(__doc__)
    columns, cells, models = [], defaultdict(lambda: [0, 0, None]), set()
    for arg in args:
        label, _, path = arg.partition("=")
        if not path:
            sys.exit(f"model_table.py: expected LABEL=FILE, got '{arg}'")
        with open(path) as f:
            results = json.load(f)["results"]
        for r in results:
            if r["verdict"] == "SKIP":
                continue
            col = f"{label} {r['target']}"
            if col not in columns:
                columns.append(col)
            m = model_of(r["file"])
            models.add(m)
            c = cells[(m, col)]
            c[1] += 1
            c[0] += r["verdict"] == "PASS"
            if "max_E" in r and r["max_E"] is not None:
                c[2] = r["max_E"] if c[2] is None else max(c[2], r["max_E"])
    print("| model | " + " | ".join(columns) + " |")
    print("|---|" + "---|" * len(columns))
    totals = {col: [0, 0] for col in columns}
    for m in sorted(models):
        row = []
        for col in columns:
            p, n, e = cells.get((m, col), (0, 0, None))
            totals[col][0] += p
            totals[col][1] += n
            row.append("–" if n == 0 else f"{p}/{n}" + ("" if e is None else f", E {e:.3g}"))
        print(f"| {m} | " + " | ".join(row) + " |")
    print("| **all** | " + " | ".join(f"**{p}/{n}**" for p, n in totals.values()) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
