#!/usr/bin/env bash
# Is a two-thread speed-up under 1.8x the JVM's or the host's? (issue 9, stop 27)
# Each round times one query on one ray set three ways, back to back (rayo.bench.HostScaling,
# every pass from the same wall-clock start, after the same warm-up):
#   solo  one JVM, one thread;
#   pair  two JVMs at once, one thread each (no shared heap, JIT or collector: only the host);
#   2T    one JVM, two threads (1024-ray chunks from a shared counter, as RayBench and embree_ref);
# and prints the pair's summed rate and the 2T rate, each over the solo rate.
# Usage: scripts/two-process-scaling.sh ROUNDS QUERY RAYS   (after mvn -q -Pjmh package -DskipTests)
#   QUERY: hitDistance, intersect or intersects; RAYS: a raybench .rays file of the lecture scene.
set -euo pipefail
cd "$(dirname "$0")/.."
ROUNDS=$1 QUERY=$2 RAYS=$3
PASSES=${PASSES:-15}
LEAD_MS=${LEAD_MS:-25000}   # time to load the scene and warm up before the timed passes start
JAR=$(mktemp /tmp/two-process-XXXX.jar)
cp target/benchmarks.jar "$JAR"
T=$(mktemp -d)
run() { # THREADS START OUT
    java --add-modules jdk.incubator.vector -Xms4g -Xmx4g -XX:+AlwaysPreTouch -cp "$JAR" rayo.bench.HostScaling \
        scenes/lecture/lecture.obj "$RAYS" "$QUERY" "$1" "$2" "$PASSES" 2>"$3.err" > "$3" || { cat "$3.err" >&2; exit 1; }
}
rate() { awk '{ print $4 }' "$1"; }
start() { echo $(( $(date +%s%3N) + LEAD_MS )); }
for r in $(seq 1 "$ROUNDS"); do
    run 1 "$(start)" "$T/solo"
    S=$(start)
    run 1 "$S" "$T/a" & A=$!
    run 1 "$S" "$T/b" & B=$!
    wait $A $B
    run 2 "$(start)" "$T/two"
    python3 - "$r" "$(rate "$T/solo")" "$(rate "$T/a")" "$(rate "$T/b")" "$(rate "$T/two")" <<'EOF'
import sys
r, solo, a, b, two = sys.argv[1], *map(float, sys.argv[2:])
print(f"round {r}: solo {solo:.2f} M/s | two JVMs at once {a:.2f} + {b:.2f} M/s = {(a + b) / solo:.2f}x solo"
      f" | one JVM, two threads {two:.2f} M/s = {two / solo:.2f}x solo", flush=True)
EOF
done
rm -rf "$T" "$JAR"
