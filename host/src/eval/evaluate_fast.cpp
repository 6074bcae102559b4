// Fast CPU evaluator: the same surfaces as evaluate.cpp (the reference), computed for throughput
// (docs/PERFORMANCE.md, "Evaluation", has the design and its measurements).
//
//   1. Runs: consecutive coordinates on one patch share one load of its control points; run
//      ends are found in registers while loading each block, and after short runs the next
//      patches are prefetched.
//   2. Per run, quintic triangles are converted to the power form
//      H(u, v) = sum_{j+k<=5} a_jk u^j v^k, a_jk = 5!/((5-j-k)! j! k!) Du^j Dv^k b_00; BB patches
//      keep their control points.
//   3. Kernels over W points at once (W = 8, 4 or 2 doubles: AVX-512, AVX2, SSE2 / portable):
//      a 2D Horner scheme for triangles, the Fang & Zhu basis by Horner's rule for BB patches.
//      Derivative order and rational or not are template parameters: no per-point branches.
//   4. Packed coordinates and outputs are (de)interleaved in registers; a run's last points
//      still get a full-width block, which overlaps the run's previous block or writes ahead
//      into outputs that later runs of the same thread overwrite.
//   5. Threads take chunks of the coordinate array from an atomic counter (dynamic balance).
//
// Deviations from the reference, and why:
// - The power form differs from the Bernstein sums by rounding only: its coefficients are at
//   most ~1000x the net's size, well within the 1e-12 relative tolerance the tests check.
// - The reference computes second derivatives whenever a normal is requested, only for the
//   fallback at degenerate points (cross(du, dv) ~ 0). Here such lanes are detected after the
//   vectorised pass and re-evaluated with the reference, so the common case stays first order.
//
// On x86-64 with GCC the kernels are compiled for x86-64-v4, x86-64-v3 and the baseline
// (function target attributes) and the best the CPU supports is chosen at run time; everything
// below the entry points is always_inline, so no code compiled for one ISA calls another. Other
// compilers, and QUINTESS_PORTABLE_SIMD builds, get the baseline only.
#if defined(__GNUC__)
// Vector arguments of always_inline helpers never cross an ABI boundary.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <thread>
#include <vector>

#include "bernstein.h"
#include "gregory_blend.h"
#include "quintess/evaluate.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(QUINTESS_PORTABLE_SIMD)
#define QUINTESS_X86_LEVELS 1
#else
#define QUINTESS_X86_LEVELS 0
#endif
#if defined(__GNUC__)
#define QUINTESS_INLINE inline __attribute__((always_inline))
#define QUINTESS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define QUINTESS_INLINE inline
#define QUINTESS_INLINE_LAMBDA
#endif
#if defined(__GNUC__) && !defined(QUINTESS_PORTABLE_SIMD)
#define QUINTESS_VECTOR_EXT 1
#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define QUINTESS_SHUFFLE 1
#endif
#endif
#endif
#ifndef QUINTESS_VECTOR_EXT
#define QUINTESS_VECTOR_EXT 0
#endif
#ifndef QUINTESS_SHUFFLE
#define QUINTESS_SHUFFLE 0
#endif

