# raybench's camera set (row-major 1024 x 768, 56-byte rays) rewritten in 8 x 8 tiles, left to
# right and top to bottom, each tile's rows in turn: the order a renderer that traces tiles casts
# them in (stop 33; BuildComparison's batch query takes its rays in file order).
import sys
src, dst = sys.argv[1], sys.argv[2]
W, H, R = 1024, 768, 56
data = open(src, 'rb').read()
out = bytearray()
for ty in range(0, H, 8):
    for tx in range(0, W, 8):
        for y in range(ty, ty + 8):
            s = (y * W + tx) * R
            out += data[s:s + 8 * R]
open(dst, 'wb').write(out)
