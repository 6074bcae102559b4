#!/usr/bin/env python3
"""Mutation testing of the quintess core (docs/TESTING.md).

Reads the mutants in tools/mutants.txt, applies each one alone to a copy of the source tree
(default: the worktree's path with "-mutants" appended, next to it, and its build/ inside
configured once: the same relative layout, so ccache serves the unmutated files), rebuilds only the
mutant's targets and runs only its tests. A mutant is caught when a test fails or the build
fails, survived when everything passes. Results go to a JSON-lines file, so that a run can be
resumed (--resume) and a subset re-run (--only NAME/AREA ...). A mutant whose snippet does not
occur exactly once in its file is an error: the list must follow the sources.
"""

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP_DIRS = {".git", "build", "build-asan", "build-mutate", "build-base"}


def parse_mutants(path):
    """The block format of tools/mutants.txt (its header explains it)."""
    mutants, cur, mode, line_no = [], None, None, 0
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for line in lines:
        line_no += 1
        if mode in ("find", "replace"):
            if line == "===" and mode == "find":
                mode = "replace"
                continue
            if line == ">>>":
                mode = None
                continue
            cur[mode].append(line)
            continue
        if line.startswith("@@ "):
            cur = {"name": line[3:].strip(), "line": line_no, "find": [], "replace": [],
                   "targets": [], "gtest": [], "ctest": None, "area": None, "file": None,
                   "why": ""}
            mutants.append(cur)
        elif line == "<<<":
            mode = "find"
        elif cur is not None and ":" in line and not line.startswith("#"):
            key, value = line.split(":", 1)
            key, value = key.strip(), value.strip()
            if key in ("targets", "gtest"):
                cur[key] = value.split()
            elif key in ("area", "file", "ctest", "why"):
                cur[key] = value
    for m in mutants:
        m["find"] = "\n".join(m["find"])
        m["replace"] = "\n".join(m["replace"])
    return mutants


def sync_tree(src, dst):
    """Copies src to dst, rewriting only files whose content differs (keeps mtimes, so the
    copy's build stays incremental) and removing files src no longer has."""
    seen = set()
    for dirpath, dirnames, filenames in os.walk(src):
        rel = os.path.relpath(dirpath, src)
        dirnames[:] = [d for d in dirnames if not (rel == "." and d in SKIP_DIRS)]
        os.makedirs(os.path.join(dst, rel), exist_ok=True)
        for name in filenames:
            s = os.path.join(dirpath, name)
            d = os.path.normpath(os.path.join(dst, rel, name))
            seen.add(d)
            if os.path.islink(s):
                continue
            with open(s, "rb") as f:
                data = f.read()
            if os.path.exists(d):
                with open(d, "rb") as f:
                    if f.read() == data:
                        continue
            with open(d, "wb") as f:
                f.write(data)
            shutil.copymode(s, d)
    for dirpath, dirnames, filenames in os.walk(dst):
        rel = os.path.relpath(dirpath, dst)
        dirnames[:] = [d for d in dirnames if not (rel == "." and d in SKIP_DIRS)]
        for name in filenames:
            d = os.path.normpath(os.path.join(dirpath, name))
            if d not in seen:
                os.remove(d)


def run(cmd, cwd, timeout, log):
    log.write("$ " + " ".join(cmd) + "\n")
    log.flush()
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, text=True, errors="replace")
        log.write(p.stdout)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        log.write(out + "\n[timeout]\n")
        return 124, out


