// Fast CPU evaluator: the same mathematics as evaluate.cpp (the reference), reorganised for
// throughput. Layout after OpenSubdiv's Osd::CpuEvaluator (per-coordinate basis weights, then a
// weighted sum of the patch's control points), with the data in structure-of-arrays blocks so
// that every inner loop runs over kLanes coordinates and the compiler vectorises it:
//
//   1. basis:    for each of the kLanes coordinates of a block, the weight of every control point
//                (weight[point][lane]); multinomial coefficients from compile-time tables.
//   2. gather:   a block is either a run of one patch (its points are loaded once and broadcast:
//                the usual case, tessellating patch by patch) or kLanes mixed coordinates whose
//                points are gathered as point[k][xyzw][lane].
//   3. contract: h[out][xyzw][lane] = sum_k weight[k][lane] * point[k][xyzw], point loop outside
//                so each weight is loaded once for all channels; the w channel is skipped when
//                every point of the block has w = 1. Quintic triangles at first order contract
//                the degree-4 basis with the two hodograph nets 5 (b_{j+1,k} - b_jk), like the
//                reference; second order folds the derivatives into per-point weights instead.
//   4. quotient rule and normal per lane, strided stores.
//
// Deviations from the reference, and why:
// - Quintic triangle second derivatives are sum_k w_k b_k with folded weights instead of the
//   reference's differences of the net: one contraction per output. The results differ by
//   rounding only (~1e-15 relative to the net's size).
// - The reference always computes second derivatives when a normal is requested, only for the
//   fallback at degenerate points (cross(du, dv) ~ 0). Here such lanes are detected after the
//   vectorised pass and re-evaluated with the reference, so the common case stays first order.
//
// The block kernels are compiled for x86-64-v4 (AVX-512), x86-64-v3 (AVX2 + FMA) and the
// baseline, chosen at load time (GCC target_clones; other compilers get the plain build), because
// the library itself is built for the baseline ISA so that it runs everywhere.
#include <algorithm>
#include <array>
#include <cmath>
#include <thread>
#include <vector>

#include "bernstein.h"
#include "quintess/evaluate.h"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define QUINTESS_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define QUINTESS_CLONES
#endif
#if defined(__GNUC__)
#define QUINTESS_INLINE inline __attribute__((always_inline))
#else
#define QUINTESS_INLINE inline
#endif

