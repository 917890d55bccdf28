// The walk twin: rayo's wide walks (rayo.geometry.accel.VectorWalk.walk4 and walk8, with
// Watertight.intersect), the same operations in the same order on the same exported tree,
// compiled by a C++ compiler. A measurement tool, not part of rayo: it tells what rayo's design
// costs from what the JVM's JIT costs (docs/benchmarks.md, stop 21). Its answers are rayo's, bit
// for bit (t, object and triangle of every closest hit; hit or miss of every any hit).
//
//   java --add-modules jdk.incubator.vector -cp target/benchmarks.jar rayo.bench.TreeExport SCENE.obj T.tree
//       (add -Drayo.vector.width=8 before -cp for the 8-wide tree)
//   tools/walk-twin/build.sh     (target/walk-twin/twin; with Embree linked when libembree-dev is installed)
//   target/walk-twin/twin [--copy] [--mode M] [--reps N] [--result-dir DIR] [--embree-rounds N] T.tree RAYS.rays...
//   target/walk-twin/twin [--copy] --as-embree-ref T.tree [embree_ref's options] SCENE.obj RAYS.rays
//
// For each ray file it times the closest hit (t only, as rayo's hitDistance) or, for files named
// *.shadow.rays, the any hit (as rayo's intersects), on one thread: the median of N passes after
// one warm-up. It writes NAME.twin.result (raybench's format: t, object, triangle).
//   --copy     walks the leaves' copy of the corners (Scene.Builder.copyCornersIntoLeaves), not the
//              packed vertex indices and the meshes' positions.
//   --mode M   timing experiments, not exact: 1 the boxes tested in floats, 2 the same on the copy,
//              3 boxes and triangles in floats (the copy rounded to floats); and, exact, 4 (8-wide
//              trees) the float box test made safe as in stop 21's walk8Float, on the copy (without
//              its fallback to doubles for rays beyond the float range: the lecture sets have none);
//              5 the same with the exit t1*S + slack in one FMA and checked >= 0 in place of t1 >= -sigma;
//              on packed indices, 8-wide trees, as mode 1 without its exit factor (stop 22's walk8Float on
//              a tree exported with its widened boxes, exact there): 6 written as Java writes it (the
//              maximum and minimum as a comparison and a blend, the mask read by a store and a scan of
//              the eight lanes), 7 only the maximum and minimum so, 8 only the mask so.
//   --embree-rounds N   (built with Embree) builds Embree's HIGH tree over the same triangles and
//              times, per ray file, N rounds of: an Embree pass, one pass of each variant (exact,
//              exact on the copy, modes 2 and 3, and 4 and 5 on an 8-wide tree), an Embree pass; prints each variant's median
//              ratio to the mean of the two Embree passes around it. The ratios of passes seconds
//              apart, in one process, are what a shared machine disturbs least.
//   --as-embree-ref TREE   stands in for embree_ref in RayBench's interleaved pairs (as-embree-ref.sh):
//              takes embree_ref's arguments, times TREE's closest and any hit on the one ray file and
//              prints them as embree_ref's intersect1 and occluded1 lines.
// -ffp-contract=off keeps the products unfused, as Java does, so that every t is rayo's double.
#include <immintrin.h>
#ifdef WITH_EMBREE
#include <embree3/rtcore.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double INF = std::numeric_limits<double>::infinity();
// BinaryBvh.EXIT_SCALE and CULL_SCALE.
const double EXIT_SCALE = 1 + 2 * (3 * 0x1p-53 / (1 - 3 * 0x1p-53));
constexpr double CULL_SCALE = 1 + 0x1p-30;
constexpr double SAFE_MIN = 0x1p-500, SAFE_MAX = 0x1p500, SMALL = 0x1p-250;
constexpr int VERTEX_BITS = 21;
constexpr int64_t VERTEX_MASK = (int64_t(1) << VERTEX_BITS) - 1;

struct Tree {
    int width = 0, nodes = 0, shift = 0;
    std::vector<float> boxes;
    std::vector<int32_t> children, order, objectOfPart;
    std::vector<int64_t> vertices;
    std::vector<double> corners;
    std::vector<float> cornersF; // timing experiment: the copy in floats
    std::vector<std::vector<double>> positions;
};

struct Reader {
    std::ifstream in;
    explicit Reader(const std::string& path) : in(path, std::ios::binary) {
        if (!in) throw std::runtime_error(path + ": cannot open");
    }
    template <class T> void read(T* p, size_t n) {
        in.read(reinterpret_cast<char*>(p), std::streamsize(n * sizeof(T)));
        if (!in) throw std::runtime_error("tree file ends early");
    }
    int32_t i32() { int32_t v; read(&v, 1); return v; }
};

Tree load(const std::string& path) {
    Reader r(path);
    char magic[8];
    r.read(magic, 8);
    if (std::memcmp(magic, "RAYOTRE1", 8) != 0) throw std::runtime_error(path + ": not a RAYOTRE1 file");
    Tree t;
    t.width = r.i32();
    t.nodes = r.i32();
    if (t.width != 4 && t.width != 8) throw std::runtime_error(path + ": width " + std::to_string(t.width));
    t.boxes.resize(size_t(6) * t.width * t.nodes);
    r.read(t.boxes.data(), t.boxes.size());
    t.children.resize(size_t(t.width) * t.nodes);
    r.read(t.children.data(), t.children.size());
    int m = r.i32();
    t.order.resize(m);
    r.read(t.order.data(), m);
    t.vertices.resize(m);
    r.read(t.vertices.data(), m);
    t.corners.resize(size_t(9) * m);
    r.read(t.corners.data(), t.corners.size());
    t.cornersF.assign(t.corners.begin(), t.corners.end());
    t.shift = r.i32();
    int parts = r.i32();
    t.positions.resize(parts);
    t.objectOfPart.resize(parts);
    for (int p = 0; p < parts; p++) {
        t.objectOfPart[p] = r.i32();
        int v = r.i32();
        t.positions[p].resize(size_t(3) * v);
        r.read(t.positions[p].data(), t.positions[p].size());
    }
    return t;
}

