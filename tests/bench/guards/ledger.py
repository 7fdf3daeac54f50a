#!/usr/bin/env python3
"""The guard ledger: what each guard of a default model function costs and what it buys.

For every ablation ablate_<model>__<guard> of tests/bench/guards/sk_guards/ablations.glsl
(sk_<model> with that one guard taken out):
  cost  `shadekit bench models --guards --callgrind`: callgrind Ir per evaluation on llvmpipe
        (deterministic) of sk_<model>, of the ablation and of the naive twin; ns/eval from a GPU
        bench JSON where one is given (--gpu-json, e.g. made on the NVIDIA machine);
  buys  sk_<model>'s own function tests (every [[test]] of tests/functions naming it) run on the
        ablation, with sk_<model>'s double reference as the oracle (E against the exact function):
        the tests that fail without the guard, and the largest E.
Writes the markdown page (--out) and prints a closing "N passed, N failed" line for the ledger's own
checks (every ablation compiled, was benched and ran its tests).

  tests/bench/guards/ledger.py --shadekit build/tools/cli/shadekit --out docs/bench/guards/README.md
"""
import argparse
import datetime
import json
import os
import pathlib
import platform
import re
import subprocess
import sys
import tempfile
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[3]
ABLATIONS = ROOT / "tests/bench/guards/sk_guards/ablations.glsl"
FUNCTIONS = ROOT / "tests/functions"
MODULE = "sk_guards/ablations.glsl"


def ablations():
    """[(ablation, sibling, guard)] in file order."""
    out = []
    for m in re.finditer(r"^float (ablate_([a-z_]+?)__([a-z0-9_]+))\(", ABLATIONS.read_text(), re.M):
        out.append((m.group(1), "sk_" + m.group(2), m.group(3)))
    return out


def sibling_tests():
    """sibling function -> [(file, test name)] over tests/functions."""
    tests = {}
    for f in sorted(FUNCTIONS.glob("*.toml")):
        for t in tomllib.loads(f.read_text()).get("test", []):
            tests.setdefault(t["function"], []).append((f, t["name"]))
    return tests


def rewrite(src: pathlib.Path, sibling: str, ablation: str = "") -> str:
    """src's tests of `sibling` alone, as they stand or (`ablation`) run on the ablation against
    sibling's reference; "" if it has none."""
    text = src.read_text()
    parts = re.split(r"(?m)^(?=\[\[test\]\])", text)
    header, blocks = parts[0], parts[1:]
    kept = []
    fn_line = re.compile(r'(?m)^function\s*=\s*"' + re.escape(sibling) + r'"\s*$')
    for b in blocks:
        if not fn_line.search(b):
            continue
        if ablation:
            b = fn_line.sub(f'function = "{ablation}"\noracle = "glsl:{sibling}"', b, count=1)
            b = re.sub(r'(?m)^oracle\s*=\s*"reference"\s*\n', "", b)
        kept.append(b)
    if not kept:
        return ""
    if ablation:
        header = re.sub(r'(?m)^module\s*=\s*"[^"]*"', f'module = "{MODULE}"', header, count=1)
    return header + "".join(kept)


def run(cmd, **kw):
    env = dict(os.environ)
    env.setdefault("MESA_SHADER_CACHE_DIR", str(pathlib.Path(tempfile.gettempdir()) / "shadekit-mesa-cache"))
    return subprocess.run(cmd, cwd=ROOT, env=env, text=True, capture_output=True, **kw)


def test_results(shadekit, files, target, include):
    cmd = [shadekit, "test", "--format", "json", "--target", target, "--failures-dir",
           str(pathlib.Path(tempfile.gettempdir()) / "shadekit-ledger-failures"), "-I", "glsl"]
    for i in include:
        cmd += ["-I", i]
    p = run(cmd + [str(f) for f in files])
    try:
        return json.loads(p.stdout)["results"], p
    except (json.JSONDecodeError, KeyError):
        return None, p


class Tally:
    """Pass / fail counts of checks, for the closing "N passed, N failed" line."""

    def __init__(self, out=sys.stderr):
        self.passed = self.failed = 0
        self.out = out

    def check(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failed += 1
            print(f"FAIL {what}", file=self.out)

    def summary(self):
        print(f"{self.passed} passed, {self.failed} failed")
        return 1 if self.failed else 0


def fmt_e(v):
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.3g}"


def failure(r):
    """What made a test fail, in one line: its first line, failing properties, NaN / Inf / negatives."""
    lines = [l.strip() for l in (r.get("message") or "").splitlines() if l.strip()]
    parts = lines[:1]
    for l in lines[1:]:
        m = re.match(r"([a-z_]+): (\d+) value\(s\) over the bound", l)
        if m and int(m.group(2)) > 0:
            ratio = re.search(r"/ bound ([0-9.e+-]+)", l)
            parts.append(f"{m.group(1)} {m.group(2)} over its bound" + (f" (max {ratio.group(1)}x)" if ratio else ""))
    bad = [f"{r[k]} {k}" for k in ("nan", "inf", "negative") if r.get(k)]
    if bad:
        parts.append(", ".join(bad))
    return "; ".join(parts).replace("|", "/")


