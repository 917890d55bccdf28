#!/usr/bin/env bash
# Two builds of rayo timed in one JVM, pass for pass (rayo.bench.BuildComparison): the commit
# REV against the working tree, on the lecture scene and raybench's three ray sets.
# Usage: scripts/compare-builds.sh REV [ROUNDS] [-- 'PROPS' ...]
#   each PROPS (for instance 'rayo.vector.width=4' or 'query=intersect') adds the working
#   tree's build once more with those settings. REV must have rayo.bench.PassRunner (stop 10 on).
set -euo pipefail
cd "$(dirname "$0")/.."
REV=${1:?usage: scripts/compare-builds.sh REV [ROUNDS] [-- PROPS ...]}
ROUNDS=${2:-12}
shift $(( $# >= 2 ? 2 : 1 ))
[ "${1:-}" = "--" ] && shift
OUT=target/compare-builds
RAYS=target/side-by-side/rays
mkdir -p "$OUT"
[ -f scenes/lecture/lecture.obj ] || mvn -q compile exec:java@lecture-scene
[ -f "$RAYS/lecture.primary.rays" ] || python3 ../shared/tools/raybench/make_rays.py scenes/lecture/lecture.obj "$RAYS" \
    --up 0 0 1 --eye 0 -70 40 --target 0 0 0 --fov 45
rm -rf "$OUT/base"
git worktree add --detach "$OUT/base" "$REV" >/dev/null
(cd "$OUT/base" && mvn -q -Pjmh package -DskipTests) && cp "$OUT/base/target/benchmarks.jar" "$OUT/base.jar"
git worktree remove --force "$OUT/base"
mvn -q -Pjmh package -DskipTests && cp target/benchmarks.jar "$OUT/work.jar"
# The build loaded first runs slower than the same jar loaded later, so a copy of the base is
# loaded first and thrown away; the ratios are taken against the second build, REV itself.
BUILDS=("$OUT/base.jar" "$OUT/base.jar" "$OUT/work.jar")
for props in "$@"; do BUILDS+=("$OUT/work.jar|$props"); done
java --add-modules jdk.incubator.vector -Xmx12g -Dcompare.reference=1 -cp "$OUT/work.jar" rayo.bench.BuildComparison "$ROUNDS" \
    scenes/lecture/lecture.obj "${BUILDS[@]}" -- "$RAYS/lecture.primary.rays" "$RAYS/lecture.random.rays" \
    "$RAYS/lecture.shadow.rays"