struct Ray {
    double ox, oy, oz, dx, dy, dz, tmax;
};

std::vector<Ray> readRays(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error(path + ": cannot open");
    size_t bytes = size_t(in.tellg());
    if (bytes % 56 != 0) throw std::runtime_error(path + ": not a whole number of 56-byte rays");
    std::vector<Ray> rays(bytes / 56);
    in.seekg(0);
    in.read(reinterpret_cast<char*>(rays.data()), std::streamsize(bytes));
    return rays;
}

inline bool mixedSigns(double e0, double e1, double e2) {
    return ((e0 < 0) | (e1 < 0) | (e2 < 0)) & ((e0 > 0) | (e1 > 0) | (e2 > 0));
}

inline double maxAbs6(double a, double b, double c, double d, double e, double f) {
    return std::max(std::max(std::max(std::fabs(a), std::fabs(b)), std::max(std::fabs(c), std::fabs(d))),
                    std::max(std::fabs(e), std::fabs(f)));
}

// Watertight.rescaled: the rare path for coordinates beyond 2^±250 of the origin.
__attribute__((noinline)) double rescaled(double ax, double ay, double az, double bx, double by, double bz, double cx,
                                          double cy, double cz, double sz, double maxDistance, double* bary) {
    double m = std::max(maxAbs6(ax, ay, bx, by, cx, cy),
                        std::max(std::fabs(az * sz), std::max(std::fabs(bz * sz), std::fabs(cz * sz))));
    if (!(m > 0 && m < INF)) return INF;
    int k = -std::ilogb(m);
    ax = std::ldexp(ax, k); ay = std::ldexp(ay, k); bx = std::ldexp(bx, k); by = std::ldexp(by, k);
    cx = std::ldexp(cx, k); cy = std::ldexp(cy, k);
    double zA = std::ldexp(az * sz, k), zB = std::ldexp(bz * sz, k), zC = std::ldexp(cz * sz, k);
    double e0 = bx * cy - by * cx, e1 = cx * ay - cy * ax, e2 = ax * by - ay * bx;
    if (mixedSigns(e0, e1, e2)) return INF;
    double det = e0 + e1 + e2;
    if (det == 0) return INF;
    double inv = 1 / det;
    double t = std::ldexp((e0 * zA + e1 * zB + e2 * zC) * inv, -k);
    if (!(t > 0 && t <= maxDistance && t < INF)) return INF;
    if (bary) { bary[0] = e1 * inv; bary[1] = e2 * inv; }
    return t;
}

// Watertight.intersect, called (not inlined) as C2 calls it from the walk.
__attribute__((noinline)) double intersect(const double* p, int a, int b, int c, int kx, int ky, int kz, double okx,
                                           double oky, double okz, double sx, double sy, double sz, double maxDistance,
                                           double* bary) {
    double az = p[a + kz] - okz, bz = p[b + kz] - okz, cz = p[c + kz] - okz;
    double ax = p[a + kx] - okx + sx * az, ay = p[a + ky] - oky + sy * az;
    double bx = p[b + kx] - okx + sx * bz, by = p[b + ky] - oky + sy * bz;
    double cx = p[c + kx] - okx + sx * cz, cy = p[c + ky] - oky + sy * cz;
    double e0 = bx * cy - by * cx;
    double e1 = cx * ay - cy * ax;
    double e2 = ax * by - ay * bx;
    if (mixedSigns(e0, e1, e2)) return INF;
    double det = e0 + e1 + e2;
    if (!(std::fabs(det) >= SAFE_MIN && std::fabs(det) <= SAFE_MAX)) {
        return det == 0 && maxAbs6(ax, ay, bx, by, cx, cy) >= SMALL
                   ? INF
                   : rescaled(ax, ay, az, bx, by, bz, cx, cy, cz, sz, maxDistance, bary);
    }
    double scaled = (e0 * az + e1 * bz + e2 * cz) * sz;
    if (det > 0 ? !(scaled > 0) : !(scaled < 0)) return INF;
    double inv = 1 / det;
    double t = scaled * inv;
    if (!(t > 0 && t <= maxDistance)) return INF;
    if (bary) { bary[0] = e1 * inv; bary[1] = e2 * inv; }
    return t;
}

// Timing experiment: the watertight test's operations in floats (not exact).
__attribute__((noinline)) double intersectFloat(const float* p, int a, int b, int c, int kx, int ky, int kz, float okx,
                                                float oky, float okz, float sx, float sy, float sz, double maxDistance) {
    float az = p[a + kz] - okz, bz = p[b + kz] - okz, cz = p[c + kz] - okz;
    float ax = p[a + kx] - okx + sx * az, ay = p[a + ky] - oky + sy * az;
    float bx = p[b + kx] - okx + sx * bz, by = p[b + ky] - oky + sy * bz;
    float cx = p[c + kx] - okx + sx * cz, cy = p[c + ky] - oky + sy * cz;
    float e0 = bx * cy - by * cx, e1 = cx * ay - cy * ax, e2 = ax * by - ay * bx;
    if (((e0 < 0) | (e1 < 0) | (e2 < 0)) & ((e0 > 0) | (e1 > 0) | (e2 > 0))) return INF;
    float det = e0 + e1 + e2;
    if (det == 0) return INF;
    float scaled = (e0 * az + e1 * bz + e2 * cz) * sz;
    if (det > 0 ? !(scaled > 0) : !(scaled < 0)) return INF;
    double t = double(scaled / det);
    return t > 0 && t <= maxDistance ? t : INF;
}

