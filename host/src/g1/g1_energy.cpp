// Thin-plate energy of a quintic triangle patch, exactly, as a 21 x 21 matrix.
//
// E(x) = integral over the planar triangle T (the mesh triangle laid flat) of
// |x_ss|^2 + 2|x_st|^2 + |x_tt|^2 in orthonormal coordinates (s, t) of its plane: the standard
// fairness functional of G1 constructions (e.g. Greiner, "Variational design and fairing of
// spline surfaces", 1994), here applied to the change of the patch from its default (g1_solve.cpp).
// With J the Jacobian of the affine map (u,v) -> (s,t) and H the (u,v) Hessian,
// |Hessian_st|^2 = tr(H M H M) with M = (J^T J)^-1, J^T J = the Gram matrix of the triangle's edge
// vectors p1 - p0, p2 - p0. The second derivatives are cubic: x_uu = 20 sum_a B3_a (D1 - D0)^2 b,
// x_uv = 20 sum_a B3_a (D1 - D0)(D2 - D0) b, x_vv = 20 sum_a B3_a (D2 - D0)^2 b (Di: shift in
// barycentric index i), and integral_T B3_a B3_b = area * C3(a) C3(b) / (C6(a+b) * 28).
//
// fairingTriangle: the solve measures a patch's thin-plate energy over its triangle, but never
// over one thinner than kMinFairingHeight (height over the longest edge; g1_internal.h): over a
// needle or cap the energy grows like (L / h)^3, and such a patch stayed rigid while its
// neighbours bulged (docs/CONCEPTS.md, "Needles and caps"). Only the measure of fairness
// changes; the G1 equations and the interpolation are those of the real triangle.
#include <cmath>

#include "g1_internal.h"

namespace quintess::g1 {

namespace {

constexpr double kFactorial[7] = {1, 1, 2, 6, 24, 120, 720};

double multinomial(int n, const int* a) {
    return kFactorial[n] / (kFactorial[a[0]] * kFactorial[a[1]] * kFactorial[a[2]]);
}

// K[p][q][m*21+n] = integral over the unit-area triangle of D_p(m) D_q(n), p, q in {uu, uv, vv}
struct BaseMatrices {
    double K[3][3][441];
};

const BaseMatrices& baseMatrices() {
    static const BaseMatrices base = [] {
        BaseMatrices b{};
        // cubic indices
        int cub[10][3];
        int nc = 0;
        for (int k = 0; k <= 3; ++k)
            for (int j = 0; j + k <= 3; ++j) cub[nc][0] = 3 - j - k, cub[nc][1] = j, cub[nc][2] = k, ++nc;
        // D[p][a][m]: coefficient of quintic point m in the second derivative p at cubic term a
        static double D[3][10][21];
        for (auto& x : D)
            for (auto& y : x)
                for (auto& z : y) z = 0.0;
        auto add = [&](int p, int a, int d0, int d1, int d2, double w) {
            const int n1 = cub[a][1] + d1, n2 = cub[a][2] + d2;
            (void)d0;
            D[p][a][quinticIndex(uint32_t(n1), uint32_t(n2))] += 20.0 * w;
        };
        for (int a = 0; a < 10; ++a) {
            // (D1 - D0)^2 = D1D1 - 2 D1D0 + D0D0
            add(0, a, 0, 2, 0, 1.0), add(0, a, 1, 1, 0, -2.0), add(0, a, 2, 0, 0, 1.0);
            // (D1 - D0)(D2 - D0) = D1D2 - D1D0 - D2D0 + D0D0
            add(1, a, 0, 1, 1, 1.0), add(1, a, 1, 1, 0, -1.0), add(1, a, 1, 0, 1, -1.0),
                add(1, a, 2, 0, 0, 1.0);
            // (D2 - D0)^2
            add(2, a, 0, 0, 2, 1.0), add(2, a, 1, 0, 1, -2.0), add(2, a, 2, 0, 0, 1.0);
        }
        double gram[10][10];
        for (int a = 0; a < 10; ++a)
            for (int c = 0; c < 10; ++c) {
                const int s[3] = {cub[a][0] + cub[c][0], cub[a][1] + cub[c][1], cub[a][2] + cub[c][2]};
                gram[a][c] = multinomial(3, cub[a]) * multinomial(3, cub[c]) / multinomial(6, s) / 28.0;
            }
        for (int p = 0; p < 3; ++p)
            for (int q = 0; q < 3; ++q)
                for (int m = 0; m < 21; ++m)
                    for (int n = 0; n < 21; ++n) {
                        double sum = 0.0;
                        for (int a = 0; a < 10; ++a) {
                            if (D[p][a][m] == 0.0) continue;
                            for (int c = 0; c < 10; ++c) sum += gram[a][c] * D[p][a][m] * D[q][c][n];
                        }
                        b.K[p][q][m * 21 + n] = sum;
                    }
        return b;
    }();
    return base;
}

// tr(H M H M) for H = [[h0, h1], [h1, h2]]
double hessianNorm(const double h[3], const double M[2][2]) {
    const double H[2][2] = {{h[0], h[1]}, {h[1], h[2]}};
    double HM[2][2];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) HM[i][j] = H[i][0] * M[0][j] + H[i][1] * M[1][j];
    return HM[0][0] * HM[0][0] + 2.0 * HM[0][1] * HM[1][0] + HM[1][1] * HM[1][1];
}

} // namespace

