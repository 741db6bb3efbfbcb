#!/usr/bin/env python3
"""Triage of a ThreadSanitizer log for the CI job: fail on every report that involves only
mapfbench code, ignore the ones that Debian's uninstrumented libtbb causes.

TSan cannot see the synchronisation inside libtbb (it is not built with -fsanitize=thread), so
the hand-off of TBB's own task objects between workers shows up as races whose accesses sit in
TBB's inline header code. mapfbench's parallel loops annotate their fork/join edges
(framework/include/mapfbench/parallel.hpp), so a report in which *every* access has a
mapfbench frame innermost (after the C++ standard library) is a real race and is fatal, as is
every report that is not a data race (use after free, lock inversion, ...).

    tsan_triage.py LOG   -> exit 0 when nothing fatal, 1 otherwise (prints each fatal report)
"""

import re
import sys

ACCESS = re.compile(r"^\s+(Previous )?(atomic )?(read|write)s? of size|"
                    r"^\s+(Previous )?(Atomic )?(Read|Write) of size", re.IGNORECASE)
FRAME = re.compile(r"^\s+#\d+ (?P<func>.*?) (?P<file>\S+?)(:\d+)?(:\d+)? \((?P<module>[^)+]*)")
STD = ("/usr/include/c++/", "../../../../src/libsanitizer/")
TBB = ("/usr/include/oneapi/tbb/", "/usr/include/tbb/")


def innermost_owner(frames):
    """'tbb', 'std' (only library frames) or 'own' for the first frame outside libstdc++."""
    for func, file, module in frames:
        if file.startswith(STD):
            continue
        if file.startswith(TBB) or "libtbb" in module or "tbb::detail::" in func.split("(")[0]:
            return "tbb"
        return "own"
    return "std"


def reports(lines):
    block = []
    for line in lines:
        if line.startswith("WARNING: ThreadSanitizer:"):
            if block:
                yield block
            block = [line]
        elif block:
            if line.startswith("=================="):
                yield block
                block = []
            else:
                block.append(line)
    if block:
        yield block


def classify(block):
    if "data race" not in block[0]:
        return "fatal"
    accesses, current = [], None
    for line in block[1:]:
        if ACCESS.match(line):
            current = []
            accesses.append(current)
        elif current is not None:
            m = FRAME.match(line)
            if m:
                current.append((m["func"], m["file"], m["module"]))
            elif not line.strip() or not line.startswith("    "):
                current = None
    owners = [innermost_owner(a) for a in accesses]
    if owners and all(o == "own" for o in owners):
        return "fatal"
    return "tbb"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1], errors="replace") as f:
        lines = f.read().splitlines()
    fatal, ignored = [], 0
    for block in reports(lines):
        if classify(block) == "fatal":
            fatal.append(block)
        else:
            ignored += 1
    for block in fatal:
        print("\n".join(block[:40]))
        print("------------------------------------------------------------------")
    print(f"tsan_triage: {len(fatal)} fatal report(s), {ignored} inside uninstrumented libtbb "
          f"ignored")
    return 1 if fatal else 0


if __name__ == "__main__":
    sys.exit(main())