namespace quintess {
namespace {

// ---- SIMD vectors of W doubles ---------------------------------------------------------------

#if QUINTESS_VECTOR_EXT
template <int W> struct VecOf {
    using type [[gnu::vector_size(8 * W)]] = double;
};
template <int W> using Vec = typename VecOf<W>::type;
template <int W> struct BitsOf {
    using type [[gnu::vector_size(8 * W)]] = uint64_t;
};
#else
// Portable stand-in with the same operators (the compiler may still vectorise the lane loops).
template <int W> struct Vec {
    double a[W];
    double& operator[](int l) { return a[l]; }
    double operator[](int l) const { return a[l]; }
#define QUINTESS_VEC_OP(op)                                                                             \
    friend Vec operator op(const Vec& x, const Vec& y) {                                          \
        Vec r;                                                                                    \
        for (int l = 0; l < W; ++l) r.a[l] = x.a[l] op y.a[l];                                    \
        return r;                                                                                 \
    }                                                                                             \
    friend Vec operator op(const Vec& x, double y) {                                              \
        Vec r;                                                                                    \
        for (int l = 0; l < W; ++l) r.a[l] = x.a[l] op y;                                         \
        return r;                                                                                 \
    }                                                                                             \
    friend Vec operator op(double x, const Vec& y) {                                              \
        Vec r;                                                                                    \
        for (int l = 0; l < W; ++l) r.a[l] = x op y.a[l];                                         \
        return r;                                                                                 \
    }
    QUINTESS_VEC_OP(+)
    QUINTESS_VEC_OP(-)
    QUINTESS_VEC_OP(*)
    QUINTESS_VEC_OP(/)
#undef QUINTESS_VEC_OP
};
#endif

// Broadcast. Written as (-0.0, ...) + s, which folds to a plain broadcast (x + -0.0 == x for
// every x); a lane-by-lane loop makes GCC emit masked inserts.
template <int W> QUINTESS_INLINE Vec<W> splat(double s) {
    Vec<W> r;
    for (int l = 0; l < W; ++l) r[l] = -0.0;
    return r + s;
}
template <int W> QUINTESS_INLINE Vec<W> zero() { return Vec<W>{}; }
template <int W> QUINTESS_INLINE Vec<W> loadu(const void* p) {
    Vec<W> r;
    std::memcpy(&r, p, sizeof r);
    return r;
}
template <int W> QUINTESS_INLINE void storeu(void* p, const Vec<W>& x) { std::memcpy(p, &x, sizeof x); }

// Coordinates: u and v of W consecutive PatchCoords. The packed layout (patch, 4 bytes of
// padding, u, v: 24 bytes) is read as 3W doubles and de-interleaved in registers.
constexpr bool kPackedCoords =
    sizeof(PatchCoord) == 24 && offsetof(PatchCoord, u) == 8 && offsetof(PatchCoord, v) == 16;

template <int W>
QUINTESS_INLINE void loadUV(const PatchCoord* c, int lanes, Vec<W>& u, Vec<W>& v) {
#if QUINTESS_SHUFFLE
    if constexpr (kPackedCoords && (W == 2 || W == 4 || W == 8)) {
        if (lanes == W) {
            const char* p = reinterpret_cast<const char*>(c);
            const Vec<W> a = loadu<W>(p), b = loadu<W>(p + 8 * W), d = loadu<W>(p + 16 * W);
            if constexpr (W == 8) {
                const Vec<W> tu = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
                const Vec<W> tv = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
                u = __builtin_shufflevector(tu, d, 0, 1, 2, 3, 4, 8, 11, 14);
                v = __builtin_shufflevector(tv, d, 0, 1, 2, 3, 4, 9, 12, 15);
            } else if constexpr (W == 4) {
                const Vec<W> tu = __builtin_shufflevector(a, b, 1, 4, 7, 0);
                const Vec<W> tv = __builtin_shufflevector(a, b, 2, 5, 0, 0);
                u = __builtin_shufflevector(tu, d, 0, 1, 2, 6);
                v = __builtin_shufflevector(tv, d, 0, 1, 4, 7);
            } else {
                u = __builtin_shufflevector(a, d, 1, 2);
                v = __builtin_shufflevector(b, d, 0, 3);
            }
            return;
        }
    }
#endif
    // Partial block: the missing lanes repeat lane 0 (computed, never stored).
    Vec<W> uu = zero<W>(), vv = zero<W>();
    for (int l = 0; l < W; ++l) {
        const PatchCoord& pc = c[l < lanes ? l : 0];
        uu[l] = pc.u;
        vv[l] = pc.v;
    }
    u = uu;
    v = vv;
}

// One output: element i goes to p[i*stride .. +3) (p = buffer + offset; null: not requested).
struct Out {
    double* p = nullptr;
    size_t stride = 3;
};

template <int W>
QUINTESS_INLINE void store3(const Out& o, size_t first, int lanes, const Vec<W>& x, const Vec<W>& y,
                      const Vec<W>& z) {
    if (!o.p) return;
    double* dst = o.p + first * o.stride;
#if QUINTESS_SHUFFLE
    if constexpr (W == 2 || W == 4 || W == 8) {
        if (o.stride == 3) {
            // x0 y0 z0 x1 y1 z1 ... in three registers.
            Vec<W> r0, r1, r2;
            if constexpr (W == 8) {
                const Vec<W> t0 = __builtin_shufflevector(x, y, 0, 8, 0, 1, 9, 0, 2, 10);
                const Vec<W> t1 = __builtin_shufflevector(x, y, 0, 3, 11, 0, 4, 12, 0, 5);
                const Vec<W> t2 = __builtin_shufflevector(x, y, 13, 0, 6, 14, 0, 7, 15, 0);
                r0 = __builtin_shufflevector(t0, z, 0, 1, 8, 3, 4, 9, 6, 7);
                r1 = __builtin_shufflevector(t1, z, 10, 1, 2, 11, 4, 5, 12, 7);
                r2 = __builtin_shufflevector(t2, z, 0, 13, 2, 3, 14, 5, 6, 15);
            } else if constexpr (W == 4) {
                const Vec<W> t0 = __builtin_shufflevector(x, y, 0, 4, 0, 1);
                const Vec<W> t1 = __builtin_shufflevector(x, y, 5, 0, 2, 6);
                const Vec<W> t2 = __builtin_shufflevector(x, y, 0, 3, 7, 0);
                r0 = __builtin_shufflevector(t0, z, 0, 1, 4, 3);
                r1 = __builtin_shufflevector(t1, z, 0, 5, 2, 3);
                r2 = __builtin_shufflevector(t2, z, 6, 1, 2, 7);
            } else {
                r0 = __builtin_shufflevector(x, y, 0, 2);
                r1 = __builtin_shufflevector(z, x, 0, 3);
                r2 = __builtin_shufflevector(y, z, 1, 3);
            }
            if (lanes == W) {
                storeu<W>(dst, r0);
                storeu<W>(dst + W, r1);
                storeu<W>(dst + 2 * W, r2);
            } else {
                double tmp[3 * W];
                storeu<W>(tmp, r0);
                storeu<W>(tmp + W, r1);
                storeu<W>(tmp + 2 * W, r2);
                std::memcpy(dst, tmp, sizeof(double) * 3 * size_t(lanes));
            }
            return;
        }
    }
#endif
    for (int l = 0; l < lanes; ++l) {
        double* d = dst + size_t(l) * o.stride;
        d[0] = x[l];
        d[1] = y[l];
        d[2] = z[l];
    }
}

struct Job {
    const PatchTable* table = nullptr;
    const PatchCoord* coords = nullptr;
    size_t count = 0; // of the whole call (a thread's range ends earlier)
    Out pos, du, dv, duu, duv, dvv, nrm;
    int order = 0; // 0, 1 or 2: the highest derivative some output needs
};

// Homogeneous results of one block: value and partial derivatives, channels x, y, z, w.
template <int W> struct Homog {
    Vec<W> h[4], hu[4], hv[4], huu[4], huv[4], hvv[4];
};

// ---- quintic triangles: power form and 2D Horner ----------------------------------------------

constexpr int tri(int j, int k) { return eval::triangleIndex(5, j, k); }

constexpr double multinomial5(int j, int k) {
    constexpr double f[6] = {1, 1, 2, 6, 24, 120};
    return 120.0 / (f[5 - j - k] * f[j] * f[k]);
}

// The power coefficients a (net order) of the patch whose 21 control points are
// points[index[0..20]] (homogeneous, net order).
QUINTESS_INLINE void trianglePowerForm(const glm::dvec4* points, const uint32_t* index, double (*a)[4]) {
    using V4 = Vec<4>;
    V4 c[6][6]; // c[j][k] = Du^j b_{0k}
#pragma GCC unroll 6
    for (int k = 0; k <= 5; ++k) {
        const int n = 5 - k;
        V4 t[6];
#pragma GCC unroll 6
        for (int j = 0; j <= n; ++j) t[j] = loadu<4>(&points[index[tri(j, k)]]);
        c[0][k] = t[0];
#pragma GCC unroll 5
        for (int m = 1; m <= n; ++m) {
#pragma GCC unroll 5
            for (int j = 0; j <= n - m; ++j) t[j] = t[j + 1] - t[j];
            c[m][k] = t[0];
        }
    }
#pragma GCC unroll 6
    for (int j = 0; j <= 5; ++j) {
        const int n = 5 - j;
        V4 t[6];
#pragma GCC unroll 6
        for (int k = 0; k <= n; ++k) t[k] = c[j][k];
        storeu<4>(a[tri(j, 0)], t[0] * multinomial5(j, 0));
#pragma GCC unroll 5
        for (int m = 1; m <= n; ++m) {
#pragma GCC unroll 5
            for (int k = 0; k <= n - m; ++k) t[k] = t[k + 1] - t[k];
            storeu<4>(a[tri(j, m)], t[0] * multinomial5(j, m));
        }
    }
}

// H = sum_k v^k R_k(u), R_k(u) = sum_j a_jk u^j. Horner in u for every row (with the row's
// derivatives by the derivative recurrence), then in v. C channels (3: polynomial, w = 1).
// Gregory triangles: the quintic with mean twists (its power form in a[0..20]) plus the blend
// terms of the three twist differences (a[21..23]; gregory_blend.h), lane by lane: the blend is
// a rational function with a corner case, and its cost is small next to the quintic's.
template <int W, int Order, int C>
QUINTESS_INLINE void addTwistBlends(const double (*delta)[4], const Vec<W>& u, const Vec<W>& v, Homog<W>& r) {
    for (int l = 0; l < W; ++l)
        for (int c = 0; c < 3; ++c) {
            const eval::TwistBlend g = eval::twistBlend(c, u[l], v[l]);
            for (int k = 0; k < C; ++k) {
                const double d = delta[c][k];
                r.h[k][l] += g.g * d;
                if constexpr (Order >= 1) r.hu[k][l] += g.gu * d, r.hv[k][l] += g.gv * d;
                if constexpr (Order >= 2) r.huu[k][l] += g.guu * d, r.huv[k][l] += g.guv * d, r.hvv[k][l] += g.gvv * d;
            }
        }
}

// The prepared data of a Gregory patch: the power form of its mean-twist quintic, then the three
// twist differences.
QUINTESS_INLINE void gregoryPrepared(const glm::dvec4* points, const uint32_t* index, double (*a)[4]) {
    glm::dvec4 patch[24], quintic[21], delta[3];
    for (int k = 0; k < 24; ++k) patch[k] = points[index[k]];
    eval::splitGregory(patch, quintic, delta);
    static constexpr uint32_t kIdentity[21] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
    trianglePowerForm(quintic, kIdentity, a);
    for (int c = 0; c < 3; ++c) std::memcpy(a[21 + c], &delta[c], sizeof a[21 + c]);
}

template <int W, int Order, int C>
QUINTESS_INLINE void triangleKernel(const double (*a)[4], const Vec<W>& u, const Vec<W>& v, Homog<W>& r) {
    using V = Vec<W>;
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
        V R0[6], R1[5], R2[4];
#pragma GCC unroll 6
        for (int k = 0; k <= 5; ++k) {
            const int n = 5 - k;
            V p = splat<W>(a[tri(n, k)][c]), d1 = zero<W>(), d2 = zero<W>();
#pragma GCC unroll 5
            for (int j = n - 1, s = 0; j >= 0; --j, ++s) {
                if constexpr (Order >= 2) {
                    if (s == 1) d2 = d1;
                    else if (s > 1) d2 = d2 * u + d1;
                }
                if constexpr (Order >= 1) {
                    if (s == 0) d1 = p;
                    else d1 = d1 * u + p;
                }
                p = p * u + a[tri(j, k)][c];
            }
            R0[k] = p;
            if constexpr (Order >= 1)
                if (n >= 1) R1[k] = d1;
            if constexpr (Order >= 2)
                if (n >= 2) R2[k] = 2.0 * d2;
        }
        V p = R0[5], d1 = zero<W>(), d2 = zero<W>();
#pragma GCC unroll 5
        for (int k = 4, s = 0; k >= 0; --k, ++s) {
            if constexpr (Order >= 2) {
                if (s == 1) d2 = d1;
                else if (s > 1) d2 = d2 * v + d1;
            }
            if constexpr (Order >= 1) {
                if (s == 0) d1 = p;
                else d1 = d1 * v + p;
            }
            p = p * v + R0[k];
        }
        r.h[c] = p;
        if constexpr (Order >= 1) {
            r.hv[c] = d1;
            V q = R1[4], e = zero<W>();
#pragma GCC unroll 4
            for (int k = 3, s = 0; k >= 0; --k, ++s) {
                if constexpr (Order >= 2) {
                    if (s == 0) e = q;
                    else e = e * v + q;
                }
                q = q * v + R1[k];
            }
            r.hu[c] = q;
            if constexpr (Order >= 2) r.huv[c] = e;
        }
        if constexpr (Order >= 2) {
            r.hvv[c] = 2.0 * d2;
            V t = R2[3];
#pragma GCC unroll 3
            for (int k = 2; k >= 0; --k) t = t * v + R2[k];
            r.huu[c] = t;
        }
    }
}

// ---- BB surfaces and curves: basis by Horner, contraction with broadcast points --------------

// BB_i(t), BB_i'(t), BB_i''(t) (bernstein.h's kBBMatrix, compile-time coefficients).
template <int W, int Order>
QUINTESS_INLINE void bbBasis(const Vec<W>& t, Vec<W> (&b0)[4], Vec<W> (&b1)[4], Vec<W> (&b2)[4]) {
    using V = Vec<W>;
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
        const double* m = eval::kBBMatrix[i];
        V p = splat<W>(m[5]), d1 = zero<W>(), d2 = zero<W>();
#pragma GCC unroll 5
        for (int e = 4, s = 0; e >= 0; --e, ++s) {
            if constexpr (Order >= 2) {
                if (s == 1) d2 = d1;
                else if (s > 1) d2 = d2 * t + d1;
            }
            if constexpr (Order >= 1) {
                if (s == 0) d1 = p;
                else d1 = d1 * t + p;
            }
            p = m[e] == 0.0 ? p * t : p * t + m[e];
        }
        b0[i] = p;
        if constexpr (Order >= 1) b1[i] = d1;
        if constexpr (Order >= 2) b2[i] = 2.0 * d2;
    }
}