std::array<double, 441> thinPlateMatrix(const glm::dvec3& p0, const glm::dvec3& p1,
                                        const glm::dvec3& p2) {
    const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
    const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
    const double det = g11 * g22 - g12 * g12;
    const double M[2][2] = {{g22 / det, -g12 / det}, {-g12 / det, g11 / det}};
    const double area = 0.5 * glm::length(glm::cross(e1, e2));
    double W[3][3];
    for (int p = 0; p < 3; ++p) {
        double hp[3] = {0, 0, 0};
        hp[p] = 1.0;
        W[p][p] = hessianNorm(hp, M);
    }
    for (int p = 0; p < 3; ++p)
        for (int q = p + 1; q < 3; ++q) {
            double hpq[3] = {0, 0, 0};
            hpq[p] = hpq[q] = 1.0;
            W[p][q] = W[q][p] = 0.5 * (hessianNorm(hpq, M) - W[p][p] - W[q][q]);
        }
    const BaseMatrices& base = baseMatrices();
    std::array<double, 441> K{};
    for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) {
            const double w = area * W[p][q];
            for (int i = 0; i < 441; ++i) K[i] += w * base.K[p][q][i];
        }
    return K;
}

std::array<glm::dvec3, 3> fairingTriangle(const glm::dvec3& p0, const glm::dvec3& p1,
                                          const glm::dvec3& p2) {
    std::array<glm::dvec3, 3> q = {p0, p1, p2};
    int longest = 0;
    double longest2 = 0.0;
    for (int e = 0; e < 3; ++e) {
        const glm::dvec3 d = q[(e + 1) % 3] - q[e];
        if (glm::dot(d, d) > longest2) longest2 = glm::dot(d, d), longest = e;
    }
    if (!(longest2 > 0.0)) return q;
    const glm::dvec3 a = q[longest], along = q[(longest + 1) % 3] - a;
    glm::dvec3& apex = q[(longest + 2) % 3];
    // the apex's foot lies on the longest edge (both angles there are below 90 deg)
    const glm::dvec3 foot = a + along * (glm::dot(apex - a, along) / longest2);
    glm::dvec3 up = apex - foot;
    const double height = glm::length(up), wanted = kMinFairingHeight * std::sqrt(longest2);
    if (height >= wanted) return q;
    if (height > 0.0) {
        up /= height;
    } else {  // collinear corners (the mesh checks reject them): any direction across the edge
        const glm::dvec3 axis =
            std::abs(along.x) < std::abs(along.y) ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        up = glm::normalize(glm::cross(along, axis));
    }
    apex = foot + wanted * up;
    return q;
}

} // namespace quintess::g1
