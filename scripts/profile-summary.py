#!/usr/bin/env python3
"""Where a scene query's time goes, from async-profiler's collapsed stacks (issue 9).

Usage: python3 scripts/profile-summary.py profile-primary-jdk17.collapsed[.gz] ...

Only the samples under a rayo query (Scene.hitDistance, Scene.intersect, Scene.intersects)
count; each is put under the innermost wide walk (VectorWalk.walk4 or walk8) into one of:
the box test (Vector API frames below the walk), the triangle test (Watertight below the
walk), the walk's own code (the sort, pushes, pops and leaf loop), or outside the walk (the
ray's set-up, Scene, the casting loop). The profiles come from
java -agentpath:libasyncProfiler.so=start,event=itimer,interval=1ms,file=F.collapsed,collapsed ...
"""
import gzip
import sys

QUERIES = ("hitDistance", "intersect", "intersects")
VECTOR = ("jdk/incubator/vector", "jdk.incubator.vector", "jdk/internal/vm/vector", "jdk.internal.vm.vector")


def shares(path):
    """Sample count and per-part percentages of one collapsed profile."""
    opener = gzip.open if path.endswith(".gz") else open
    parts = {"box": 0, "triangle": 0, "own": 0, "outside": 0}
    with opener(path, "rt") as lines:
        for line in lines:
            stack, _, count = line.rstrip().rpartition(" ")
            frames = stack.split(";")
            if not any("Scene" in f and f.split(".")[-1] in QUERIES for f in frames):
                continue
            walks = [i for i, f in enumerate(frames) if "VectorWalk.walk4" in f or "VectorWalk.walk8" in f]
            if not walks:
                part = "outside"
            else:
                below = frames[walks[-1] + 1:]
                if any("Watertight" in f for f in below):
                    part = "triangle"
                elif any(v in f for f in below for v in VECTOR):
                    part = "box"
                else:
                    part = "own"
            parts[part] += int(count)
    total = sum(parts.values())
    if total == 0:
        raise SystemExit(f"{path}: no samples under Scene.hitDistance/intersect/intersects")
    return total, {k: 100.0 * v / total for k, v in parts.items()}


def main(paths):
    if not paths:
        raise SystemExit(__doc__)
    for path in paths:
        total, p = shares(path)
        print(f"{path}: {total} samples; box test {p['box']:.1f} %, triangle test (Watertight) "
              f"{p['triangle']:.1f} %, the walk's own code {p['own']:.1f} %, outside the walk {p['outside']:.1f} %")


if __name__ == "__main__":
    main(sys.argv[1:])