def run_tests(m, build, every, timeout, log):
    """Runs the mutant's gtest binaries and ctest regex; returns the names of failing tests.
    Stops after the first command that fails unless `every`."""
    failed = []
    for spec in m["gtest"]:
        if failed and not every:
            return failed
        exe, _, flt = spec.partition(":")
        cmd = [os.path.join(build, "bin", exe)]
        if flt:
            cmd.append("--gtest_filter=" + flt)
        rc, out = run(cmd, build, timeout, log)
        names = re.findall(r"^\[  FAILED  \] (\S+)(?: \(|, where|$)", out, re.M)
        names = sorted(set(n for n in names if "." in n))
        if rc != 0:
            failed += ["%s:%s" % (exe, n) for n in names] or ["%s (exit %d)" % (exe, rc)]
    if m["ctest"] and (every or not failed):
        rc, out = run(["ctest", "--test-dir", build, "-R", m["ctest"], "-j2",
                       "--timeout", str(timeout)], build, timeout * 4, log)
        names = re.findall(r"^\s*\d+ - (\S+) \(", out, re.M)
        if rc != 0:
            failed += ["ctest:" + n for n in names] or ["ctest (exit %d)" % rc]
        if "No tests were found" in out:
            failed.append("ctest: regex %r matches no test" % m["ctest"])
    return failed


def stop(signum, frame):
    # Raised inside the wait for a build or test: the mutant's file is restored (finally) and
    # no result is recorded for it.
    raise SystemExit("mutate: stopped by signal %d" % signum)


