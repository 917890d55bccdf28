#!/usr/bin/env python3
"""The Markdown table of one scripts/embree-side-by-side.sh run: rayo's one-thread rates and
their ratios to Embree's, from the output folder it wrote.

    python3 scripts/side-by-side-table.py OUT

Ratios are to Embree's first run, the second run's in brackets. Rows: camera and incoherent
rays (intersect against rtcIntersect1, hitDistance), shadow segments (intersects against
rtcOccluded1). Columns: JDK 17 and 25 with the vector walk, JDK 17 with the scalar walk; the
2T ÷ 1T column is RayBench's paired speed-up (back-to-back pairs of passes) where it printed one.
A second table gives RayBench's interleaved pairs with Embree (--embree) where it ran them.
"""
import re
import sys
from pathlib import Path

SETS = {"primary": "camera", "random": "incoherent", "shadow": "shadow"}


def lines_by_set(path):
    """Each line of an output file with the ray set ("primary", …) whose section it is in."""
    current = None
    for line in Path(path).read_text().splitlines():
        m = re.match(r"rays lecture\.(\w+)\.rays", line)
        if m:
            current = m.group(1)
        yield current, line


def embree(path):
    """{(set, 'intersect1'|'occluded1'): (1T, 2T)} and the HIGH build's one-thread time."""
    rates, build = {}, None
    for current, line in lines_by_set(path):
        m = re.search(r"\[high bvh\] (\w+)\s*: 1T\s+([\d.]+) Mrays/s \| 2T\s+([\d.]+)", line)
        if m:
            rates[(current, m.group(1))] = (float(m.group(2)), float(m.group(3)))
        m = re.match(r"build high\s*: 1 thread\s+([\d.]+) ms", line)
        if m:
            build = float(m.group(1))
    return rates, build


def rayo(path):
    """{(set, query): (1T, 2T ÷ 1T)}: the paired passes' median speed-up where the output has it."""
    rates = {}
    for current, line in lines_by_set(path):
        m = re.match(r"\s+(\w+)\s+1T\s+([\d.]+) Mrays/s.*\|\s*\d+T\s+([\d.]+) Mrays/s \(([\d.]+)x\)", line)
        if m:
            paired = re.search(r"paired ([\d.]+)x", line)
            rates[(current, m.group(1))] = (float(m.group(2)), float((paired or m).group(1 if paired else 4)))
    return rates


def interleaved(path):
    """{set: (pairs, {label: (median, low, high)})} from RayBench's --embree summary lines."""
    found = {}
    for current, line in lines_by_set(path):
        m = re.match(r"\s+vs Embree, (\d+) interleaved pairs: (.*)", line)
        if m:
            parts = re.findall(r"(\w+/\w+) ([\d.]+) \(([\d.]+) \.\. ([\d.]+)\)", m.group(2))
            found[current] = (int(m.group(1)), {p[0]: tuple(float(x) for x in p[1:]) for p in parts})
    return found


def main(out):
    out = Path(out)
    e1, b1 = embree(out / "embree-1.txt")
    e2, b2 = embree(out / "embree-2.txt")
    runs = [("JDK 17, vector", out / "rayo-jdk17.txt"), ("JDK 25, vector", out / "rayo-jdk25.txt"),
            ("JDK 17, scalar", out / "rayo-jdk17-scalar.txt")]
    runs = [(name, rayo(p)) for name, p in runs if p.exists()]
    head = "| Set and query | Embree 1T, run 1 (run 2) |"
    rule = "|---|---:|"
    for name, _ in runs:
        head += f" rayo {name} | ÷ Embree | 2T ÷ 1T |"
        rule += "---:|---:|---:|"
    print(head)
    print(rule)
    rows = [("primary", "intersect", "intersect1"), ("primary", "hitDistance", "intersect1"),
            ("random", "intersect", "intersect1"), ("random", "hitDistance", "intersect1"),
            ("shadow", "intersects", "occluded1"), ("shadow", "intersect", "intersect1")]
    for s, query, ref in rows:
        a, b = e1[(s, ref)][0], e2[(s, ref)][0]
        line = f"| {SETS[s]}, `{query}` vs `rtc{ref[0].upper()}{ref[1:]}` | {a:.2f} M ({b:.2f} M) |"
        for _, r in runs:
            one, scale = r[(s, query)]
            line += f" {one:.2f} M | {one / a:.2f} ({one / b:.2f}) | {scale:.2f}× |"
        print(line)
    print()
    print(f"Embree HIGH build, one thread: {b1:.0f} ms and {b2:.0f} ms.")
    paired = [(name, interleaved(p)) for name, p in [("JDK 17, vector", out / "rayo-jdk17.txt"),
                                                     ("JDK 25, vector", out / "rayo-jdk25.txt")] if p.exists()]
    paired = [(name, found) for name, found in paired if found]
    if paired:
        print()
        print("Interleaved pairs with Embree (RayBench --embree): the median ratio of the pairs (range).")
        print()
        print("| Set and query | " + " | ".join(f"rayo {name} ÷ Embree" for name, _ in paired) + " |")
        print("|---|" + "---:|" * len(paired))
        wanted = [("primary", "hitDistance/intersect1"), ("primary", "intersect/intersect1"),
                  ("random", "hitDistance/intersect1"), ("random", "intersect/intersect1"),
                  ("shadow", "intersects/occluded1")]
        for s, label in wanted:
            query, ref = label.split("/")
            line = f"| {SETS[s]}, `{query}` vs `rtc{ref[0].upper()}{ref[1:]}` |"
            for _, found in paired:
                if s in found and label in found[s][1]:
                    med, low, high = found[s][1][label]
                    line += f" {med:.2f} ({low:.2f}–{high:.2f}), {found[s][0]} pairs |"
                else:
                    line += " |"
            print(line)


if __name__ == "__main__":
    main(sys.argv[1])