inline __m256d load4(const float* box, int offset) { return _mm256_cvtps_pd(_mm_loadu_ps(box + offset)); }
// VectorWalk.larger / smaller: plain comparisons, b where a < b (a > b), else a.
inline __m256d larger(__m256d a, __m256d b) { return _mm256_blendv_pd(a, b, _mm256_cmp_pd(a, b, _CMP_LT_OQ)); }
inline __m256d smaller(__m256d a, __m256d b) { return _mm256_blendv_pd(a, b, _mm256_cmp_pd(a, b, _CMP_GT_OQ)); }

struct Hit {
    double t;
    int entry;
};

inline bool wins(double t, int entry, double best, int bestEntry) {
    return t < best || bestEntry < 0 || entry < bestEntry;
}

inline double axisOf(int k, double x, double y, double z) { return k == 0 ? x : k == 1 ? y : z; }

// A visit of walk4 that entered children (entries e, +inf where not entered): farthest first by a
// network of five compare-exchanges (closest hit) or slot order (any hit), the others pushed,
// the nearest (or last entered) returned to go on into: VectorWalk.walk4's register sort.
template <bool ANY_HIT>
__attribute__((always_inline)) inline int descend4(double e0, double e1, double e2, double e3, const int32_t* kid,
                                                   int* stack, double* entries, int& top) {
    int k0 = kid[0], k1 = kid[1], k2 = kid[2], k3 = kid[3];
    if (!ANY_HIT) {
        double t;
        int k;
        if (e0 < e1) { t = e0; e0 = e1; e1 = t; k = k0; k0 = k1; k1 = k; }
        if (e2 < e3) { t = e2; e2 = e3; e3 = t; k = k2; k2 = k3; k3 = k; }
        if (e0 < e2) { t = e0; e0 = e2; e2 = t; k = k0; k0 = k2; k2 = k; }
        if (e1 < e3) { t = e1; e1 = e3; e3 = t; k = k1; k1 = k3; k3 = k; }
        if (e1 < e2) { t = e1; e1 = e2; e2 = t; k = k1; k1 = k2; k2 = k; }
    } else {
        if (e3 == INF) { e3 = e2; k3 = k2; e2 = INF; }
        if (e3 == INF) { e3 = e1; k3 = k1; e1 = INF; }
        if (e3 == INF) { e3 = e0; k3 = k0; e0 = INF; }
    }
    if (e0 != INF) { stack[top] = k0; entries[top++] = e0; }
    if (e1 != INF) { stack[top] = k1; entries[top++] = e1; }
    if (e2 != INF) { stack[top] = k2; entries[top++] = e2; }
    return k3;
}

// The ray in its watertight frame (Watertight.intersect's kx, ky, kz, okx, oky, okz, sx, sy, sz).
struct Frame {
    int kx, ky, kz;
    double okx, oky, okz, sx, sy, sz;
};

// The ray's watertight frame (TriangleBvh.walkWide): k_z the axis of the largest |d|, the shear.
inline Frame frameOf(const Ray& r) {
    double adx = std::fabs(r.dx), ady = std::fabs(r.dy), adz = std::fabs(r.dz);
    int kz = adx > ady ? (adx > adz ? 0 : 2) : (ady > adz ? 1 : 2), kx = kz == 2 ? 0 : kz + 1, ky = kx == 2 ? 0 : kx + 1;
    double sz = 1 / axisOf(kz, r.dx, r.dy, r.dz);
    double sx = -axisOf(kx, r.dx, r.dy, r.dz) * sz, sy = -axisOf(ky, r.dx, r.dy, r.dz) * sz;
    return {kx, ky, kz, axisOf(kx, r.ox, r.oy, r.oz), axisOf(ky, r.ox, r.oy, r.oz), axisOf(kz, r.ox, r.oy, r.oz),
            sx, sy, sz};
}

// The offsets of the near and far faces of each axis within a w-wide node's 6w floats
// (WideBvh.nearX and the rest): the near face is the minimum unless the direction is negative.
struct Faces {
    int nx, ny, nz, fx, fy, fz;
};

template <int w>
inline Faces facesOf(double ix, double iy, double iz) {
    int nx = ix < 0 ? 3 * w : 0, ny = iy < 0 ? 4 * w : w, nz = iz < 0 ? 5 * w : 2 * w;
    auto far = [](int near) { return near < 3 * w ? near + 3 * w : near - 3 * w; };
    return {nx, ny, nz, far(nx), far(ny), far(nz)};
}

// The leaf loop of both walks: each triangle of leaf `child` tested, the winner kept (ties: the
// least entry). Returns true when an any-hit walk has its hit.
template <bool ANY_HIT, bool COPY, bool FLOAT_TRIS>
__attribute__((always_inline)) inline bool testLeaf(const Tree& T, int child, const Frame& f, double& best,
                                                    int& bestEntry, double* found) {
    uint32_t code = ~uint32_t(child);
    for (int k = int(code >> 4), end = k + int(code & 15); k < end; k++) {
        int e = T.order[k], a, b, c;
        const double* p;
        if (COPY) {
            p = T.corners.data();
            a = 9 * k;
            b = a + 3;
            c = a + 6;
        } else {
            p = T.positions[uint32_t(e) >> T.shift].data();
            int64_t v = T.vertices[k];
            a = 3 * int(v & VERTEX_MASK);
            b = 3 * int((uint64_t(v) >> VERTEX_BITS) & VERTEX_MASK);
            c = 3 * int(uint64_t(v) >> (2 * VERTEX_BITS));
        }
        double t = FLOAT_TRIS ? intersectFloat(T.cornersF.data(), 9 * k, 9 * k + 3, 9 * k + 6, f.kx, f.ky, f.kz,
                                               float(f.okx), float(f.oky), float(f.okz), float(f.sx), float(f.sy),
                                               float(f.sz), best)
                              : intersect(p, a, b, c, f.kx, f.ky, f.kz, f.okx, f.oky, f.okz, f.sx, f.sy, f.sz, best,
                                          ANY_HIT ? nullptr : found);
        if (t != INF && wins(t, e, best, bestEntry)) {
            best = t;
            bestEntry = e;
            if (ANY_HIT) return true;
        }
    }
    return false;
}