namespace quintess {
namespace {

constexpr int kLanes = 8;       // coordinates per block: one AVX-512 register of doubles
constexpr int kMaxPoints = 21;  // quintic triangle
constexpr int kMaxOutputs = 6;  // h, hu, hv, huu, huv, hvv

// Which outputs a call needs; derived once from EvalOutputs like the reference does.
struct Job {
    const PatchTable* table = nullptr;
    const PatchCoord* coords = nullptr;
    EvalOutputs out;
    int order = 0;       // 0, 1 or 2
    bool normal = false;
};

struct alignas(64) Block {
    double u[kLanes], v[kLanes];
    double weight[kMaxOutputs][kMaxPoints][kLanes];
    double point[kMaxPoints][4][kLanes];   // gathered (non-uniform block)
    double shared[kMaxPoints][4];          // uniform block: one patch for all lanes
    // Triangles, first order: the hodograph nets 5 (b_{j+1,k} - b_jk) and 5 (b_{j,k+1} - b_jk)
    // (15 points each), contracted with the degree-4 basis like the reference does.
    double diffShared[2][15][4];
    double diffPoint[2][15][4][kLanes];
    double h[kMaxOutputs][4][kLanes];
};

// ---- 1. basis weights -------------------------------------------------------------------------

constexpr int tri(int n, int j, int k) { return detail::triangleIndex(n, j, k); }

// Triangle Bernstein polynomials of degree n at the block's coordinates: out[idx(n,j,k)][lane].
// The multinomial coefficients come from a compile-time table (no divisions at run time).
struct TriTerm {
    int i, j, k;
    double c;
};
template <int N>
constexpr std::array<TriTerm, (N + 1) * (N + 2) / 2> triTerms() {
    constexpr double kFactorial[6] = {1, 1, 2, 6, 24, 120};
    std::array<TriTerm, (N + 1) * (N + 2) / 2> t{};
    int e = 0;
    for (int k = 0; k <= N; ++k)
        for (int j = 0; j + k <= N; ++j, ++e) {
            const int i = N - j - k;
            t[size_t(e)] = {i, j, k, kFactorial[N] / (kFactorial[i] * kFactorial[j] * kFactorial[k])};
        }
    return t;
}

template <int N>
QUINTESS_INLINE void triangleBasis(const Block& b, double (*out)[kLanes]) {
    static constexpr auto kTerms = triTerms<N>();
    double pw[N + 1][kLanes], pu[N + 1][kLanes], pv[N + 1][kLanes];
    for (int l = 0; l < kLanes; ++l) {
        pw[0][l] = pu[0][l] = pv[0][l] = 1.0;
    }
    for (int e = 1; e <= N; ++e)
        for (int l = 0; l < kLanes; ++l) {
            const double w = 1.0 - b.u[l] - b.v[l];
            pw[e][l] = pw[e - 1][l] * w;
            pu[e][l] = pu[e - 1][l] * b.u[l];
            pv[e][l] = pv[e - 1][l] * b.v[l];
        }
#pragma GCC unroll 21
    for (int e = 0; e < int(kTerms.size()); ++e) {
        const TriTerm t = kTerms[size_t(e)];
        for (int l = 0; l < kLanes; ++l) out[e][l] = t.c * pw[t.i][l] * pu[t.j][l] * pv[t.k][l];
    }
}

// Derivative weights by scattering each lower-degree basis function onto the control points
// whose differences it multiplies (no index conditionals in the lane loops):
//   hu = 5 sum_{j+k<=4} B4_jk (b_{j+1,k} - b_jk),   hv likewise with b_{j,k+1};
//   huu = 20 sum_{j+k<=3} B3_jk (b_{j+2,k} - 2 b_{j+1,k} + b_jk), huv, hvv likewise.
QUINTESS_INLINE void triangleWeights(Block& b, int order) {
    triangleBasis<5>(b, b.weight[0]);
    if (order == 1) {
        // First order only: the degree-4 basis, applied to the hodograph nets (contractHodograph).
        triangleBasis<4>(b, b.weight[1]);
        return;
    }
    if (order >= 2) {
        double b4[15][kLanes];
        triangleBasis<4>(b, b4);
        for (int s = 1; s <= 2; ++s)
            for (int p = 0; p < 21; ++p)
                for (int l = 0; l < kLanes; ++l) b.weight[s][p][l] = 0.0;
        for (int k = 0; k <= 4; ++k)
            for (int j = 0; j + k <= 4; ++j) {
                const double* B = b4[tri(4, j, k)];
                double* self_u = b.weight[1][tri(5, j, k)];
                double* next_u = b.weight[1][tri(5, j + 1, k)];
                double* self_v = b.weight[2][tri(5, j, k)];
                double* next_v = b.weight[2][tri(5, j, k + 1)];
                for (int l = 0; l < kLanes; ++l) {
                    const double w = 5.0 * B[l];
                    next_u[l] += w;
                    self_u[l] -= w;
                    next_v[l] += w;
                    self_v[l] -= w;
                }
            }
    }
    if (order >= 2) {
        double b3[10][kLanes];
        triangleBasis<3>(b, b3);
        for (int s = 3; s <= 5; ++s)
            for (int p = 0; p < 21; ++p)
                for (int l = 0; l < kLanes; ++l) b.weight[s][p][l] = 0.0;
        for (int k = 0; k <= 3; ++k)
            for (int j = 0; j + k <= 3; ++j) {
                const double* B = b3[tri(3, j, k)];
                double* uu0 = b.weight[3][tri(5, j, k)];
                double* uu1 = b.weight[3][tri(5, j + 1, k)];
                double* uu2 = b.weight[3][tri(5, j + 2, k)];
                double* uv00 = b.weight[4][tri(5, j, k)];
                double* uv10 = b.weight[4][tri(5, j + 1, k)];
                double* uv01 = b.weight[4][tri(5, j, k + 1)];
                double* uv11 = b.weight[4][tri(5, j + 1, k + 1)];
                double* vv0 = b.weight[5][tri(5, j, k)];
                double* vv1 = b.weight[5][tri(5, j, k + 1)];
                double* vv2 = b.weight[5][tri(5, j, k + 2)];
                for (int l = 0; l < kLanes; ++l) {
                    const double w = 20.0 * B[l];
                    uu0[l] += w;
                    uu1[l] -= 2.0 * w;
                    uu2[l] += w;
                    uv00[l] += w;
                    uv10[l] -= w;
                    uv01[l] -= w;
                    uv11[l] += w;
                    vv0[l] += w;
                    vv1[l] -= 2.0 * w;
                    vv2[l] += w;
                }
            }
    }
}

// Fang & Zhu's basis and its derivatives (bernstein.h's bbBasis, lane-parallel Horner).
QUINTESS_INLINE void bbBasisLanes(const double* t, double (*value)[kLanes], double (*d1)[kLanes],
                                  double (*d2)[kLanes]) {
    for (int i = 0; i < 4; ++i) {
        const double* m = detail::kBBMatrix[i];
        for (int l = 0; l < kLanes; ++l) {
            double p = m[5], d = 5.0 * m[5], dd = 20.0 * m[5];
            for (int k = 4; k >= 0; --k) p = p * t[l] + m[k];
            for (int k = 4; k >= 1; --k) d = d * t[l] + k * m[k];
            for (int k = 4; k >= 2; --k) dd = dd * t[l] + k * (k - 1) * m[k];
            value[i][l] = p;
            d1[i][l] = d;
            d2[i][l] = dd;
        }
    }
}

QUINTESS_INLINE void bbSurfaceWeights(Block& b, int order) {
    double bu[3][4][kLanes], bv[3][4][kLanes];
    bbBasisLanes(b.u, bu[0], bu[1], bu[2]);
    bbBasisLanes(b.v, bv[0], bv[1], bv[2]);
    // (weight set, derivative order in u, in v)
    constexpr int kSets[6][2] = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
    const int sets = order == 0 ? 1 : order == 1 ? 3 : 6;
    for (int s = 0; s < sets; ++s)
        for (int row = 0; row < 4; ++row)
            for (int col = 0; col < 4; ++col)
                for (int l = 0; l < kLanes; ++l)
                    b.weight[s][4 * row + col][l] = bu[kSets[s][0]][col][l] * bv[kSets[s][1]][row][l];
}

QUINTESS_INLINE void bbCurveWeights(Block& b, int order) {
    double value[4][kLanes], d1[4][kLanes], d2[4][kLanes];
    bbBasisLanes(b.u, value, d1, d2);
    for (int i = 0; i < 4; ++i)
        for (int l = 0; l < kLanes; ++l) {
            b.weight[0][i][l] = value[i][l];
            if (order >= 1) {
                b.weight[1][i][l] = d1[i][l];
                b.weight[2][i][l] = 0.0;
            }
            if (order >= 2) {
                b.weight[3][i][l] = d2[i][l];
                b.weight[4][i][l] = 0.0;
                b.weight[5][i][l] = 0.0;
            }
        }
}

// ---- 3. contraction ---------------------------------------------------------------------------

// h[c][lane] = sum_k w[k][lane] * p_k[c] with the point loop outside, so each weight is loaded
// once for all channels. `Rational`: also the w channel (otherwise every point has w = 1, as the
// table invariant says for quintic triangles — checked per block so rational input stays exact —
// and w is known: 1 for the value, 0 for derivatives).
template <int Np, bool Rational>
QUINTESS_INLINE void contractShared(const double (*w)[kLanes], const double (*p)[4], double (*h)[kLanes],
                                    double w0) {
    double a0[kLanes] = {}, a1[kLanes] = {}, a2[kLanes] = {}, a3[kLanes] = {};
#pragma GCC unroll 21
    for (int k = 0; k < Np; ++k) {
        const double p0 = p[k][0], p1 = p[k][1], p2 = p[k][2], p3 = p[k][3];
        for (int l = 0; l < kLanes; ++l) {
            const double x = w[k][l];
            a0[l] += x * p0;
            a1[l] += x * p1;
            a2[l] += x * p2;
            if constexpr (Rational) a3[l] += x * p3;
        }
    }
    for (int l = 0; l < kLanes; ++l) {
        h[0][l] = a0[l];
        h[1][l] = a1[l];
        h[2][l] = a2[l];
        h[3][l] = Rational ? a3[l] : w0;
    }
}

template <int Np, bool Rational>
QUINTESS_INLINE void contractGathered(const double (*w)[kLanes], const double (*p)[4][kLanes],
                                      double (*h)[kLanes], double w0) {
    double a0[kLanes] = {}, a1[kLanes] = {}, a2[kLanes] = {}, a3[kLanes] = {};
#pragma GCC unroll 21
    for (int k = 0; k < Np; ++k)
        for (int l = 0; l < kLanes; ++l) {
            const double x = w[k][l];
            a0[l] += x * p[k][0][l];
            a1[l] += x * p[k][1][l];
            a2[l] += x * p[k][2][l];
            if constexpr (Rational) a3[l] += x * p[k][3][l];
        }
    for (int l = 0; l < kLanes; ++l) {
        h[0][l] = a0[l];
        h[1][l] = a1[l];
        h[2][l] = a2[l];
        h[3][l] = Rational ? a3[l] : w0;
    }
}

template <int Np, bool Rational>
QUINTESS_INLINE void contractSet(Block& b, const double (*w)[kLanes], bool uniform, double (*h)[kLanes], double w0) {
    if (uniform) contractShared<Np, Rational>(w, b.shared, h, w0);
    else contractGathered<Np, Rational>(w, b.point, h, w0);
}

template <int N>
QUINTESS_INLINE void contract(Block& b, int sets, bool uniform, bool polynomial) {
    for (int s = 0; s < sets; ++s) {
        const double w0 = s == 0 ? 1.0 : 0.0;
        if (polynomial) contractSet<N, false>(b, b.weight[s], uniform, b.h[s], w0);
        else contractSet<N, true>(b, b.weight[s], uniform, b.h[s], w0);
    }
}

// Quintic triangles, first order: hu = sum_{15} B4 * 5 (b_{j+1,k} - b_jk) (and hv), the
// reference's formula, with the difference nets formed once per block (or per lane).
QUINTESS_INLINE void contractHodograph(Block& b, bool uniform, bool polynomial) {
    static constexpr auto kTerms = triTerms<4>();
    if (uniform) {
        for (int e = 0; e < 15; ++e) {
            const int j = kTerms[size_t(e)].j, k = kTerms[size_t(e)].k;
            const double* b0 = b.shared[tri(5, j, k)];
            const double* bu = b.shared[tri(5, j + 1, k)];
            const double* bv = b.shared[tri(5, j, k + 1)];
            for (int c = 0; c < 4; ++c) {
                b.diffShared[0][e][c] = 5.0 * (bu[c] - b0[c]);
                b.diffShared[1][e][c] = 5.0 * (bv[c] - b0[c]);
            }
        }
    } else {
#pragma GCC unroll 15
        for (int e = 0; e < 15; ++e) {
            const int j = kTerms[size_t(e)].j, k = kTerms[size_t(e)].k;
            for (int c = 0; c < 4; ++c)
                for (int l = 0; l < kLanes; ++l) {
                    const double b0 = b.point[tri(5, j, k)][c][l];
                    b.diffPoint[0][e][c][l] = 5.0 * (b.point[tri(5, j + 1, k)][c][l] - b0);
                    b.diffPoint[1][e][c][l] = 5.0 * (b.point[tri(5, j, k + 1)][c][l] - b0);
                }
        }
    }
    for (int d = 0; d < 2; ++d) {
        double (*h)[kLanes] = b.h[1 + d];
        if (uniform) {
            if (polynomial) contractShared<15, false>(b.weight[1], b.diffShared[d], h, 0.0);
            else contractShared<15, true>(b.weight[1], b.diffShared[d], h, 0.0);
        } else {
            if (polynomial) contractGathered<15, false>(b.weight[1], b.diffPoint[d], h, 0.0);
            else contractGathered<15, true>(b.weight[1], b.diffPoint[d], h, 0.0);
        }
    }
}

// ---- 4. quotient rule, normals, stores --------------------------------------------------------

QUINTESS_INLINE void store(double* buffer, const BufferDescriptor& d, size_t i, double x, double y,
                           double z) {
    if (!buffer) return;
    double* dst = buffer + d.offset + i * d.stride;
    dst[0] = x;
    dst[1] = y;
    dst[2] = z;
}

template <int N>
QUINTESS_INLINE void finish(const Job& job, Block& b, size_t first, int lanes) {
    const EvalOutputs& o = job.out;
    double pos[3][kLanes], du[3][kLanes], dv[3][kLanes], nrm[3][kLanes];
    double iw[kLanes];
    double nn[kLanes] = {}, scale2[kLanes] = {};
    for (int l = 0; l < kLanes; ++l) iw[l] = 1.0 / b.h[0][3][l];
    for (int c = 0; c < 3; ++c)
        for (int l = 0; l < kLanes; ++l) pos[c][l] = b.h[0][c][l] * iw[l];
    if (job.order >= 1) {
        for (int c = 0; c < 3; ++c)
            for (int l = 0; l < kLanes; ++l) {
                du[c][l] = (b.h[1][c][l] - pos[c][l] * b.h[1][3][l]) * iw[l];
                dv[c][l] = (b.h[2][c][l] - pos[c][l] * b.h[2][3][l]) * iw[l];
            }
        if (job.normal) {
            for (int l = 0; l < kLanes; ++l) {
                const double nx = du[1][l] * dv[2][l] - du[2][l] * dv[1][l];
                const double ny = du[2][l] * dv[0][l] - du[0][l] * dv[2][l];
                const double nz = du[0][l] * dv[1][l] - du[1][l] * dv[0][l];
                nn[l] = nx * nx + ny * ny + nz * nz;
                const double scale = du[0][l] * du[0][l] + du[1][l] * du[1][l] + du[2][l] * du[2][l] +
                                     dv[0][l] * dv[0][l] + dv[1][l] * dv[1][l] + dv[2][l] * dv[2][l];
                scale2[l] = scale * scale;
                const double inv = 1.0 / std::sqrt(std::max(nn[l], 1e-300));
                nrm[0][l] = nx * inv;
                nrm[1][l] = ny * inv;
                nrm[2][l] = nz * inv;
            }
        }
    }
    for (int l = 0; l < lanes; ++l) {
        const size_t i = first + size_t(l);
        store(o.position, o.positionDesc, i, pos[0][l], pos[1][l], pos[2][l]);
        if (job.order < 1) continue;
        store(o.du, o.duDesc, i, du[0][l], du[1][l], du[2][l]);
        store(o.dv, o.dvDesc, i, dv[0][l], dv[1][l], dv[2][l]);
        if (job.normal) {
            if (job.table->type == PatchType::BBCurve) {
                store(o.normal, o.normalDesc, i, 0.0, 0.0, 0.0);
            } else if (nn[l] <= 1e-28 * scale2[l]) {
                // Rare: collapsed corner or pole. The reference owns the fallback rule.
                glm::dvec4 pts[kMaxPoints];
                const PatchCoord& pc = job.coords[i];
                for (int k = 0; k < N; ++k) pts[k] = job.table->point(pc.patch, uint32_t(k));
                const PatchSample s = evaluateControlPoints(job.table->type, pts, pc.u, pc.v, 1);
                store(o.normal, o.normalDesc, i, s.normal.x, s.normal.y, s.normal.z);
            } else {
                store(o.normal, o.normalDesc, i, nrm[0][l], nrm[1][l], nrm[2][l]);
            }
        }
        if (job.order < 2) continue;
        // Second derivatives of P = X / w (the reference's formulas).
        double d2[3][3];
        for (int c = 0; c < 3; ++c) {
            const double w = iw[l];
            d2[0][c] = (b.h[3][c][l] - 2.0 * du[c][l] * b.h[1][3][l] - pos[c][l] * b.h[3][3][l]) * w;
            d2[1][c] = (b.h[4][c][l] - du[c][l] * b.h[2][3][l] - dv[c][l] * b.h[1][3][l] -
                        pos[c][l] * b.h[4][3][l]) * w;
            d2[2][c] = (b.h[5][c][l] - 2.0 * dv[c][l] * b.h[2][3][l] - pos[c][l] * b.h[5][3][l]) * w;
        }
        store(o.duu, o.duuDesc, i, d2[0][0], d2[0][1], d2[0][2]);
        store(o.duv, o.duvDesc, i, d2[1][0], d2[1][1], d2[1][2]);
        store(o.dvv, o.dvvDesc, i, d2[2][0], d2[2][1], d2[2][2]);
    }
}

// ---- the block loop ---------------------------------------------------------------------------

template <PatchType T>
QUINTESS_INLINE void evalRange(const Job& job, size_t begin, size_t end) {
    constexpr int N = int(pointsPerPatch(T));
    const int sets = job.order == 0 ? 1 : job.order == 1 ? 3 : 6;
    const glm::dvec4* cp = job.table->controlPoints.data();
    const uint32_t* idx = job.table->controlIndices.data();
    Block b;
    size_t first = begin;
    while (first < end) {
        // A block is either one patch (a run of up to kLanes equal patch indices: the points are
        // loaded once and broadcast) or, when the run is shorter than kMinRun, kLanes mixed
        // coordinates with gathered points. Runs of a tessellation rarely align with multiples
        // of kLanes, so fixed blocks would straddle patch boundaries most of the time.
        constexpr int kMinRun = 4;
        const size_t left = end - first;
        const uint32_t p0 = job.coords[first].patch;
        int run = 1;
        while (run < kLanes && size_t(run) < left && job.coords[first + size_t(run)].patch == p0) ++run;
        const bool uniform = run == kLanes || size_t(run) == left || run >= kMinRun;
        const int lanes = uniform ? run : int(std::min<size_t>(kLanes, left));
        // Pad a short block with copies of its first coordinate (computed, never stored).
        for (int l = 0; l < kLanes; ++l) {
            const PatchCoord& pc = job.coords[first + size_t(l < lanes ? l : 0)];
            b.u[l] = pc.u;
            b.v[l] = pc.v;
        }
        bool polynomial = true;
        if (uniform) {
            const uint32_t* pi = idx + size_t(p0) * N;
            for (int k = 0; k < N; ++k) {
                const glm::dvec4& q = cp[pi[k]];
                b.shared[k][0] = q.x;
                b.shared[k][1] = q.y;
                b.shared[k][2] = q.z;
                b.shared[k][3] = q.w;
                polynomial = polynomial && q.w == 1.0;
            }
        } else {
            for (int l = 0; l < kLanes; ++l) {
                const uint32_t* pi = idx + size_t(job.coords[first + size_t(l < lanes ? l : 0)].patch) * N;
                for (int k = 0; k < N; ++k) {
                    const glm::dvec4& q = cp[pi[k]];
                    b.point[k][0][l] = q.x;
                    b.point[k][1][l] = q.y;
                    b.point[k][2][l] = q.z;
                    b.point[k][3][l] = q.w;
                    polynomial = polynomial && q.w == 1.0;
                }
            }
        }
        if constexpr (T == PatchType::QuinticTriangle) triangleWeights(b, job.order);
        else if constexpr (T == PatchType::BBSurface) bbSurfaceWeights(b, job.order);
        else bbCurveWeights(b, job.order);
        if constexpr (T == PatchType::QuinticTriangle) {
            if (job.order == 1) {
                contract<N>(b, 1, uniform, polynomial);
                contractHodograph(b, uniform, polynomial);
            } else {
                contract<N>(b, sets, uniform, polynomial);
            }
        } else {
            contract<N>(b, sets, uniform, polynomial);
        }
        finish<N>(job, b, first, lanes);
        first += size_t(lanes);
    }
}

// One entry point per patch type, each compiled for several ISAs (see the file comment).
QUINTESS_CLONES void evalRangeTriangle(const Job& job, size_t begin, size_t end) {
    evalRange<PatchType::QuinticTriangle>(job, begin, end);
}
QUINTESS_CLONES void evalRangeBBSurface(const Job& job, size_t begin, size_t end) {
    evalRange<PatchType::BBSurface>(job, begin, end);
}
QUINTESS_CLONES void evalRangeBBCurve(const Job& job, size_t begin, size_t end) {
    evalRange<PatchType::BBCurve>(job, begin, end);
}

void evalRangeAny(const Job& job, size_t begin, size_t end) {
    switch (job.table->type) {
    case PatchType::QuinticTriangle: evalRangeTriangle(job, begin, end); break;
    case PatchType::BBSurface: evalRangeBBSurface(job, begin, end); break;
    case PatchType::BBCurve: evalRangeBBCurve(job, begin, end); break;
    }
}

} // namespace

void evaluatePatchesFast(const PatchTable& table, const PatchCoord* coords, size_t count,
                         const EvalOutputs& outputs, const FastEvalOptions& options) {
    if (count == 0) return;
    Job job;
    job.table = &table;
    job.coords = coords;
    job.out = outputs;
    if (outputs.du || outputs.dv || outputs.normal) job.order = 1;
    if (outputs.duu || outputs.duv || outputs.dvv) job.order = 2;
    job.normal = outputs.normal != nullptr;

    unsigned threads = options.threads ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(1u, threads);
    const size_t perThread = std::max<size_t>(options.minPointsPerThread, kLanes);
    threads = unsigned(std::min<size_t>(threads, (count + perThread - 1) / perThread));
    if (threads <= 1) {
        evalRangeAny(job, 0, count);
        return;
    }
    // Contiguous ranges, rounded to whole blocks so that uniform runs are not split.
    const size_t blocks = (count + kLanes - 1) / kLanes;
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    auto range = [&](unsigned t) {
        const size_t b0 = blocks * t / threads, b1 = blocks * (t + 1) / threads;
        return std::pair<size_t, size_t>(std::min(count, b0 * kLanes), std::min(count, b1 * kLanes));
    };
    for (unsigned t = 1; t < threads; ++t) {
        const auto [begin, end] = range(t);
        pool.emplace_back([&job, begin = begin, end = end] { evalRangeAny(job, begin, end); });
    }
    const auto [begin, end] = range(0);
    evalRangeAny(job, begin, end);
    for (auto& th : pool) th.join();
}

} // namespace quintess
