#!/usr/bin/env python3
"""Where a build's time went: scripts/ci-times.py BUILD_DIR [CTEST_LOG] [--slowest N]

From BUILD_DIR/.ninja_log (the last build of each output) it prints the compile
time per target, the N slowest translation units (default 20) and the slowest
links; from CTEST_LOG, what ctest printed (.ci/run keeps it in
build/ci-logs/ctest-<preset>.log), the test time per label.

Times are wall-clock seconds of each step as ninja ran it, so with -j2 two steps
overlap: the sums are machine time, not elapsed time. The step counts and sums
are what to compare between two runs on the same machine.
"""
import argparse
import os
import re
import subprocess
import sys
from collections import defaultdict

# CMake's Ninja generator names object files <dir>/CMakeFiles/<target>.dir/<source>.o.
OBJECT = re.compile(r"CMakeFiles/([^/]+)\.dir/(.+)\.(o|obj)$")
PCH = re.compile(r"cmake_pch\.hxx\.(gch|pch)$")


def read_ninja_log(path):
    """{output: seconds} for the last run of each output (later lines win)."""
    steps = {}
    with open(path, encoding="utf-8") as log:
        header = log.readline()
        if not header.startswith("# ninja log v"):
            raise ValueError(f"{path}: not a ninja log (first line {header.strip()!r})")
        for line in log:
            fields = line.rstrip("\n").split("\t")
            if len(fields) < 4:
                continue
            start_ms, end_ms, output = int(fields[0]), int(fields[1]), fields[3]
            steps[output] = (end_ms - start_ms) / 1000.0
    return steps


def live_outputs(build_dir):
    """The outputs of the build as configured now (ninja -t targets all), or None.
    The log keeps lines of outputs a later configure dropped: those do not count."""
    try:
        listing = subprocess.run(["ninja", "-C", build_dir, "-t", "targets", "all"],
                                 capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return None
    return {line.split(":", 1)[0] for line in listing.splitlines()}


def classify(steps):
    """Splits the steps into compiles (target, source, seconds), PCH builds and links."""
    compiles, pchs, links = [], [], []
    for output, seconds in steps.items():
        match = OBJECT.search(output)
        if PCH.search(output):
            pchs.append((output, seconds))
        elif match:
            compiles.append((match.group(1), match.group(2), seconds))
        elif os.path.splitext(output)[1] in ("", ".a", ".so") and not output.startswith("CMakeFiles/"):
            links.append((output, seconds))
    return compiles, pchs, links


def print_table(title, rows, header):
    print(f"\n{title}")
    print("  " + "  ".join(f"{h:>10}" if i else f"{h:<52}" for i, h in enumerate(header)))
    for row in rows:
        cells = [f"{c:<52}" if i == 0 else (f"{c:>10.1f}" if isinstance(c, float) else f"{c:>10}")
                 for i, c in enumerate(row)]
        print("  " + "  ".join(cells))


def report_build(build_dir, slowest):
    steps = read_ninja_log(os.path.join(build_dir, ".ninja_log"))
    live = live_outputs(build_dir)
    if live is not None:
        steps = {output: seconds for output, seconds in steps.items() if output in live}
    compiles, pchs, links = classify(steps)
    per_target = defaultdict(lambda: [0, 0.0])
    for target, _, seconds in compiles:
        per_target[target][0] += 1
        per_target[target][1] += seconds
    total_compile = sum(s for _, _, s in compiles)
    total_pch = sum(s for _, s in pchs)
    total_link = sum(s for _, s in links)
    print(f"build {build_dir}: {len(compiles)} compiles {total_compile:.0f} s, "
          f"{len(pchs)} precompiled headers {total_pch:.0f} s, {len(links)} links {total_link:.0f} s")
    rows = sorted(((t, n, s) for t, (n, s) in per_target.items()), key=lambda r: -r[2])
    print_table("compile time per target", rows, ["target", "files", "seconds"])
    rows = sorted(((f"{t}: {src}", s) for t, src, s in compiles), key=lambda r: -r[1])[:slowest]
    print_table(f"the {slowest} slowest translation units", rows, ["file", "seconds"])
    rows = sorted(((os.path.basename(o), s) for o, s in links), key=lambda r: -r[1])[:slowest]
    print_table(f"the {slowest} slowest links (of {len(links)}, {total_link:.0f} s)", rows, ["output", "seconds"])


def report_tests(ctest_log):
    """ctest's own "Label Time Summary" block, and its total."""
    with open(ctest_log, encoding="utf-8", errors="replace") as log:
        text = log.read()
    block = re.search(r"Label Time Summary:\n((?:.+\n)+?)\n", text)
    total = re.search(r"Total Test time \(real\) = +([0-9.]+) sec", text)
    print(f"\ntest time per label ({ctest_log}; a test with several labels counts in each)")
    if block:
        for line in block.group(1).splitlines():
            print("  " + line.strip())
    else:
        print("  (no label summary in the log)")
    if total:
        print(f"  total test time (real): {float(total.group(1)):.0f} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir")
    parser.add_argument("ctest_log", nargs="?")
    parser.add_argument("--slowest", type=int, default=20)
    args = parser.parse_args()
    try:
        report_build(args.build_dir, args.slowest)
        if args.ctest_log:
            report_tests(args.ctest_log)
    except (OSError, ValueError) as error:
        print(f"ci-times: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