// The control points of a block: one patch's, broadcast (a run), or one per lane (gathered).
struct Broadcast {
    const double (*p)[4];
    QUINTESS_INLINE double operator()(int k, int c) const { return p[k][c]; }
};
template <int W> struct Gathered {
    const double (*g)[4][W]; // [point][channel][lane]
    QUINTESS_INLINE Vec<W> operator()(int k, int c) const { return loadu<W>(g[k][c]); }
};

template <int W, class Points>
QUINTESS_INLINE Vec<W> dot4(const Vec<W> (&w)[4], const Points& p, int first, int step, int c) {
    return w[0] * p(first, c) + w[1] * p(first + step, c) + w[2] * p(first + 2 * step, c) +
           w[3] * p(first + 3 * step, c);
}
template <int W>
QUINTESS_INLINE Vec<W> dot4(const Vec<W> (&w)[4], const Vec<W> (&s)[4]) {
    return w[0] * s[0] + w[1] * s[1] + w[2] * s[2] + w[3] * s[3];
}

template <int W, int Order, int C, class Points>
QUINTESS_INLINE void bbSurfaceKernel(const Points& p, const Vec<W>& u, const Vec<W>& v, Homog<W>& r) {
    using V = Vec<W>;
    V bu[3][4], bv[3][4];
    bbBasis<W, Order>(u, bu[0], bu[1], bu[2]);
    bbBasis<W, Order>(v, bv[0], bv[1], bv[2]);
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
        V s[4], su[4], suu[4];
#pragma GCC unroll 4
        for (int row = 0; row < 4; ++row) {
            s[row] = dot4<W>(bu[0], p, 4 * row, 1, c);
            if constexpr (Order >= 1) su[row] = dot4<W>(bu[1], p, 4 * row, 1, c);
            if constexpr (Order >= 2) suu[row] = dot4<W>(bu[2], p, 4 * row, 1, c);
        }
        r.h[c] = dot4<W>(bv[0], s);
        if constexpr (Order >= 1) {
            r.hu[c] = dot4<W>(bv[0], su);
            r.hv[c] = dot4<W>(bv[1], s);
        }
        if constexpr (Order >= 2) {
            r.huu[c] = dot4<W>(bv[0], suu);
            r.huv[c] = dot4<W>(bv[1], su);
            r.hvv[c] = dot4<W>(bv[2], s);
        }
    }
}