template <bool ANY_HIT, bool COPY, bool FLOAT_BOXES = false, bool FLOAT_TRIS = false>
Hit walk4(const Tree& T, const Ray& r, int* stack, double* entries) {
    double ox = r.ox, oy = r.oy, oz = r.oz, dx = r.dx, dy = r.dy, dz = r.dz;
    double ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
    const Frame frame = frameOf(r);
    const int w = 4;
    const Faces f = facesOf<w>(ix, iy, iz);
    const int nx = f.nx, ny = f.ny, nz = f.nz, fx = f.fx, fy = f.fy, fz = f.fz;
    const float* box = T.boxes.data();
    const int32_t* kids = T.children.data();
    double found[2];
    __m256d vox = _mm256_set1_pd(ox), voy = _mm256_set1_pd(oy), voz = _mm256_set1_pd(oz);
    __m256d vix = _mm256_set1_pd(ix), viy = _mm256_set1_pd(iy), viz = _mm256_set1_pd(iz);
    const __m256d exitScale = _mm256_set1_pd(EXIT_SCALE), zero = _mm256_setzero_pd(), inf = _mm256_set1_pd(INF);
    const __m128 fox = _mm_set1_ps(float(ox)), foy = _mm_set1_ps(float(oy)), foz = _mm_set1_ps(float(oz));
    const __m128 fix = _mm_set1_ps(float(ix)), fiy = _mm_set1_ps(float(iy)), fiz = _mm_set1_ps(float(iz));
    double best = r.tmax;
    double cull = best * CULL_SCALE;
    int bestEntry = -1, top = 0, child = 0;
    while (true) {
        if (FLOAT_BOXES && child >= 0) {
            // Timing experiment: the box test in floats, four lanes (not conservative).
            int node = child, base = 6 * 4 * node, first = 4 * node;
            __m128 t0 = _mm_max_ps(_mm_max_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + nx), fox), fix),
                                              _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + ny), foy), fiy)),
                                   _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + nz), foz), fiz));
            __m128 t1 = _mm_min_ps(_mm_min_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + fx), fox), fix),
                                              _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + fy), foy), fiy)),
                                   _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(box + base + fz), foz), fiz));
            __m128 entered = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(t0, _mm_mul_ps(t1, _mm_set1_ps(1.0000003f))),
                                                   _mm_cmple_ps(t0, _mm_set1_ps(float(cull)))),
                                        _mm_cmpge_ps(t1, _mm_setzero_ps()));
            if (_mm_movemask_ps(entered) != 0) {
                alignas(16) float lane[4];
                _mm_store_ps(lane, _mm_blendv_ps(_mm_set1_ps(float(INF)), t0, entered));
                child = descend4<ANY_HIT>(lane[0], lane[1], lane[2], lane[3], kids + first, stack, entries, top);
                continue;
            }
        } else if (child >= 0) {
            int node = child, base = 6 * 4 * node, first = 4 * node;
            __m256d t0 = larger(larger(_mm256_mul_pd(_mm256_sub_pd(load4(box, base + nx), vox), vix),
                                       _mm256_mul_pd(_mm256_sub_pd(load4(box, base + ny), voy), viy)),
                                _mm256_mul_pd(_mm256_sub_pd(load4(box, base + nz), voz), viz));
            __m256d t1 = smaller(smaller(_mm256_mul_pd(_mm256_sub_pd(load4(box, base + fx), vox), vix),
                                         _mm256_mul_pd(_mm256_sub_pd(load4(box, base + fy), voy), viy)),
                                 _mm256_mul_pd(_mm256_sub_pd(load4(box, base + fz), voz), viz));
            __m256d entered = _mm256_and_pd(
                _mm256_and_pd(_mm256_cmp_pd(t0, _mm256_mul_pd(t1, exitScale), _CMP_LE_OQ),
                              _mm256_cmp_pd(t0, _mm256_set1_pd(cull), _CMP_LE_OQ)),
                _mm256_cmp_pd(t1, zero, _CMP_GE_OQ));
            if (_mm256_movemask_pd(entered) != 0) {
                alignas(32) double lane[4];
                _mm256_store_pd(lane, _mm256_blendv_pd(inf, t0, entered));
                child = descend4<ANY_HIT>(lane[0], lane[1], lane[2], lane[3], kids + first, stack, entries, top);
                continue;
            }
        } else {
            double before = best;
            if (testLeaf<ANY_HIT, COPY, FLOAT_TRIS>(T, child, frame, best, bestEntry, found)) return {best, bestEntry};
            if (best != before) cull = best * CULL_SCALE;
        }
        while (true) {
            if (top == 0) return {bestEntry < 0 ? INF : best, bestEntry};
            top--;
            if (entries[top] <= cull) {
                child = stack[top];
                break;
            }
        }
    }
}