def main():
    signal.signal(signal.SIGTERM, stop)
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--list", default=os.path.join(ROOT, "tools", "mutants.txt"))
    ap.add_argument("--work", default=ROOT + "-mutants",
                    help="copy of the tree, with its build in WORK/build")
    ap.add_argument("--results", help="JSON-lines results (default WORK/build/mutate-results.jsonl)")
    ap.add_argument("--only", nargs="*", default=[],
                    help="mutant names or areas (a name prefix ending in '.' selects an area)")
    ap.add_argument("--resume", action="store_true", help="skip mutants already in the results")
    ap.add_argument("--check", action="store_true",
                    help="only check that every snippet matches its file exactly once")
    ap.add_argument("--baseline", action="store_true",
                    help="also run each selected mutant's tests unmutated first (must pass)")
    ap.add_argument("--timeout", type=int, default=600, help="seconds per test command")
    ap.add_argument("--every-test", action="store_true",
                    help="run all of a mutant's test commands (default: stop at the first that fails)")
    ap.add_argument("-j", type=int, default=2)
    args = ap.parse_args()

    mutants = parse_mutants(args.list)
    names = [m["name"] for m in mutants]
    dup = sorted(set(n for n in names if names.count(n) > 1))
    errors = ["duplicate mutant name %s" % n for n in dup]
    for m in mutants:
        path = os.path.join(ROOT, m["file"] or "")
        if not m["file"] or not os.path.isfile(path):
            errors.append("%s (mutants.txt:%d): no file %r" % (m["name"], m["line"], m["file"]))
            continue
        if not m["targets"] or not (m["gtest"] or m["ctest"]):
            errors.append("%s (mutants.txt:%d): needs targets and gtest or ctest" %
                          (m["name"], m["line"]))
        with open(path, encoding="utf-8") as f:
            n = f.read().count(m["find"])
        if n != 1 or not m["find"] or m["find"] == m["replace"]:
            errors.append("%s (mutants.txt:%d): snippet occurs %d times in %s" %
                          (m["name"], m["line"], n, m["file"]))
    if errors:
        print("mutate: the mutant list does not match the sources:", file=sys.stderr)
        for e in errors:
            print("  " + e, file=sys.stderr)
        return 2
    if args.check:
        print("mutate: %d mutants, every snippet matches" % len(mutants))
        return 0

    def selected(m):
        if not args.only:
            return True
        return any(m["name"] == o or m["area"] == o or
                   (o.endswith(".") and m["name"].startswith(o)) for o in args.only)

    def rank(m):  # in the order of --only (then the list's order)
        for i, o in enumerate(args.only):
            if m["name"] == o or m["area"] == o or (o.endswith(".") and m["name"].startswith(o)):
                return i
        return 0

    todo = sorted((m for m in mutants if selected(m)), key=rank)
    src = args.work
    build = os.path.join(args.work, "build")
    os.makedirs(build, exist_ok=True)
    results_path = args.results or os.path.join(build, "mutate-results.jsonl")
    done = {}
    if os.path.exists(results_path):
        with open(results_path) as f:
            for line in f:
                if line.strip():
                    r = json.loads(line)
                    done[r["name"]] = r
    if args.resume:
        todo = [m for m in todo if m["name"] not in done]

    log = open(os.path.join(build, "mutate.log"), "a")
    print("mutate: syncing %s -> %s" % (ROOT, src), flush=True)
    sync_tree(ROOT, src)
    env = dict(os.environ)
    env.setdefault("CCACHE_BASEDIR", os.path.dirname(ROOT))
    env.setdefault("XDG_RUNTIME_DIR", os.path.join(build, "xdg-runtime"))
    os.environ.update(env)
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        rc, _ = run(["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=RelWithDebInfo",
                     "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache",
                     "-DCMAKE_C_COMPILER_LAUNCHER=ccache"], src, 1800, log)
        if rc != 0:
            print("mutate: configuring %s failed (see %s/mutate.log)" % (build, build))
            return 2

    # The unmutated targets first, so that a build failure below is the mutant's.
    all_targets = sorted(set(t for m in todo for t in m["targets"]))
    if all_targets:
        print("mutate: building %s" % " ".join(all_targets), flush=True)
        rc, _ = run(["cmake", "--build", build, "-j%d" % args.j, "--target"] + all_targets,
                    src, 7200, log)
        if rc != 0:
            print("mutate: the unmutated tree does not build (see %s/mutate.log)" % build)
            return 2
    results = open(results_path, "a")
    for i, m in enumerate(todo):
        t0 = time.time()
        targets = sorted(set(m["targets"]))
        path = os.path.join(src, m["file"])
        with open(path, encoding="utf-8") as f:
            original = f.read()
        print("[%d/%d] %s (%s) ..." % (i + 1, len(todo), m["name"], m["file"]), end=" ",
              flush=True)
        log.write("\n==== %s\n" % m["name"])
        if args.baseline:
            failed = run_tests(m, build, True, args.timeout, log)
            if failed:
                print("ERROR: fails unmutated: " + ", ".join(failed))
                return 2
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m["find"], m["replace"], 1))
            rc, out = run(["cmake", "--build", build, "-j%d" % args.j, "--target"] + targets,
                          src, 3600, log)
            if rc != 0:
                status, by = "caught", ["build"]
            else:
                by = run_tests(m, build, args.every_test, args.timeout, log)
                status = "caught" if by else "survived"
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        r = {"name": m["name"], "area": m["area"], "file": m["file"], "status": status,
             "by": by, "seconds": round(time.time() - t0, 1)}
        done[m["name"]] = r
        results.write(json.dumps(r) + "\n")
        results.flush()
        shown = ", ".join(by[:4]) + (" +%d" % (len(by) - 4) if len(by) > 4 else "")
        print("%s%s (%.0f s)" % (status, (" by " + shown) if by else "", r["seconds"]),
              flush=True)

    report(mutants, done)
    return 0


def report(mutants, done):
    known = [done[m["name"]] for m in mutants if m["name"] in done]
    caught = [r for r in known if r["status"] == "caught"]
    survived = [r for r in known if r["status"] == "survived"]
    areas = {}
    for r in known:
        a = areas.setdefault(r["area"], [0, 0])
        a[0] += r["status"] == "caught"
        a[1] += 1
    print("\nmutation score: %d/%d caught (%.1f%%), %d of %d mutants not run" %
          (len(caught), len(known), 100.0 * len(caught) / max(1, len(known)),
           len(mutants) - len(known), len(mutants)))
    for a in sorted(areas, key=str):
        print("  %-10s %d/%d" % (a, areas[a][0], areas[a][1]))
    for r in survived:
        print("  survived: %s (%s)" % (r["name"], r["file"]))


if __name__ == "__main__":
    sys.exit(main())