template <int W, int Order, int C, class Points>
QUINTESS_INLINE void bbCurveKernel(const Points& p, const Vec<W>& u, Homog<W>& r) {
    Vec<W> b[3][4];
    bbBasis<W, Order>(u, b[0], b[1], b[2]);
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
        r.h[c] = dot4<W>(b[0], p, 0, 1, c);
        if constexpr (Order >= 1) {
            r.hu[c] = dot4<W>(b[1], p, 0, 1, c);
            r.hv[c] = zero<W>();
        }
        if constexpr (Order >= 2) {
            r.huu[c] = dot4<W>(b[2], p, 0, 1, c);
            r.huv[c] = r.hvv[c] = zero<W>();
        }
    }
}

// ---- quotient rule, normals, stores -----------------------------------------------------------

template <PatchType T, int W, int Order, bool Rational>
QUINTESS_INLINE void finish(const Job& job, const Homog<W>& r, size_t first, int lanes) {
    using V = Vec<W>;
    V P[3], Du[3], Dv[3];
    V iw = splat<W>(1.0);
    if constexpr (Rational) iw = 1.0 / r.h[3];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) P[c] = Rational ? r.h[c] * iw : r.h[c];
    store3<W>(job.pos, first, lanes, P[0], P[1], P[2]);
    if constexpr (Order >= 1) {
#pragma GCC unroll 3
        for (int c = 0; c < 3; ++c) {
            if constexpr (Rational) {
                Du[c] = (r.hu[c] - P[c] * r.hu[3]) * iw;
                Dv[c] = (r.hv[c] - P[c] * r.hv[3]) * iw;
            } else {
                Du[c] = r.hu[c];
                Dv[c] = r.hv[c];
            }
        }
        store3<W>(job.du, first, lanes, Du[0], Du[1], Du[2]);
        store3<W>(job.dv, first, lanes, Dv[0], Dv[1], Dv[2]);
        if (job.nrm.p) {
            if constexpr (T == PatchType::BBCurve) {
                const V z = zero<W>();
                store3<W>(job.nrm, first, lanes, z, z, z);
            } else {
                const V nx = Du[1] * Dv[2] - Du[2] * Dv[1];
                const V ny = Du[2] * Dv[0] - Du[0] * Dv[2];
                const V nz = Du[0] * Dv[1] - Du[1] * Dv[0];
                const V nn = nx * nx + ny * ny + nz * nz;
                const V scale = Du[0] * Du[0] + Du[1] * Du[1] + Du[2] * Du[2] + Dv[0] * Dv[0] +
                                Dv[1] * Dv[1] + Dv[2] * Dv[2];
                V inv = zero<W>();
                for (int l = 0; l < W; ++l) inv[l] = 1.0 / std::sqrt(std::max(nn[l], 1e-300));
                store3<W>(job.nrm, first, lanes, nx * inv, ny * inv, nz * inv);
                for (int l = 0; l < lanes; ++l) {
                    // Looser than the reference's 1e-28: where the reference sees an exact zero
                    // (a repeated control point) the power form leaves ~1e-14 of rounding, and
                    // its cross product is noise; the reference then decides.
                    if (nn[l] > 1e-20 * scale[l] * scale[l]) continue;
                    // Rare: collapsed corner or pole. The reference owns the fallback rule.
                    const size_t i = first + size_t(l);
                    const glm::dvec3 n = evaluatePatch(*job.table, job.coords[i], 1).normal;
                    double* d = job.nrm.p + i * job.nrm.stride;
                    d[0] = n.x;
                    d[1] = n.y;
                    d[2] = n.z;
                }
            }
        }
    }
    if constexpr (Order >= 2) {
        V Duu[3], Duv[3], Dvv[3];
#pragma GCC unroll 3
        for (int c = 0; c < 3; ++c) {
            if constexpr (Rational) {
                // Second derivatives of P = X / w (the reference's formulas).
                Duu[c] = (r.huu[c] - 2.0 * Du[c] * r.hu[3] - P[c] * r.huu[3]) * iw;
                Duv[c] = (r.huv[c] - Du[c] * r.hv[3] - Dv[c] * r.hu[3] - P[c] * r.huv[3]) * iw;
                Dvv[c] = (r.hvv[c] - 2.0 * Dv[c] * r.hv[3] - P[c] * r.hvv[3]) * iw;
            } else {
                Duu[c] = r.huu[c];
                Duv[c] = r.huv[c];
                Dvv[c] = r.hvv[c];
            }
        }
        store3<W>(job.duu, first, lanes, Duu[0], Duu[1], Duu[2]);
        store3<W>(job.duv, first, lanes, Duv[0], Duv[1], Duv[2]);
        store3<W>(job.dvv, first, lanes, Dvv[0], Dvv[1], Dvv[2]);
    }
}