// The 8-wide walk (VectorWalk.walk8): all eight boxes of a node in one visit, the nearest child
// entered next, the others pushed and sorted. FLOAT_BOXES: the boxes tested as eight floats in
// one 256-bit operation (Embree's BVH8 on AVX2; timing only, not conservative); otherwise as
// two four-double halves, exactly as rayo's 4-wide test.
template <bool ANY_HIT, bool COPY, bool FLOAT_BOXES, bool FLOAT_TRIS, bool SAFE = false, bool FUSED = false, int JAVA = 0>
Hit walk8(const Tree& T, const Ray& r, int* stack, double* entries) {
    double ox = r.ox, oy = r.oy, oz = r.oz, dx = r.dx, dy = r.dy, dz = r.dz;
    double ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
    const Frame frame = frameOf(r);
    const int w = 8;
    const Faces f = facesOf<w>(ix, iy, iz);
    const int nx = f.nx, ny = f.ny, nz = f.nz, fx = f.fx, fy = f.fy, fz = f.fz;
    const float* box = T.boxes.data();
    const int32_t* kids = T.children.data();
    double found[2];
    const __m256 fox = _mm256_set1_ps(float(ox)), foy = _mm256_set1_ps(float(oy)), foz = _mm256_set1_ps(float(oz));
    const __m256 fix = _mm256_set1_ps(float(ix)), fiy = _mm256_set1_ps(float(iy)), fiz = _mm256_set1_ps(float(iz));
    const __m256d vox = _mm256_set1_pd(ox), voy = _mm256_set1_pd(oy), voz = _mm256_set1_pd(oz);
    const __m256d vix = _mm256_set1_pd(ix), viy = _mm256_set1_pd(iy), viz = _mm256_set1_pd(iz);
    const __m256d exitScale = _mm256_set1_pd(EXIT_SCALE), zero = _mm256_setzero_pd();
    // SAFE (rayo's stop-21 walk8Float, exact): sigma bounds the origin's rounding, carried by the
    // rounded inverse; the exit is widened by S and an absolute slack, the cull rounded up.
    double sigma = 0;
    if (!std::isinf(ix)) sigma = std::max(sigma, std::fabs(ox * ix));
    if (!std::isinf(iy)) sigma = std::max(sigma, std::fabs(oy * iy));
    if (!std::isinf(iz)) sigma = std::max(sigma, std::fabs(oz * iz));
    sigma = sigma * 0x1p-23 + 0x1p-124;
    const float S = 1 + 0x1p-20f;
    auto up = [](double x) { float f = float(x); return double(f) < x ? std::nextafter(f, INFINITY) : f; };
    const __m256 safeScale = _mm256_set1_ps(S), exitSlack = _mm256_set1_ps(up(sigma * (1 + S) * (1 + 0x1p-20)));
    const __m256 lowestExit = _mm256_set1_ps(-up(sigma));
    auto safeCull = [&](double b) { return double(up(b * CULL_SCALE * S + sigma * (1 + 0x1p-20))); };
    double best = r.tmax;
    double cull = SAFE ? safeCull(best) : best * CULL_SCALE;
    int bestEntry = -1, top = 0, child = 0;
    while (true) {
        if (child >= 0) {
            int node = child, base = 6 * 8 * node, first = 8 * node;
            int bits;
            alignas(32) float lanef[8];
            alignas(32) double laned[8];
            if (FLOAT_BOXES) {
                // JAVA & 1: the maximum and minimum as Java's walk8Float writes them (a comparison and a
                // blend, VectorWalk.larger and smaller), not one vmaxps / vminps.
                auto mx = [](__m256 a, __m256 b) {
                    return (JAVA & 1) ? _mm256_blendv_ps(a, b, _mm256_cmp_ps(a, b, _CMP_LT_OQ)) : _mm256_max_ps(a, b);
                };
                auto mn = [](__m256 a, __m256 b) {
                    return (JAVA & 1) ? _mm256_blendv_ps(a, b, _mm256_cmp_ps(a, b, _CMP_GT_OQ)) : _mm256_min_ps(a, b);
                };
                __m256 t0 = mx(
                    mx(_mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + nx), fox), fix),
                       _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + ny), foy), fiy)),
                    _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + nz), foz), fiz));
                __m256 t1 = mn(
                    mn(_mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + fx), fox), fix),
                       _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + fy), foy), fiy)),
                    _mm256_mul_ps(_mm256_sub_ps(_mm256_loadu_ps(box + base + fz), foz), fiz));
                __m256 fusedExit = FUSED ? _mm256_fmadd_ps(t1, safeScale, exitSlack) : t1;
                __m256 entered = FUSED
                    ? _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(t0, fusedExit, _CMP_LE_OQ),
                                                  _mm256_cmp_ps(t0, _mm256_set1_ps(float(cull)), _CMP_LE_OQ)),
                                    _mm256_cmp_ps(fusedExit, _mm256_setzero_ps(), _CMP_GE_OQ))
                    : SAFE
                    ? _mm256_and_ps(
                          _mm256_and_ps(_mm256_cmp_ps(t0, _mm256_add_ps(_mm256_mul_ps(t1, safeScale), exitSlack), _CMP_LE_OQ),
                                        _mm256_cmp_ps(t0, _mm256_set1_ps(float(cull)), _CMP_LE_OQ)),
                          _mm256_cmp_ps(t1, lowestExit, _CMP_GE_OQ))
                    : _mm256_and_ps(
                          _mm256_and_ps(_mm256_cmp_ps(t0, JAVA ? t1 : _mm256_mul_ps(t1, _mm256_set1_ps(1.0000003f)), _CMP_LE_OQ),
                                        _mm256_cmp_ps(t0, _mm256_set1_ps(float(cull)), _CMP_LE_OQ)),
                          _mm256_cmp_ps(t1, _mm256_setzero_ps(), _CMP_GE_OQ));
                if (JAVA & 2) {
                    // Java's reading of the mask (JDK 17, no movemask): any lane entered, then the
                    // entries blended with +inf, stored, and all eight lanes scanned.
                    if (_mm256_testz_ps(entered, entered)) {
                        bits = 0;
                    } else {
                        _mm256_store_ps(lanef, _mm256_blendv_ps(_mm256_set1_ps(INFINITY), t0, entered));
                        bits = 0;
                        for (int c = 0; c < 8; c++) {
                            if (lanef[c] != INFINITY) bits |= 1 << c;
                        }
                    }
                } else {
                    bits = _mm256_movemask_ps(entered);
                    if (bits) _mm256_store_ps(lanef, t0);
                }
            } else {
                int b2 = bits = 0;
                for (int h = 0; h < 2; h++) {
                    int o = base + 4 * h;
                    __m256d t0 = larger(larger(_mm256_mul_pd(_mm256_sub_pd(load4(box, o + nx), vox), vix),
                                               _mm256_mul_pd(_mm256_sub_pd(load4(box, o + ny), voy), viy)),
                                        _mm256_mul_pd(_mm256_sub_pd(load4(box, o + nz), voz), viz));
                    __m256d t1 = smaller(smaller(_mm256_mul_pd(_mm256_sub_pd(load4(box, o + fx), vox), vix),
                                                 _mm256_mul_pd(_mm256_sub_pd(load4(box, o + fy), voy), viy)),
                                         _mm256_mul_pd(_mm256_sub_pd(load4(box, o + fz), voz), viz));
                    __m256d entered = _mm256_and_pd(
                        _mm256_and_pd(_mm256_cmp_pd(t0, _mm256_mul_pd(t1, exitScale), _CMP_LE_OQ),
                                      _mm256_cmp_pd(t0, _mm256_set1_pd(cull), _CMP_LE_OQ)),
                        _mm256_cmp_pd(t1, zero, _CMP_GE_OQ));
                    b2 |= _mm256_movemask_pd(entered) << (4 * h);
                    _mm256_store_pd(laned + 4 * h, t0);
                }
                bits = b2;
            }
            if (bits) {
                int pushed = top;
                int c = __builtin_ctz(bits);
                bits &= bits - 1;
                double near = FLOAT_BOXES ? double(lanef[c]) : laned[c];
                int next = kids[first + c];
                while (bits) {
                    c = __builtin_ctz(bits);
                    bits &= bits - 1;
                    double e = FLOAT_BOXES ? double(lanef[c]) : laned[c];
                    if (ANY_HIT || e < near) {
                        stack[top] = next;
                        entries[top++] = near;
                        near = e;
                        next = kids[first + c];
                    } else {
                        stack[top] = kids[first + c];
                        entries[top++] = e;
                    }
                }
                if (!ANY_HIT && top - pushed > 1) {
                    for (int i = pushed + 1; i < top; i++) { // insertion sort, nearest on top (WideBvh.sortPushed)
                        double e = entries[i];
                        int s = stack[i], j = i - 1;
                        while (j >= pushed && entries[j] < e) {
                            entries[j + 1] = entries[j];
                            stack[j + 1] = stack[j];
                            j--;
                        }
                        entries[j + 1] = e;
                        stack[j + 1] = s;
                    }
                }
                child = next;
                continue;
            }
        } else {
            double before = best;
            if (testLeaf<ANY_HIT, COPY, FLOAT_TRIS>(T, child, frame, best, bestEntry, found)) return {best, bestEntry};
            if (best != before) cull = SAFE ? safeCull(best) : best * CULL_SCALE;
        }
        while (true) {
            if (top == 0) return {bestEntry < 0 ? INF : best, bestEntry};
            top--;
            if (entries[top] <= cull) {
                child = stack[top];
                break;
            }
        }
    }
}

