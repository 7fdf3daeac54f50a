#!/usr/bin/env python3
"""Conformance of shadekit's .shader_test runner against piglit's own shader_runner.

Opt-in (target `piglit-conformance`, or run directly): every .shader_test file of Debian's
piglit under tests/ and generated_tests/ spec/glsl-1.10, glsl-1.20 and glsl-1.30 execution/
(4,758 files in piglit 0~git20220119), run by piglit's shader_runner (one process per file)
and by shadekit's piglit_run (one process per 200 files). Prints a table by directory (files,
run, skipped, agree), the skip reasons by count, every disagreement, and both runners' time
per file.

piglit's verdicts are cached in BUILD/piglit-verdicts.tsv, keyed by the piglit package
version: they depend on piglit and Mesa alone, and take ~18 minutes to make on 2 cores.

  tests/piglit/conformance.py --build build [--jobs N] [--sample N --seed S] [--markdown F]
"""
import argparse
import collections
import concurrent.futures as cf
import os
import random
import re
import subprocess
import sys
import tempfile
import time

PIGLIT_ROOT = "/usr/lib/x86_64-linux-gnu/piglit"
VERSIONS = ("1.10", "1.20", "1.30")
CHUNK = 200


def piglit_version():
    out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "piglit"], capture_output=True, text=True)
    return out.stdout.strip() if out.returncode == 0 else ""


def subset_files(root):
    files = []
    for top in ("tests", "generated_tests"):
        for v in VERSIONS:
            d = os.path.join(root, top, "spec", "glsl-" + v, "execution")
            for dirpath, _, names in os.walk(d):
                files += [os.path.join(dirpath, n) for n in names if n.endswith(".shader_test")]
    return sorted(files)


def group_of(path, root):
    """tests/spec/glsl-1.20/execution/<first folder> (or the execution folder itself)."""
    rel = os.path.relpath(path, root).split(os.sep)
    i = rel.index("execution")
    return "/".join(rel[: i + 2]) if len(rel) > i + 2 else "/".join(rel[: i + 1])


CACHE_DIR = None  # --ours-cache: piglit_run's Mesa shader cache, empty at the start of the run


def env():
    e = dict(os.environ)
    if CACHE_DIR:
        e.pop("MESA_SHADER_CACHE_DISABLE", None)
        e["MESA_SHADER_CACHE_DIR"] = CACHE_DIR
    else:
        e["MESA_SHADER_CACHE_DISABLE"] = "true"  # both runners compile every shader afresh
    e["PIGLIT_PLATFORM"] = "surfaceless_egl"
    return e


def run_piglit_one(sr, f):
    t0 = time.monotonic()
    try:
        p = subprocess.run([sr, f, "-auto", "-fbo"], cwd=os.path.dirname(f), env=env(),
                           capture_output=True, text=True, errors="replace", timeout=60)
        m = re.findall(r'PIGLIT: \{"result": "([a-z]+)"', p.stdout)
        v = m[-1] if m else "crash"
    except subprocess.TimeoutExpired:
        v = "timeout"
    return f, v, time.monotonic() - t0


def piglit_verdicts(files, root, cache, jobs, refresh):
    version = piglit_version()
    have = {}
    if os.path.exists(cache) and not refresh:
        with open(cache) as fh:
            head = fh.readline().rstrip("\n")
            if head == "# piglit " + version:
                for line in fh:
                    v, sec, rel = line.rstrip("\n").split("\t", 2)
                    have[os.path.join(root, rel)] = (v, float(sec))
    todo = [f for f in files if f not in have]
    if todo:
        sr = os.path.join(root, "bin", "shader_runner")
        print(f"piglit: running shader_runner on {len(todo)} files ({jobs} at a time)...", file=sys.stderr)
        with cf.ThreadPoolExecutor(jobs) as ex:
            for f, v, sec in ex.map(lambda f: run_piglit_one(sr, f), todo):
                have[f] = (v, sec)
        tmp = cache + ".tmp"
        with open(tmp, "w") as fh:
            fh.write("# piglit " + version + "\n")
            for f in sorted(have):
                fh.write(f"{have[f][0]}\t{have[f][1]:.4f}\t{os.path.relpath(f, root)}\n")
        os.replace(tmp, cache)
    return {f: have[f] for f in files}