// ---- runs and blocks --------------------------------------------------------------------------

// Loads W full coordinates at c: u and v, and how many leading ones have patch index `patch`
// (W when all do). The packed layout's patch fields are compared in registers, so the run
// boundaries cost no separate pass over the coordinates.
template <int W>
QUINTESS_INLINE int loadBlock(const PatchCoord* c, uint32_t patch, Vec<W>& u, Vec<W>& v) {
#if QUINTESS_SHUFFLE && defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    if constexpr (kPackedCoords && (W == 2 || W == 4 || W == 8)) {
        using U = typename BitsOf<W>::type;
        const char* p = reinterpret_cast<const char*>(c);
        const Vec<W> a = loadu<W>(p), b = loadu<W>(p + 8 * W), d = loadu<W>(p + 16 * W);
        Vec<W> ids;
        if constexpr (W == 8) {
            const Vec<W> tu = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
            const Vec<W> tv = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
            const Vec<W> ti = __builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0);
            u = __builtin_shufflevector(tu, d, 0, 1, 2, 3, 4, 8, 11, 14);
            v = __builtin_shufflevector(tv, d, 0, 1, 2, 3, 4, 9, 12, 15);
            ids = __builtin_shufflevector(ti, d, 0, 1, 2, 3, 4, 5, 10, 13);
        } else if constexpr (W == 4) {
            const Vec<W> tu = __builtin_shufflevector(a, b, 1, 4, 7, 0);
            const Vec<W> tv = __builtin_shufflevector(a, b, 2, 5, 0, 0);
            const Vec<W> ti = __builtin_shufflevector(a, b, 0, 3, 6, 0);
            u = __builtin_shufflevector(tu, d, 0, 1, 2, 6);
            v = __builtin_shufflevector(tv, d, 0, 1, 4, 7);
            ids = __builtin_shufflevector(ti, d, 0, 1, 2, 5);
        } else {
            u = __builtin_shufflevector(a, d, 1, 2);
            v = __builtin_shufflevector(b, d, 0, 3);
            ids = __builtin_shufflevector(a, b, 0, 3);
        }
        // The patch index is the low half of its 8 bytes; the high half is padding.
        const U diff = ((U)ids ^ uint64_t(patch)) & uint64_t(0xffffffffu);
        U any = diff;
        if constexpr (W == 8) {
            any |= __builtin_shufflevector(any, any, 4, 5, 6, 7, 0, 1, 2, 3);
            any |= __builtin_shufflevector(any, any, 2, 3, 0, 1, 2, 3, 0, 1);
            any |= __builtin_shufflevector(any, any, 1, 0, 1, 0, 1, 0, 1, 0);
        } else if constexpr (W == 4) {
            any |= __builtin_shufflevector(any, any, 2, 3, 0, 1);
            any |= __builtin_shufflevector(any, any, 1, 0, 1, 0);
        } else {
            any |= __builtin_shufflevector(any, any, 1, 0);
        }
        if (any[0] == 0) return W;
        int same = 0;
        while (same < W && diff[same] == 0) ++same;
        return same;
    }
#endif
    int same = 0;
    while (same < W && c[same].patch == patch) ++same;
    loadUV<W>(c, W, u, v);
    return same;
}

// The same pointer, but the compiler no longer knows what it points to: the kernels then read
// the prepared coefficients from memory as broadcast operands of their FMAs, instead of
// keeping them in (too few) registers as 4-wide vectors and shuffling lanes out every block.
template <class P> QUINTESS_INLINE P* opaque(P* p) {
#if defined(__GNUC__)
    asm("" : "+r"(p));
#endif
    return p;
}