template <bool ANY_HIT, bool COPY, bool FB = false, bool FT = false, bool SAFE = false, bool FUSED = false, int JAVA = 0>
double pass(const Tree& T, const std::vector<Ray>& rays, std::vector<Hit>& out) {
    static int stack[544];
    static double entries[544];
    auto start = std::chrono::steady_clock::now();
    if (T.width == 8) {
        for (size_t i = 0; i < rays.size(); i++) out[i] = walk8<ANY_HIT, COPY, FB, FT, SAFE, FUSED, JAVA>(T, rays[i], stack, entries);
    } else {
        for (size_t i = 0; i < rays.size(); i++) out[i] = walk4<ANY_HIT, COPY, FB, FT>(T, rays[i], stack, entries);
    }
    std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
    return double(rays.size()) / s.count();
}

int MODE = 0; // experiments: 1 float boxes, 2 float boxes + copy, 3 float boxes + float copy of the corners,
              // 4 (8-wide only) float boxes made safe (exact answers) + copy

template <bool ANY_HIT>
double timed(const Tree& T, bool copy, const std::vector<Ray>& rays, std::vector<Hit>& out, int reps) {
    std::vector<double> rates;
    for (int i = 0; i <= reps; i++) {
        double rate = MODE == 1 ? pass<ANY_HIT, false, true>(T, rays, out)
                      : MODE == 2 ? pass<ANY_HIT, true, true>(T, rays, out)
                      : MODE == 3 ? pass<ANY_HIT, true, true, true>(T, rays, out)
                      : MODE == 4 ? pass<ANY_HIT, true, true, false, true>(T, rays, out)
                      : MODE == 5 ? pass<ANY_HIT, true, true, false, true, true>(T, rays, out)
                      : MODE == 6 ? pass<ANY_HIT, false, true, false, false, false, 3>(T, rays, out)
                      : MODE == 7 ? pass<ANY_HIT, false, true, false, false, false, 1>(T, rays, out)
                      : MODE == 8 ? pass<ANY_HIT, false, true, false, false, false, 2>(T, rays, out)
                      : copy ? pass<ANY_HIT, true>(T, rays, out) : pass<ANY_HIT, false>(T, rays, out);
        if (i > 0) rates.push_back(rate); // the first pass warms the caches
    }
    std::sort(rates.begin(), rates.end());
    return rates[rates.size() / 2];
}

std::string stem(const std::string& path) {
    std::string name = path.substr(path.find_last_of('/') + 1);
    return name.size() > 5 && name.compare(name.size() - 5, 5, ".rays") == 0 ? name.substr(0, name.size() - 5) : name;
}