def run_ours_chunk(runner, chunk):
    t0 = time.monotonic()
    p = subprocess.run([runner, "--timeout", "20", *chunk], env=env(), capture_output=True,
                       text=True, errors="replace")
    out = {}
    for line in p.stdout.splitlines():
        parts = line.split(" ", 2)
        if len(parts) >= 2 and parts[0] in ("PASS", "FAIL", "SKIP"):
            out[parts[1]] = (parts[0].lower(), parts[2] if len(parts) > 2 else "")
    for f in chunk:  # a file the child never reported: a crash of the whole chunk
        out.setdefault(f, ("fail", f"no verdict (piglit_run exit {p.returncode}): {p.stderr[-300:]}"))
    return out, time.monotonic() - t0


def verdict_class(v):
    """piglit's verdict in shadekit's terms: a crash (or a timeout) is a failure."""
    return "fail" if v in ("crash", "timeout") else v


def skip_reason_key(msg):
    """'(line 12) unsupported command 'frustum ...'' -> 'command frustum'."""
    msg = re.sub(r"^\(line \d+\) ", "", msg)
    m = re.match(r"unsupported command '(\S+(?: \S+)?)", msg)
    if m:
        return "command " + m.group(1)
    m = re.match(r"unsupported (section|requirement) '?\[?([^'\]]*)", msg)
    if m:
        return m.group(1) + " " + " ".join(m.group(2).split()[:2])
    return " ".join(msg.split()[:6])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--jobs", type=int, default=1, help="processes at a time, for both runners")
    ap.add_argument("--sample", type=int, default=0, help="a seeded random sample of N files")
    ap.add_argument("--seed", type=int, default=1234)
    ap.add_argument("--markdown", help="also write the table as Markdown to this file")
    ap.add_argument("--root", default=PIGLIT_ROOT)
    ap.add_argument("--refresh-piglit", action="store_true",
                    help="run shader_runner again (verdicts and times) instead of reading the cache")
    ap.add_argument("--ours-cache", action="store_true",
                    help="piglit_run with a Mesa shader cache that starts empty (shared by the run's "
                         "files, deleted after); shader_runner always runs without one")
    a = ap.parse_args()
    runner = os.path.join(a.build, "tests", "piglit", "piglit_run")
    if not os.access(runner, os.X_OK):
        sys.exit(f"conformance: build piglit_run first: cmake --build {a.build} --target piglit_run")
    if not os.path.exists(os.path.join(a.root, "bin", "shader_runner")):
        sys.exit("conformance: Debian's piglit is not installed (apt-get install piglit)")
    files = subset_files(a.root)
    if a.sample:
        random.seed(a.seed)
        files = sorted(random.sample(files, min(a.sample, len(files))))
    pig = piglit_verdicts(files, a.root, os.path.join(a.build, "piglit-verdicts.tsv"), a.jobs, a.refresh_piglit)

    global CACHE_DIR
    tmp_cache = tempfile.TemporaryDirectory(prefix="sk-conformance-cache-") if a.ours_cache else None
    CACHE_DIR = tmp_cache.name if tmp_cache else None
    t0 = time.monotonic()
    ours = {}
    chunks = [files[i:i + CHUNK] for i in range(0, len(files), CHUNK)]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for out, _ in ex.map(lambda c: run_ours_chunk(runner, c), chunks):
            ours.update(out)
    ours_s = time.monotonic() - t0
    CACHE_DIR = None
    if tmp_cache:
        tmp_cache.cleanup()
    piglit_s = sum(s for _, s in pig.values())

    rows = collections.OrderedDict()
    skips = collections.Counter()
    skip_groups = collections.defaultdict(collections.Counter)
    dis = []
    crash_as_fail = []
    for f in files:
        g = group_of(f, a.root)
        r = rows.setdefault(g, [0, 0, 0, 0])
        r[0] += 1
        v, msg = ours[f]
        if v == "skip":
            r[2] += 1
            k = skip_reason_key(msg)
            skips[k] += 1
            skip_groups[g][k] += 1
            continue
        r[1] += 1
        if v == verdict_class(pig[f][0]):
            r[3] += 1
        else:
            dis.append((f, pig[f][0], v, msg))
        if v == "fail" and pig[f][0] != "fail" and verdict_class(pig[f][0]) == "fail":
            crash_as_fail.append(os.path.relpath(f, a.root))
    tot = [sum(r[k] for r in rows.values()) for k in range(4)]
    lines = ["| directory | files | run | skipped (why) | agree |", "|---|---|---|---|---|"]
    for g, r in rows.items():
        why = ", ".join(f"{k} {n}" for k, n in skip_groups[g].most_common(3))
        lines.append(f"| {g} | {r[0]} | {r[1]} | {r[2]}{' (' + why + ')' if why else ''} | {r[3]} |")
    lines.append(f"| **all** | **{tot[0]}** | **{tot[1]}** | **{tot[2]}** | **{tot[3]}** |")
    both = sum(1 for f in files if ours[f][0] != "skip" and pig[f][0] != "skip")
    agree_both = sum(1 for f in files if ours[f][0] != "skip" and ours[f][0] == verdict_class(pig[f][0]))
    pv = collections.Counter(v for v, _ in pig.values())
    summary = [
        f"files: {tot[0]}; piglit: " + ", ".join(f"{k} {n}" for k, n in sorted(pv.items())),
        f"coverage (files shadekit runs): {tot[1]}/{tot[0]} = {100.0 * tot[1] / max(tot[0], 1):.2f}%",
        f"agreement (files shadekit runs): {tot[3]}/{tot[1]} = {100.0 * tot[3] / max(tot[1], 1):.2f}%",
        f"agreement (files both run, piglit not skip): {agree_both}/{both} = {100.0 * agree_both / max(both, 1):.2f}%",
        f"piglit crashed and shadekit failed (counted as agreeing): {len(crash_as_fail)}"
        + "".join(f"\n    {c}" for c in crash_as_fail),
        f"time: shader_runner {piglit_s:.1f} s ({1000 * piglit_s / max(len(files), 1):.1f} ms/file, "
        f"one process per file), piglit_run {ours_s:.1f} s ({1000 * ours_s / max(len(files), 1):.1f} ms/file, "
        f"{CHUNK} files per process, {a.jobs} at a time"
        f"{', a shader cache that starts empty' if a.ours_cache else ', no shader cache'}): "
        f"{piglit_s / max(ours_s, 1e-9):.1f}x",
    ]
    print("\n".join(lines))
    print()
    print("\n".join(summary))
    print("\nskip reasons:")
    for k, n in skips.most_common():
        print(f"  {n:5d}  {k}")
    print(f"\ndisagreements: {len(dis)}")
    for f, pv_, ov, msg in dis:
        print(f"DISAGREE piglit={pv_} ours={ov} {os.path.relpath(f, a.root)} :: {msg[:300]}")
    if a.markdown:
        with open(a.markdown, "w") as fh:
            fh.write("\n".join(lines) + "\n\n" + "\n".join("- " + s for s in summary) + "\n")
            fh.write("\n| skip reason | files |\n|---|---|\n")
            for k, n in skips.most_common():
                fh.write(f"| {k} | {n} |\n")
            fh.write(f"\n| disagreement | piglit | shadekit | why |\n|---|---|---|---|\n")
            for f, pv_, ov, msg in dis:
                fh.write(f"| {os.path.relpath(f, a.root)} | {pv_} | {ov} | {msg[:200].replace('|', '/')} |\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
