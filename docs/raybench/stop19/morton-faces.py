#!/usr/bin/env python3
"""Rewrite an OBJ with each object's faces in Morton order of their centroids (same faces,
same vertices: only the order in which a reader meets them changes)."""
import sys
src, dst = sys.argv[1], sys.argv[2]
mode = sys.argv[3] if len(sys.argv) > 3 else 'morton'
V = []
out = open(dst, 'w')
def spread(x):
    x &= 0x3ff
    x = (x | (x << 16)) & 0x030000FF
    x = (x | (x << 8)) & 0x0300F00F
    x = (x | (x << 4)) & 0x030C30C3
    x = (x | (x << 2)) & 0x09249249
    return x
faces = []
def flush():
    global faces
    if not faces: return
    cents = []
    for line in faces:
        idx = [int(t.split('/')[0]) for t in line.split()[1:]]
        idx = [i - 1 if i > 0 else len(V) + i for i in idx]
        c = [sum(V[i][a] for i in idx) / len(idx) for a in range(3)]
        cents.append(c)
    lo = [min(c[a] for c in cents) for a in range(3)]
    hi = [max(c[a] for c in cents) for a in range(3)]
    def key(k):
        c = cents[k]
        q = [int(1023 * (c[a] - lo[a]) / (hi[a] - lo[a])) if hi[a] > lo[a] else 0 for a in range(3)]
        return spread(q[0]) | spread(q[1]) << 1 | spread(q[2]) << 2
    order = sorted(range(len(faces)), key=key)
    if mode == 'reverse':
        order = list(range(len(faces)))[::-1]
    for k in order:
        out.write(faces[k])
    faces = []
with open(src) as f:
    for line in f:
        if line.startswith('f '):
            faces.append(line)
            continue
        flush()
        if line.startswith('v '):
            V.append(tuple(float(x) for x in line.split()[1:4]))
        out.write(line)
flush()
out.close()
