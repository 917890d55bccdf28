#!/usr/bin/env python3
"""Whether two result files (raybench's format: per ray float64 t, int32 object, int32 triangle)
hold the same answers: bit for bit (t, object, triangle), or with --occlusion hit or miss only.
Exits 1 if any ray differs.

  tools/walk-twin/same_answers.py RAYO.result TWIN.result [--occlusion]
"""
import struct
import sys


def main():
    args = [a for a in sys.argv[1:] if a != "--occlusion"]
    occlusion = "--occlusion" in sys.argv[1:]
    if len(args) != 2:
        sys.exit(__doc__)
    a, b = (open(f, "rb").read() for f in args)
    if len(a) != len(b) or len(a) % 16:
        sys.exit(f"{args[0]} and {args[1]}: {len(a)} and {len(b)} bytes, not the same number of 16-byte answers")
    differ = 0
    for i in range(len(a) // 16):
        x, y = a[16 * i:16 * i + 16], b[16 * i:16 * i + 16]
        if occlusion:
            same = (struct.unpack_from("<i", x, 8)[0] >= 0) == (struct.unpack_from("<i", y, 8)[0] >= 0)
        else:
            same = x == y
        if not same:
            differ += 1
            if differ <= 5:
                print(f"ray {i}: {struct.unpack('<dii', x)} against {struct.unpack('<dii', y)}")
    what = "hit or miss" if occlusion else "t, object and triangle bits"
    print(f"{args[1]}: {len(a) // 16} rays, {differ} differ in {what}")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
