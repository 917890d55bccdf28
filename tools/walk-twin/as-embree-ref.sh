#!/usr/bin/env bash
# The walk twin in embree_ref's place, for RayBench's interleaved pairs (--embree), so that they
# give rayo's rate as a ratio of the twin's: what the JIT costs. TWIN_TREE names the exported
# tree; TWIN_ARGS may add --copy.
#   TWIN_TREE=target/walk-twin/lecture.tree java ... rayo.bench.RayBench --embree tools/walk-twin/as-embree-ref.sh ...
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exec "$here/../../target/walk-twin/twin" ${TWIN_ARGS:-} --as-embree-ref "${TWIN_TREE:?TWIN_TREE names the exported tree}" "$@"