#ifdef WITH_EMBREE
// Embree 3 on the same triangles (one geometry per part, as embree_ref builds one per object),
// HIGH quality, one thread: passes of rtcIntersect1 / rtcOccluded1 interleaved with the twin's.
struct Embree {
    RTCDevice device;
    RTCScene scene;
};

Embree buildEmbree(const Tree& T) {
    Embree e;
    e.device = rtcNewDevice("threads=1");
    e.scene = rtcNewScene(e.device);
    rtcSetSceneBuildQuality(e.scene, RTC_BUILD_QUALITY_HIGH);
    size_t parts = T.positions.size();
    std::vector<std::vector<uint32_t>> tris(parts);
    std::vector<size_t> count(parts, 0);
    uint32_t mask = (uint32_t(1) << T.shift) - 1;
    for (size_t k = 0; k < T.order.size(); k++) count[uint32_t(T.order[k]) >> T.shift]++;
    for (size_t p = 0; p < parts; p++) tris[p].resize(3 * count[p]);
    for (size_t k = 0; k < T.order.size(); k++) {
        uint32_t part = uint32_t(T.order[k]) >> T.shift, tri = uint32_t(T.order[k]) & mask;
        int64_t v = T.vertices[k];
        tris[part][3 * tri] = uint32_t(v & VERTEX_MASK);
        tris[part][3 * tri + 1] = uint32_t((uint64_t(v) >> VERTEX_BITS) & VERTEX_MASK);
        tris[part][3 * tri + 2] = uint32_t(uint64_t(v) >> (2 * VERTEX_BITS));
    }
    for (size_t p = 0; p < parts; p++) {
        RTCGeometry g = rtcNewGeometry(e.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        size_t nv = T.positions[p].size() / 3;
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 12, nv));
        for (size_t i = 0; i < 3 * nv; i++) vb[i] = float(T.positions[p][i]);
        auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 12,
                                                                  count[p]));
        std::memcpy(ib, tris[p].data(), tris[p].size() * 4);
        rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
        rtcCommitGeometry(g);
        rtcAttachGeometry(e.scene, g);
        rtcReleaseGeometry(g);
    }
    rtcCommitScene(e.scene);
    return e;
}

double embreePass(const Embree& e, const std::vector<Ray>& rays, bool anyHit, std::vector<char>& hit) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    auto start = std::chrono::steady_clock::now();
    for (size_t i = 0; i < rays.size(); i++) {
        const Ray& r = rays[i];
        RTCRayHit rh;
        rh.ray.org_x = float(r.ox); rh.ray.org_y = float(r.oy); rh.ray.org_z = float(r.oz);
        rh.ray.dir_x = float(r.dx); rh.ray.dir_y = float(r.dy); rh.ray.dir_z = float(r.dz);
        rh.ray.tnear = 0.0f;
        rh.ray.tfar = float(r.tmax);
        rh.ray.time = 0.0f;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        if (anyHit) {
            rtcOccluded1(e.scene, &ctx, &rh.ray);
            hit[i] = rh.ray.tfar < 0.0f;
        } else {
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
            rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(e.scene, &ctx, &rh);
            hit[i] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
    }
    std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
    return double(rays.size()) / s.count();
}

// One pass of variant v (0 exact compact, 1 exact copied, 2 float boxes copied, 3 float boxes and triangles,
// 4 float boxes made safe, copied: exact; 8-wide trees only, a 4-wide tree runs variant 2 there).
double variantPass(int v, const Tree& T, const std::vector<Ray>& rays, bool anyHit, std::vector<Hit>& out) {
    if (anyHit) {
        return v == 0 ? pass<true, false>(T, rays, out) : v == 1 ? pass<true, true>(T, rays, out)
               : v == 2 ? pass<true, true, true>(T, rays, out) : v == 3 ? pass<true, true, true, true>(T, rays, out)
               : v == 4 ? pass<true, true, true, false, true>(T, rays, out)
               : pass<true, true, true, false, true, true>(T, rays, out);
    }
    return v == 0 ? pass<false, false>(T, rays, out) : v == 1 ? pass<false, true>(T, rays, out)
           : v == 2 ? pass<false, true, true>(T, rays, out) : v == 3 ? pass<false, true, true, true>(T, rays, out)
           : v == 4 ? pass<false, true, true, false, true>(T, rays, out)
           : pass<false, true, true, false, true, true>(T, rays, out);
}

