#!/usr/bin/env bash
# rayo against Embree 3 on the lecture-scale scene, minutes apart on the same files (issue 9).
# Needs ../shared/tools/raybench (Embree's side: apt-get install -y libembree-dev g++).
# Usage: scripts/embree-side-by-side.sh [OUT]   (default OUT = target/side-by-side)
#   RAYO_ARGS=--copy-corners scripts/embree-side-by-side.sh OUT   times the scene built with its
#   corners copied into the leaves (Scene.Builder.copyCornersIntoLeaves), on every rayo run.
#   HUGE_PAGES=on scripts/embree-side-by-side.sh OUT   both sides' memory on 2 MiB pages (like for
#   like, stop 32): rayo's JVMs with -XX:+UseTransparentHugePages, every embree_ref with glibc's
#   malloc told to ask for them (GLIBC_TUNABLES=glibc.malloc.hugetlb=1, one arena so that none is
#   left out; glibc 2.35 or later). By default embree_ref traces on 4 KiB pages here.
#   RAYO_HUGE_PAGES=on scripts/embree-side-by-side.sh OUT   rayo's JVMs alone on 2 MiB pages (stop 31's
#   runs 44-46): not like for like.
set -euo pipefail
cd "$(dirname "$0")/.."
RAYBENCH=../shared/tools/raybench
OUT=${1:-target/side-by-side}
JDK25=${JDK25:-/usr/lib/jvm/temurin-25-jdk-amd64/bin/java}
RAYO_ARGS=${RAYO_ARGS:-}
mkdir -p "$OUT"
[ -f scenes/lecture/lecture.obj ] || mvn -q compile exec:java@lecture-scene
[ -f "$OUT/rays/lecture.primary.rays" ] || python3 "$RAYBENCH/make_rays.py" scenes/lecture/lecture.obj "$OUT/rays" \
    --up 0 0 1 --eye 0 -70 40 --target 0 0 0 --fov 45
[ -x "$RAYBENCH/build/embree_ref" ] || "$RAYBENCH/build.sh"
mvn -q -Pjmh package -DskipTests
if [ "${HUGE_PAGES:-off}" = on ]; then
    # Inherited by every embree_ref, the ones RayBench starts for its pairs too (and by the JVMs,
    # whose heap is not malloc's: -XX:+UseTransparentHugePages below puts it on huge pages).
    export GLIBC_TUNABLES=${GLIBC_TUNABLES:+$GLIBC_TUNABLES:}glibc.malloc.hugetlb=1:glibc.malloc.arena_max=1
fi
SETS="$OUT/rays/lecture.primary.rays $OUT/rays/lecture.random.rays $OUT/rays/lecture.shadow.rays"
"$RAYBENCH/build/embree_ref" --trace-quality high --json "$OUT/embree-1.json" scenes/lecture/lecture.obj $SETS | tee "$OUT/embree-1.txt"
VECTOR="--add-modules jdk.incubator.vector"
# The heap committed and touched before timing: a heap that grows during the timed passes pays
# the kernel's first-touch page faults on every new page, which halved intersect's rate (it
# allocates its CollisionData) on incoherent rays in some runs of stop 12.
HEAP="-Xms8g -Xmx8g -XX:+AlwaysPreTouch"
# On request, the heap on 2 MiB pages: one TLB entry where 512 pages of 4 KiB need one each
# (stop 32: rayo 1.08-1.10x on incoherent rays and shadow segments, Embree as much on its own,
# docs/benchmarks.md).
if [ "${RAYO_HUGE_PAGES:-off}" = on ] || [ "${HUGE_PAGES:-off}" = on ]; then
    HEAP="$HEAP -XX:+UseTransparentHugePages"
fi
# --embree: after each set's own passes, interleaved pairs with Embree (rayo.bench.EmbreePairs).
PAIRS="--embree $RAYBENCH/build/embree_ref"
java $VECTOR $HEAP -cp target/benchmarks.jar rayo.bench.RayBench $RAYO_ARGS $PAIRS scenes/lecture/lecture.obj $SETS | tee "$OUT/rayo-jdk17.txt"
for s in primary random; do
    python3 "$RAYBENCH/compare_results.py" "$OUT/rays/lecture.$s.embree.result" "$OUT/rays/lecture.$s.rayo.result" \
        --rays "$OUT/rays/lecture.$s.rays" | tee "$OUT/compare-$s.txt"
done
python3 "$RAYBENCH/compare_results.py" "$OUT/rays/lecture.shadow.embree.result" "$OUT/rays/lecture.shadow.rayo.result" \
    --occlusion | tee "$OUT/compare-shadow.txt"
if [ -x "$JDK25" ]; then
    "$JDK25" $VECTOR $HEAP -cp target/benchmarks.jar rayo.bench.RayBench $RAYO_ARGS $PAIRS scenes/lecture/lecture.obj $SETS \
        | tee "$OUT/rayo-jdk25.txt"
fi
# What runs without the flag: the binary tree and scalar box tests (results checked too).
mkdir -p "$OUT/scalar"
java $HEAP -cp target/benchmarks.jar rayo.bench.RayBench $RAYO_ARGS --result-dir "$OUT/scalar" scenes/lecture/lecture.obj $SETS \
    | tee "$OUT/rayo-jdk17-scalar.txt"
for s in primary random; do
    python3 "$RAYBENCH/compare_results.py" "$OUT/rays/lecture.$s.embree.result" "$OUT/scalar/lecture.$s.rayo.result" \
        --rays "$OUT/rays/lecture.$s.rays" | tee "$OUT/compare-$s-scalar.txt"
done
python3 "$RAYBENCH/compare_results.py" "$OUT/rays/lecture.shadow.embree.result" "$OUT/scalar/lecture.shadow.rayo.result" \
    --occlusion | tee "$OUT/compare-shadow-scalar.txt"
"$RAYBENCH/build/embree_ref" --trace-quality high --no-results --json "$OUT/embree-2.json" scenes/lecture/lecture.obj $SETS \
    | tee "$OUT/embree-2.txt"