// One block: coordinates [first, first + lanes) of one patch, prepared data `a` (triangle power
// form or BB points), u and v already loaded.
template <PatchType T, int W, int Order, bool Rational>
QUINTESS_INLINE void evalBlock(const Job& job, const double (*a)[4], size_t first, int lanes,
                         const Vec<W>& u, const Vec<W>& v) {
    constexpr int C = Rational ? 4 : 3;
    Homog<W> r;
    if constexpr (T == PatchType::QuinticTriangle) triangleKernel<W, Order, C>(a, u, v, r);
    else if constexpr (T == PatchType::GregoryTriangle) {
        triangleKernel<W, Order, C>(a, u, v, r);
        addTwistBlends<W, Order, C>(a + 21, u, v, r);
    } else if constexpr (T == PatchType::BBSurface) bbSurfaceKernel<W, Order, C>(Broadcast{a}, u, v, r);
    else bbCurveKernel<W, Order, C>(Broadcast{a}, u, r);
    finish<T, W, Order, Rational>(job, r, first, lanes);
}

// The run of `patch` that starts at `start` (coords[start].patch == patch), in a range that
// ends at `end`; returns where the run ends. Full blocks of W coordinates, then the last
// coordinates [i, j) of the run (fewer than W) in one block with full-width loads and stores
// whenever possible:
// - the run has W or more points: the block ends at j and overlaps points already done (they
//   are computed again from the same data and stored again with the same values);
// - otherwise, if the range has W points from i on: the block starts at i, and its lanes past j
//   write this patch's values into the outputs of the next points of the range. Those are
//   overwritten when their own runs are evaluated, later in this same thread's range, before
//   evaluatePatchesFast returns;
// - otherwise (the last points of the range) a partial block: scalar loads and stores, the
//   missing lanes repeat the first point.
// `Narrow`: a last block of at most W/2 coordinates uses W/2 lanes (cheaper where the CPU
// splits wide vectors). One kernel call site per width keeps the code (and compile time) small.
template <PatchType T, int W, int Order, bool Rational, bool Narrow>
QUINTESS_INLINE size_t evalRun(const Job& job, const double (*a)[4], uint32_t patch, size_t start,
                         size_t end) {
    const PatchCoord* coords = job.coords;
    size_t i = start, j = 0;
    for (;;) {
        Vec<W> u = zero<W>(), v = zero<W>();
        size_t first = i;
        int lanes = W;
        bool last = false;
        if (i + W <= end) {
            const int same = loadBlock<W>(coords + i, patch, u, v);
            if (same < W) {
                j = i + size_t(same);
                last = true;
            }
        } else {
            j = i;
            while (j < end && coords[j].patch == patch) ++j;
            last = true;
        }
        if (last) {
            if (j == i) return j;
            if constexpr (Narrow && W >= 4) {
                if (j - i <= size_t(W / 2)) {
                    evalRun<T, W / 2, Order, Rational, false>(job, a, patch, i, j);
                    return j;
                }
            }
            if (j - start >= size_t(W)) {
                first = j - W;
                loadUV<W>(coords + first, W, u, v);
            } else if (i + W > end) {
                lanes = int(j - i);
                loadUV<W>(coords + i, lanes, u, v);
            } // else: write ahead, u and v are loaded
        }
        evalBlock<T, W, Order, Rational>(job, opaque(a), first, lanes, u, v);
        if (last) return j;
        i += W;
    }
}

// BB patches, coordinates [first, first + lanes) whatever their patches: the control points are
// gathered per lane (the missing lanes of a partial block repeat the first coordinate). For
// short runs, where a broadcast block would leave most lanes idle.
template <PatchType T, int W, int Order>
QUINTESS_INLINE void evalGathered(const Job& job, size_t first, int lanes) {
    constexpr int N = int(pointsPerPatch(T));
    constexpr uint64_t kOne = 0x3ff0000000000000ull; // bits of 1.0
    const glm::dvec4* cp = job.table->controlPoints.data();
    const uint32_t* idx = job.table->controlIndices.data();
    alignas(64) double g[N][4][W];
#if defined(__GNUC__)
    // As after short runs in evalRange: the indices of the block after next, the points of the
    // next block (random order is bound by the latency of these fetches).
    if (first + 3 * size_t(W) <= job.count) {
        for (int l = 0; l < W; ++l) {
            __builtin_prefetch(idx + size_t(job.coords[first + 2 * W + size_t(l)].patch) * N);
            const uint32_t* ahead = idx + size_t(job.coords[first + W + size_t(l)].patch) * N;
            for (int k = 0; k < N; ++k) __builtin_prefetch(&cp[ahead[k]]);
        }
    }
#endif
    const uint32_t* pi[W];
    for (int l = 0; l < W; ++l) pi[l] = idx + size_t(job.coords[first + size_t(l < lanes ? l : 0)].patch) * N;
    uint64_t notOne = 0;
#if QUINTESS_SHUFFLE
    if constexpr (W == 4 || W == 8) {
        // Point k of the W lanes, (x, y, z, w) each, transposed in registers to x, y, z and w
        // vectors over the lanes (a 4x4 transpose per half for W = 8).
        using U = typename BitsOf<W>::type;
        U wbits = {};
        for (int k = 0; k < N; ++k) {
            Vec<W> a, b, c, d;
            if constexpr (W == 8) {
                Vec<W> q[4]; // lanes l and l + 4
                for (int l = 0; l < 4; ++l) {
                    const Vec<4> lo = loadu<4>(&cp[pi[l][k]]), hi = loadu<4>(&cp[pi[l + 4][k]]);
                    q[l] = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
                }
                a = q[0];
                b = q[1];
                c = q[2];
                d = q[3];
                const Vec<W> t0 = __builtin_shufflevector(a, b, 0, 8, 2, 10, 4, 12, 6, 14);
                const Vec<W> t1 = __builtin_shufflevector(a, b, 1, 9, 3, 11, 5, 13, 7, 15);
                const Vec<W> t2 = __builtin_shufflevector(c, d, 0, 8, 2, 10, 4, 12, 6, 14);
                const Vec<W> t3 = __builtin_shufflevector(c, d, 1, 9, 3, 11, 5, 13, 7, 15);
                a = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);  // x
                c = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15); // z
                b = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);  // y
                d = __builtin_shufflevector(t1, t3, 2, 3, 10, 11, 6, 7, 14, 15); // w
            } else {
                a = loadu<4>(&cp[pi[0][k]]);
                b = loadu<4>(&cp[pi[1][k]]);
                c = loadu<4>(&cp[pi[2][k]]);
                d = loadu<4>(&cp[pi[3][k]]);
                const Vec<W> t0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);
                const Vec<W> t1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);
                const Vec<W> t2 = __builtin_shufflevector(c, d, 0, 4, 2, 6);
                const Vec<W> t3 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
                a = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
                c = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
                b = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
                d = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
            }
            storeu<W>(g[k][0], a);
            storeu<W>(g[k][1], b);
            storeu<W>(g[k][2], c);
            storeu<W>(g[k][3], d);
            wbits |= (U)d ^ kOne;
        }
        for (int l = 0; l < W; ++l) notOne |= wbits[l];
    } else
