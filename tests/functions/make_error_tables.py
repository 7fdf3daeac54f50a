#!/usr/bin/env python3
"""Rewrites the "## Measured error" section of every docs/models/*.md page from
`shadekit test --format json` on the page's function test files: per test, the largest E over
the whole domain (GPU against the double reference, in units of what input rounding forces;
docs/function-tests.md) and the largest and 99th-percentile relative error over the
well-conditioned part (N.L, N.V >= 0.05, where relative error means something), targets with
equal figures on one row. Run from anywhere, with a built shadekit:

    tests/functions/make_error_tables.py [path/to/shadekit]   (default: build/tools/cli/shadekit)

About a minute on the 2-core machine (llvmpipe). The figures are llvmpipe's; the page says so.
"""
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PAGES = {  # page -> its function test files (tests/functions/X.toml)
    "lambert": ["lambert"],
    "toon": ["toon"],
    "phong": ["phong", "phong_normalized"],
    "blinn_phong": ["blinn_phong", "blinn_phong_normalized", "blinn_phong_normalized_approx"],
    "oren_nayar": ["oren_nayar"],
    "ashikhmin_shirley": ["ashikhmin_shirley"],
    "ward": ["ward", "ward_normalized"],
    "cook_torrance": ["cook_torrance", "cook_torrance_walter"],
    "fresnel": ["fresnel"],
}
HEADING = "## Measured error"
END = "Speed against error"


def fmt(v):
    if v is None:
        return "n/a"
    if v == 0:
        return "0"
    return f"{v:.3g}"


def run_tests(shadekit, names):
    env = dict(os.environ)
    env.setdefault("MESA_SHADER_CACHE_DIR", os.path.join(tempfile.gettempdir(), "shadekit-error-tables"))
    files = [os.path.join("tests", "functions", n + ".toml") for n in names]
    p = subprocess.run([shadekit, "test", "--format", "json", "-I", "glsl"] + files, cwd=ROOT, env=env,
                       capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"make_error_tables: shadekit test failed ({p.returncode}): {p.stderr.strip()}")
    return json.loads(p.stdout)["results"]


def table(results):
    rows, order = {}, []
    for r in results:
        key = (r["file"], r["test"])
        cells = (r["verdict"], str(r.get("cases", "")), fmt(r.get("max_E")), fmt(r.get("p99_E")),
                 fmt(r.get("wc_max_rel")), fmt(r.get("wc_p99_rel")), fmt(r.get("max_rel")),
                 f'{r.get("nan", 0)} / {r.get("inf", 0)} / {r.get("negative", 0)}')
        if key not in rows:
            rows[key] = []
            order.append(key)
        for group in rows[key]:  # targets with the same figures share a row
            if group[1] == cells:
                group[0].append(r["target"])
                break
        else:
            rows[key].append([[r["target"]], cells])
    out = ["| test | targets | verdict | cases | max E | p99 E | wc max rel | wc p99 rel | max rel | NaN / Inf / neg |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for key in order:
        for targets, cells in rows[key]:
            out.append(f"| {key[1]} | {', '.join(targets)} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def section(names, results):
    files = ", ".join(f"`tests/functions/{n}.toml`" for n in names)
    cmd = "tests/functions/make_error_tables.py   # or: shadekit test -I glsl " + " ".join(
        f"tests/functions/{n}.toml" for n in names)
    return (f"{HEADING} (llvmpipe, Mesa 22.3.6)\n\n"
            f"From {files}, measured with\n\n```\n{cmd}\n```\n\n"
            "max E / p99 E: over every case of the test (the whole domain, grazing angles and hard cases\n"
            "included), the GPU's error in units of what the rounding of its float inputs alone forces (E <= 16\n"
            "is the goal; docs/function-tests.md). wc max / p99 rel: relative error over the well-conditioned\n"
            "cases only (N.L, N.V >= 0.05), where relative error is meaningful; n/a where a test has none\n"
            "(no N, L inputs, or all grazing). max rel: over values above the test's absolute tolerance and\n1e-30 (below, float arithmetic has no relative precision left; E judges those). NaN /\n"
            "Inf / negative: counts of GPU values.\n\n" + table(results) + "\n\n")


def main():
    shadekit = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "tools", "cli", "shadekit")
    if not os.access(shadekit, os.X_OK):
        sys.exit(f"make_error_tables: no shadekit at {shadekit} (build it, or pass its path)")
    for page, names in PAGES.items():
        path = os.path.join(ROOT, "docs", "models", page + ".md")
        text = open(path, encoding="utf-8").read()
        start = text.find(HEADING)
        end = text.find(END, start)
        if start < 0 or end < 0:
            sys.exit(f"make_error_tables: {path}: no '{HEADING}' section ending at '{END}'")
        new = text[:start] + section(names, run_tests(shadekit, names)) + text[end:]
        tmp = path + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(new)
        os.replace(tmp, path)
        print(f"make_error_tables: {os.path.relpath(path, ROOT)}")


if __name__ == "__main__":
    main()