void embreePairs(const Tree& T, const std::vector<std::string>& files, int rounds) {
    auto t0 = std::chrono::steady_clock::now();
    Embree e = buildEmbree(T);
    std::chrono::duration<double> built = std::chrono::steady_clock::now() - t0;
    std::printf("Embree %d.%d.%d, HIGH build of the same triangles, one thread: %.0f ms\n",
                int(rtcGetDeviceProperty(e.device, RTC_DEVICE_PROPERTY_VERSION_MAJOR)),
                int(rtcGetDeviceProperty(e.device, RTC_DEVICE_PROPERTY_VERSION_MINOR)),
                int(rtcGetDeviceProperty(e.device, RTC_DEVICE_PROPERTY_VERSION_PATCH)), built.count() * 1e3);
    const char* names[6] = {"exact, packed indices (rayo's default)", "exact, corners copied (copyCornersIntoLeaves)",
                            "float boxes, corners copied (timing only)", "float boxes and triangles (timing only)",
                            "float boxes made safe, corners copied (exact)",
                            "the same, exit in one FMA, checked >= 0 (exact)"};
    const int variants = T.width == 8 ? 6 : 4;
    for (const std::string& file : files) {
        std::vector<Ray> rays = readRays(file);
        std::string name = stem(file);
        bool shadow = name.size() > 7 && name.compare(name.size() - 7, 7, ".shadow") == 0;
        std::vector<Hit> hits(rays.size());
        std::vector<char> hit(rays.size());
        std::vector<double> embree, ratio[6];
        // Warm-up: one pass of each.
        embreePass(e, rays, shadow, hit);
        for (int v = 0; v < variants; v++) variantPass(v, T, rays, shadow, hits);
        for (int r = 0; r < rounds; r++) {
            double before = embreePass(e, rays, shadow, hit);
            double rate[6];
            for (int v = 0; v < variants; v++) rate[v] = variantPass(v, T, rays, shadow, hits);
            double after = embreePass(e, rays, shadow, hit);
            double ref = 0.5 * (before + after);
            embree.push_back(ref);
            for (int v = 0; v < variants; v++) ratio[v].push_back(rate[v] / ref);
        }
        auto median = [](std::vector<double> x) {
            std::sort(x.begin(), x.end());
            return x[x.size() / 2];
        };
        std::printf("rays %s: %zu, %s; Embree %s median %.2f Mrays/s\n", name.c_str(), rays.size(),
                    shadow ? "any hit" : "closest hit", shadow ? "rtcOccluded1" : "rtcIntersect1", median(embree) / 1e6);
        for (int v = 0; v < variants; v++) {
            std::vector<double> x = ratio[v];
            std::sort(x.begin(), x.end());
            std::printf("  twin %-46s %.3f x Embree (%.3f .. %.3f)\n", names[v], median(ratio[v]), x.front(), x.back());
        }
    }
    rtcReleaseScene(e.scene);
    rtcReleaseDevice(e.device);
}
#endif

}  // namespace

int main(int argc, char** argv) {
    try {
        bool copy = false;
        int reps = 5, embreeRounds = 0;
        std::string resultDir, asEmbreeRef;
        std::vector<std::string> files;
        for (int i = 1; i < argc; i++) {
            std::string a = argv[i];
            if (a == "--copy") copy = true;
            else if (a == "--reps" && i + 1 < argc) reps = std::atoi(argv[++i]);
            else if (a == "--result-dir" && i + 1 < argc) resultDir = argv[++i];
            else if (a == "--mode" && i + 1 < argc) MODE = std::atoi(argv[++i]);
            else if (a == "--embree-rounds" && i + 1 < argc) embreeRounds = std::atoi(argv[++i]);
            else if (a == "--as-embree-ref" && i + 1 < argc) asEmbreeRef = argv[++i];
            else if (!asEmbreeRef.empty() && a == "--trace-quality" && i + 1 < argc) i++; // embree_ref's options, ignored
            else if (!asEmbreeRef.empty() && a == "--no-results") continue;
            else files.push_back(a);
        }
        if (!asEmbreeRef.empty()) {
            // Stands in for embree_ref in RayBench's interleaved pairs (EmbreePairs): embree_ref's
            // arguments (SCENE.obj RAYS.rays), the twin's tree instead of the scene, its lines.
            if (files.size() != 2) throw std::runtime_error("--as-embree-ref TREE takes SCENE.obj RAYS.rays");
            Tree T = load(asEmbreeRef);
            std::vector<Ray> rays = readRays(files[1]);
            std::vector<Hit> hits(rays.size());
            double closest = timed<false>(T, copy, rays, hits, reps), any = timed<true>(T, copy, rays, hits, reps);
            std::printf("twin %s (%s)\n  [high bvh] intersect1: 1T %8.2f Mrays/s\n  [high bvh] occluded1 : 1T %8.2f Mrays/s\n",
                        asEmbreeRef.c_str(), copy ? "corners copied" : "packed vertex indices", closest / 1e6, any / 1e6);
            return 0;
        }
        if (files.size() < 2 || reps < 1) {
            std::fprintf(stderr, "usage: twin [--copy] [--mode M] [--reps N] [--result-dir DIR] [--embree-rounds N] T.tree RAYS.rays...\n");
            return 2;
        }
        Tree T = load(files[0]);
#ifdef WITH_EMBREE
        if (embreeRounds > 0) {
            embreePairs(T, std::vector<std::string>(files.begin() + 1, files.end()), embreeRounds);
            return 0;
        }
#endif
        std::printf("tree %s: %d nodes, %zu leaf entries, %zu parts; leaves: %s\n", files[0].c_str(), T.nodes,
                    T.order.size(), T.positions.size(), copy ? "corners copied" : "packed vertex indices");
        for (size_t f = 1; f < files.size(); f++) {
            std::vector<Ray> rays = readRays(files[f]);
            std::vector<Hit> hits(rays.size());
            std::string name = stem(files[f]);
            bool shadow = name.size() > 7 && name.compare(name.size() - 7, 7, ".shadow") == 0;
            double rate = shadow ? timed<true>(T, copy, rays, hits, reps) : timed<false>(T, copy, rays, hits, reps);
            std::printf("rays %s: %zu, %s %.3f Mrays/s\n", name.c_str(), rays.size(),
                        shadow ? "any hit" : "closest hit (t)", rate / 1e6);
            std::string dir = resultDir.empty() ? files[f].substr(0, files[f].find_last_of('/') + 1) : resultDir + "/";
            std::ofstream out(dir + name + ".twin.result", std::ios::binary);
            uint32_t mask = (uint32_t(1) << T.shift) - 1;
            for (const Hit& h : hits) {
                double t = h.entry < 0 ? INF : h.t;
                int32_t object = h.entry < 0 ? -1 : T.objectOfPart[uint32_t(h.entry) >> T.shift];
                int32_t triangle = h.entry < 0 ? -1 : int32_t(uint32_t(h.entry) & mask);
                out.write(reinterpret_cast<const char*>(&t), 8);
                out.write(reinterpret_cast<const char*>(&object), 4);
                out.write(reinterpret_cast<const char*>(&triangle), 4);
            }
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "twin: %s\n", e.what());
        return 1;
    }
}