#endif
    {
        for (int l = 0; l < W; ++l)
            for (int k = 0; k < N; ++k) {
                const glm::dvec4& q = cp[pi[l][k]];
                g[k][0][l] = q.x;
                g[k][1][l] = q.y;
                g[k][2][l] = q.z;
                g[k][3][l] = q.w;
                uint64_t w;
                std::memcpy(&w, &q.w, sizeof w);
                notOne |= w ^ kOne;
            }
    }
    Vec<W> u = zero<W>(), v = zero<W>();
    loadUV<W>(job.coords + first, lanes, u, v);
    Homog<W> r;
    const Gathered<W> pts{g};
    if (notOne) {
        if constexpr (T == PatchType::BBSurface) bbSurfaceKernel<W, Order, 4>(pts, u, v, r);
        else bbCurveKernel<W, Order, 4>(pts, u, r);
        finish<T, W, Order, true>(job, r, first, lanes);
    } else {
        if constexpr (T == PatchType::BBSurface) bbSurfaceKernel<W, Order, 3>(pts, u, v, r);
        else bbCurveKernel<W, Order, 3>(pts, u, r);
        finish<T, W, Order, false>(job, r, first, lanes);
    }
}

template <PatchType T, int W, int Order>
QUINTESS_INLINE void evalRange(const Job& job, size_t begin, size_t end) {
    constexpr int N = int(pointsPerPatch(T));
    static_assert(sizeof(glm::dvec4) == 4 * sizeof(double), "dvec4 is 4 packed doubles");
    const glm::dvec4* cp = job.table->controlPoints.data();
    const uint32_t* idx = job.table->controlIndices.data();
    constexpr uint64_t kOne = 0x3ff0000000000000ull; // bits of 1.0
    alignas(64) double prepared[T == PatchType::QuinticTriangle ? 21 : N][4];
    size_t i = begin;
    bool shortRuns = true;
    while (i < end) {
        const uint32_t patch = job.coords[i].patch;
        if constexpr (T == PatchType::BBSurface || T == PatchType::BBCurve) {
            // BB: a run shorter than W/2 ahead (the grid benchmark has 2 to 5 points per patch)
            // goes into a gathered block of the next W coordinates, whatever their patches.
            if (shortRuns) {
                int run = 1;
                while (run < W / 2 && i + size_t(run) < end && job.coords[i + size_t(run)].patch == patch) ++run;
                if (run < W / 2) {
                    const int lanes = end - i < size_t(W) ? int(end - i) : W;
                    evalGathered<T, W, Order>(job, i, lanes);
                    i += size_t(lanes);
                    continue;
                }
            }
        }
        const uint32_t* pi = idx + size_t(patch) * N;
#if defined(__GNUC__)
        // Random order (runs of one or a few points) is bound by the latency of fetching each
        // patch's indices and points. Prefetch them some runs ahead, in two stages: the indices
        // of the patch 16 coordinates ahead, the points of the one 8 ahead (its indices were
        // prefetched 8 coordinates ago). Only after a short run: long runs do not need it.
        if (shortRuns && i + 16 < job.count) {
            __builtin_prefetch(idx + size_t(job.coords[i + 16].patch) * N);
            const uint32_t* ahead = idx + size_t(job.coords[i + 8].patch) * N;
            for (int k = 0; k < N; ++k) __builtin_prefetch(&cp[ahead[k]]);
        }
#endif
        // Rational unless every w is exactly 1 (bit test: no floating-point compare chain).
        uint64_t notOne = 0;
        for (int k = 0; k < N; ++k) {
            uint64_t w;
            std::memcpy(&w, &cp[pi[k]].w, sizeof w);
            notOne |= w ^ kOne;
        }
        if constexpr (T == PatchType::QuinticTriangle) {
            trianglePowerForm(cp, pi, prepared);
        } else if constexpr (T == PatchType::GregoryTriangle) {
            gregoryPrepared(cp, pi, prepared);
        } else {
            // A local copy: the compiler may then keep the points in registers across the
            // output stores (they could alias the table otherwise).
            for (int k = 0; k < N; ++k) std::memcpy(prepared[k], &cp[pi[k]], sizeof prepared[k]);
        }
        const size_t j = notOne ? evalRun<T, W, Order, true, true>(job, prepared, patch, i, end)
                                : evalRun<T, W, Order, false, true>(job, prepared, patch, i, end);
        shortRuns = j - i < size_t(W);
        i = j;
    }
}