def fmt_ir(v):
    return "-" if v is None else f"{v:.1f}"


def bench_rows(report):
    rows = {}
    for r in report.get("models", []):
        if r.get("ok"):
            rows[(r["function"], r["target"])] = r
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--shadekit", default="build/tools/cli/shadekit")
    ap.add_argument("--out", help="markdown page to write")
    ap.add_argument("--target", default="450")
    ap.add_argument("--size", type=int, default=256, help="bench framebuffer side (ns/eval and errors)")
    ap.add_argument("--bench-json", help="an earlier `bench models --guards --callgrind --format json` instead of running it")
    ap.add_argument("--gpu-json", help="`bench models --guards --format json` made on a GPU (ns/eval columns)")
    ap.add_argument("--gpu-name", default="GPU", help="the card of --gpu-json, for the column titles")
    ap.add_argument("--gpu-command", default="shadekit bench models --guards --format json",
                    help="the command that made --gpu-json, for the page")
    ap.add_argument("--only", action="append", default=[], help="only these models (sk_ward, ...)")
    a = ap.parse_args()
    shadekit = str(pathlib.Path(a.shadekit).resolve())

    abl = [x for x in ablations() if not a.only or x[1] in a.only]
    siblings = sorted({s for _, s, _ in abl})
    tally = Tally()
    check = tally.check

    # Cost: one bench run with every sibling, twin and ablation.
    bench_cmd = [shadekit, "bench", "models", "--format", "json", "--target", a.target, "--size", str(a.size),
                 "--frames", "3", "--warmup", "1", "--evals", "8", "--guards", "--no-peers", "--no-uber", "--callgrind",
                 "--callgrind-size", "64"]
    for s in siblings:
        bench_cmd += ["--only", s, "--only", "naive_" + s[3:]]
    for x, _, _ in abl:
        bench_cmd += ["--only", x]
    if a.bench_json:
        bench = json.loads(pathlib.Path(a.bench_json).read_text())
    else:
        print("ledger: " + " ".join(bench_cmd[1:]), file=sys.stderr)
        p = run(bench_cmd)
        if p.returncode != 0:
            sys.stderr.write(p.stderr)
            print(f"ledger: bench failed (exit {p.returncode})", file=sys.stderr)
            return 1
        bench = json.loads(p.stdout)
        if a.out:  # beside the page: a later run can take it as --bench-json
            (pathlib.Path(a.out).parent / "llvmpipe.json").parent.mkdir(parents=True, exist_ok=True)
            (pathlib.Path(a.out).parent / "llvmpipe.json").write_text(p.stdout)
    rows = bench_rows(bench)
    gpu_report = json.loads(pathlib.Path(a.gpu_json).read_text()) if a.gpu_json else {}
    gpu = bench_rows(gpu_report)
    gpu_renderer = gpu_report.get("renderer", "")

    # Buys: the sibling's tests on the sibling (baseline) and on each ablation.
    tests = sibling_tests()
    base = {}
    for s in siblings:
        files = sorted({f for f, _ in tests.get(s, [])})
        with tempfile.TemporaryDirectory() as d:
            own = []
            for f in files:  # the sibling's own tests alone, as they stand
                t = rewrite(f, s)
                if t:
                    own.append(pathlib.Path(d) / f.name)
                    own[-1].write_text(t)
            res, p = test_results(shadekit, own, a.target, [])
            check(res is not None and all(r["verdict"] == "PASS" for r in res), f"{s}: its own tests ({p.stderr[-300:]})")
            base[s] = res or []
    ledger = []
    for x, s, g in abl:
        with tempfile.TemporaryDirectory() as d:
            files = []
            for f in sorted({f for f, _ in tests.get(s, [])}):
                t = rewrite(f, s, x)
                if t:
                    files.append(pathlib.Path(d) / f.name)
                    files[-1].write_text(t)
            res, p = test_results(shadekit, files, a.target, ["tests/bench/guards"])
        check(res is not None and len(res) > 0, f"{x}: its tests ran ({p.stderr[-300:]})")
        check((x, a.target) in rows, f"{x}: benched")
        ledger.append((x, s, g, res or []))

    # The page.
    def ir(fn):
        r = rows.get((fn, a.target))
        return r.get("ir_per_eval") if r else None

    def gns(fn):
        r = gpu.get((fn, "450"))
        return r["ns_per_eval"]["median"] if r else None

    def max_e(res):
        es = [r.get("max_E") for r in res if r.get("max_E") is not None]
        es = [float("inf") if e == "inf" else e for e in es if not isinstance(e, str) or e == "inf"]
        return max(es) if es else None

    out = ["# The guard ledger: what each guard costs and what it buys", ""]
    out.append(f"- command: `tests/bench/guards/ledger.py --target {a.target} --size {a.size}"
               + (f" --bench-json {a.bench_json}" if a.bench_json else "")
               + (f" --gpu-json {a.gpu_json} --gpu-name '{a.gpu_name}' --gpu-command '...'" if a.gpu_json else "")
               + (f" --out {a.out}`" if a.out else "`"))
    made = f"`shadekit {' '.join(bench_cmd[1:])}`" + (f" (an earlier run's output: {a.bench_json})" if a.bench_json else "")
    out.append(f"- cost on llvmpipe: {made}; renderer: {bench.get('renderer', '?')}")
    if a.gpu_json:
        out.append(f"- cost on the {a.gpu_name}: {a.gpu_json}, made by `{a.gpu_command}`; "
                   f"renderer: {gpu_renderer}")
    out.append(f"- buys: the function tests of tests/functions that name the model, target {a.target}, run on the "
               "ablation with the model's double reference as oracle (`oracle = \"glsl:sk_<model>\"`)")
    out.append(f"- machine: {platform.system()} {platform.release()} {platform.machine()}; date: "
               f"{datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC")
    out.append("")
    out.append("Each row takes one guard or accurate form out of a default function "
               "(tests/bench/guards/sk_guards/ablations.glsl) and keeps everything else. \"Ir the guard costs\" is the "
               "function's callgrind Ir/eval minus the ablation's; \"tests failed without it\" counts the model's own "
               "function tests that the ablation fails (of those run), with the worst E among them (E: the error in "
               "units of what input rounding alone forces; the tests' goal is E <= 16, docs/function-tests.md). "
               "The naive twin (tests/bench/naive) takes every guard out at once; the issue's goal is at most "
               "1.10x its Ir. Two programs that differ by one guard are not laid out alike by the compiler: "
               "the Ir differences carry a few tenths to a few Ir of code-generation noise (sk_cook_torrance's G by "
               "cases measured 1.0 here and 3.3 once taken out of the shipped function), and ns/eval on the GPU "
               "differ by about 0.01 from run to run (a row faster with the guard than without is that noise).")
    out.append("")
    gpu_col = f" | {a.gpu_name} ns/eval ours / without" if a.gpu_json else ""
    out.append("| function | guard taken out | Ir/eval ours / without | Ir the guard costs | tests failed without it | "
               f"max E of its tests, ours / without{gpu_col} |")
    out.append("|---|---|---|---|---|---|" + ("---|" if a.gpu_json else ""))
    for x, s, g, res in ledger:
        io, ia = ir(s), ir(x)
        fails = [r for r in res if r["verdict"] != "PASS"]
        worst = ""
        if fails:
            w = max(fails, key=lambda r: (r.get("max_E") if isinstance(r.get("max_E"), (int, float)) else 1e300))
            e = w.get("max_E") if w.get("max_E") is not None or not w.get("nan") else "inf"
            worst = f" (worst: {w['test']}, E {fmt_e(e)}: {failure(w)})"
        row = (f"| {s} | {g} | {fmt_ir(io)} / {fmt_ir(ia)} | "
               f"{(f'{io - ia:+.1f}' if io is not None and ia is not None else '-')} | "
               f"{len(fails)} of {len(res)}{worst} | {fmt_e(max_e(base.get(s, [])))} / {fmt_e(max_e(res))}")
        if a.gpu_json:
            go, ga = gns(s), gns(x)
            row += f" | {fmt_e(go)} / {fmt_e(ga)}"
        out.append(row + " |")
    out.append("")
    out.append("Per model: Ir/eval of the default function, of its naive twin and the issue's 1.10x budget, and the "
               "Ir of the guards whose removal fails a test (those the tests say earn their place):")
    out.append("")
    out.append("| function | Ir ours | Ir twin | 1.10x budget | Ir over budget | Ir of the guards that fail tests without them |")
    out.append("|---|---|---|---|---|---|")
    for s in siblings:
        io, it = ir(s), ir("naive_" + s[3:])
        earned = sum(ir(s) - ir(x) for x, s2, g, res in ledger
                     if s2 == s and any(r["verdict"] != "PASS" for r in res) and ir(x) is not None and io is not None)
        if io is None or it is None:
            out.append(f"| {s} | {fmt_e(io)} | {fmt_e(it)} | - | - | {earned:.1f} |")
            continue
        out.append(f"| {s} | {io:.1f} | {it:.1f} | {1.1 * it:.1f} | {io - 1.1 * it:+.1f} | {earned:.1f} |")
    out.append("")
    text = "\n".join(out) + "\n"
    if a.out:
        pathlib.Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        pathlib.Path(a.out).write_text(text)
    else:
        sys.stdout.write(text)
    return tally.summary()


if __name__ == "__main__":
    sys.exit(main())