// The entry points: one function per instruction set, patch type and derivative order (see
// the file comment), each small enough to compile quickly.
using RangeFn = void (*)(const Job&, size_t, size_t);
struct RangeFns {
    RangeFn f[4][3]; // [type - 1][order]
};
#define QUINTESS_RANGE_FNS(ATTR, NAME, W)                                                                \
    ATTR void NAME##T0(const Job& j, size_t b, size_t e) { evalRange<PatchType::QuinticTriangle, W, 0>(j, b, e); } \
    ATTR void NAME##T1(const Job& j, size_t b, size_t e) { evalRange<PatchType::QuinticTriangle, W, 1>(j, b, e); } \
    ATTR void NAME##T2(const Job& j, size_t b, size_t e) { evalRange<PatchType::QuinticTriangle, W, 2>(j, b, e); } \
    ATTR void NAME##S0(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBSurface, W, 0>(j, b, e); }       \
    ATTR void NAME##S1(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBSurface, W, 1>(j, b, e); }       \
    ATTR void NAME##S2(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBSurface, W, 2>(j, b, e); }       \
    ATTR void NAME##C0(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBCurve, W, 0>(j, b, e); }         \
    ATTR void NAME##C1(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBCurve, W, 1>(j, b, e); }         \
    ATTR void NAME##C2(const Job& j, size_t b, size_t e) { evalRange<PatchType::BBCurve, W, 2>(j, b, e); }         \
    ATTR void NAME##G0(const Job& j, size_t b, size_t e) { evalRange<PatchType::GregoryTriangle, W, 0>(j, b, e); } \
    ATTR void NAME##G1(const Job& j, size_t b, size_t e) { evalRange<PatchType::GregoryTriangle, W, 1>(j, b, e); } \
    ATTR void NAME##G2(const Job& j, size_t b, size_t e) { evalRange<PatchType::GregoryTriangle, W, 2>(j, b, e); } \
    constexpr RangeFns NAME = {{{NAME##T0, NAME##T1, NAME##T2}, {NAME##S0, NAME##S1, NAME##S2}, {NAME##C0, NAME##C1, NAME##C2}, \
                                {NAME##G0, NAME##G1, NAME##G2}}};

QUINTESS_RANGE_FNS(, kBaseline, 2)
#if QUINTESS_X86_LEVELS
QUINTESS_RANGE_FNS(__attribute__((target("arch=x86-64-v3"))), kAvx2, 4)
QUINTESS_RANGE_FNS(__attribute__((target("arch=x86-64-v4"))), kAvx512, 8)
#endif
#undef QUINTESS_RANGE_FNS

SimdLevel bestSimdLevel() {
#if QUINTESS_X86_LEVELS
    if (__builtin_cpu_supports("x86-64-v4")) return SimdLevel::Avx512;
    if (__builtin_cpu_supports("x86-64-v3")) return SimdLevel::Avx2;
#endif
    return SimdLevel::Baseline;
}

RangeFn rangeFunction(SimdLevel level, PatchType type, int order) {
    const RangeFns* fns = &kBaseline;
#if QUINTESS_X86_LEVELS
    if (level == SimdLevel::Avx512) fns = &kAvx512;
    else if (level == SimdLevel::Avx2) fns = &kAvx2;
#else
    (void)level;
#endif
    return fns->f[uint32_t(type) - 1][order];
}

Out output(double* buffer, const BufferDescriptor& d) {
    Out o;
    if (buffer) {
        o.p = buffer + d.offset;
        o.stride = d.stride;
    }
    return o;
}

} // namespace

SimdLevel fastEvalSimdLevel(SimdLevel requested) {
    static const SimdLevel best = bestSimdLevel();
    if (requested == SimdLevel::Auto) return best;
    return uint32_t(requested) < uint32_t(best) ? requested : best;
}

void evaluatePatchesFast(const PatchTable& table, const PatchCoord* coords, size_t count,
                         const EvalOutputs& outputs, const FastEvalOptions& options) {
    if (count == 0) return;
    // Attributes are linear on triangles: the reference is as fast as their memory traffic.
    evaluatePatchAttributes(table, coords, count, outputs.attributes, outputs.attributeCount);
    Job job;
    job.table = &table;
    job.coords = coords;
    job.count = count;
    job.pos = output(outputs.position, outputs.positionDesc);
    job.du = output(outputs.du, outputs.duDesc);
    job.dv = output(outputs.dv, outputs.dvDesc);
    job.duu = output(outputs.duu, outputs.duuDesc);
    job.duv = output(outputs.duv, outputs.duvDesc);
    job.dvv = output(outputs.dvv, outputs.dvvDesc);
    job.nrm = output(outputs.normal, outputs.normalDesc);
    if (outputs.du || outputs.dv || outputs.normal) job.order = 1;
    if (outputs.duu || outputs.duv || outputs.dvv) job.order = 2;
    const RangeFn fn = rangeFunction(fastEvalSimdLevel(options.simd), table.type, job.order);

    unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(1u, threads);
    const size_t perThread = std::max<size_t>(options.minPointsPerThread, 1);
    threads = unsigned(std::min<size_t>(threads, (count + perThread - 1) / perThread));
    if (threads <= 1) {
        fn(job, 0, count);
        return;
    }
    // Chunks from a shared counter: about 32 per thread, at least 2048 coordinates each.
    const size_t chunk = std::max<size_t>(2048, count / (size_t(threads) * 32));
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (;;) {
            const size_t b = next.fetch_add(chunk, std::memory_order_relaxed);
            if (b >= count) return;
            fn(job, b, std::min(count, b + chunk));
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (unsigned t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(work);
        } catch (...) {
            break; // no more threads: the calling thread does the rest
        }
    }
    work();
    for (auto& th : pool) th.join();
}

} // namespace quintess
