// Displacement mapping (displacement.h), the usual construction (R. L. Cook, "Shade Trees",
// SIGGRAPH 1984, section 4.3, and J. F. Blinn, "Simulation of Wrinkled Surfaces", 1978, for the
// normal): P' = P + d N with d = (h(uv) - M) S; the normal of P' from P'_u = P_u + d_u N and
// P'_v = P_v + d_v N, the terms d N_u, d N_v dropped. d_u and d_v by the chain rule through
// the uv attribute and the bilinear height field.
#include <algorithm>
#include <cmath>

#include "quintess/displacement.h"

namespace quintess {
namespace {

// d(uv)/du and d(uv)/dv of the attribute at c: exact differences for the linear triangle
// interpolation, central (one-sided at the border) for BB patches.
void uvDerivatives(const PatchTable& t, uint32_t uv, const PatchCoord& c, double du[2], double dv[2]) {
    const bool triangle = isTrianglePatch(t.type);
    const double step = triangle ? 0.5 : 1e-5;
    auto diff = [&](bool alongU, double out[2]) {
        PatchCoord lo = c, hi = c;
        double& l = alongU ? lo.u : lo.v;
        double& r = alongU ? hi.u : hi.v;
        if (triangle) {
            l = 0.0; // linear: any two points on the line give the slope
            r = step;
            (alongU ? lo.v : lo.u) = 0.0;
            (alongU ? hi.v : hi.u) = 0.0;
        } else {
            l = std::max(0.0, l - step);
            r = std::min(1.0, r + step);
        }
        double a[2], b[2];
        evaluateAttribute(t, uv, lo, a);
        evaluateAttribute(t, uv, hi, b);
        const double span = alongU ? hi.u - lo.u : hi.v - lo.v;
        for (int k = 0; k < 2; ++k) out[k] = (b[k] - a[k]) / span;
    };
    diff(true, du);
    diff(false, dv);
}

} // namespace

double heightTexel(const Image& image, uint32_t x, uint32_t y) {
    const uint8_t* p = image.pixel(x, y);
    return (double(p[0]) + p[1] + p[2]) / (3.0 * 255.0);
}

HeightSample sampleHeight(const Image& image, double s, double t) {
    const int w = int(image.width), hgt = int(image.height);
    const double x = s * w - 0.5, y = (1.0 - t) * hgt - 0.5;
    const double fx = std::floor(x), fy = std::floor(y);
    const double ax = x - fx, ay = y - fy;
    auto texel = [&](int i, int j) {
        i = ((i % w) + w) % w;
        j = ((j % hgt) + hgt) % hgt;
        return heightTexel(image, uint32_t(i), uint32_t(j));
    };
    const int i = int(fx), j = int(fy);
    const double h00 = texel(i, j), h10 = texel(i + 1, j), h01 = texel(i, j + 1), h11 = texel(i + 1, j + 1);
    HeightSample r;
    r.h = (h00 * (1 - ax) + h10 * ax) * (1 - ay) + (h01 * (1 - ax) + h11 * ax) * ay;
    const double hx = (h10 - h00) * (1 - ay) + (h11 - h01) * ay, hy = (h01 - h00) * (1 - ax) + (h11 - h10) * ax;
    r.hs = hx * w;
    r.ht = -hy * hgt;
    return r;
}

Result<uint32_t> displacementAttribute(const PatchTable& table, const Displacement& d) {
    if (table.type == PatchType::BBCurve) return Error{"--displace: curves have no normal to displace along"};
    uint32_t uv = UINT32_MAX;
    for (uint32_t k = 0; k < table.attributes.size() && uv == UINT32_MAX; ++k)
        if (table.attributes[k].name == "uv" && table.attributes[k].components == 2) uv = k;
    if (uv == UINT32_MAX)
        return Error{"--displace needs the attribute 'uv' (texture coordinates), which the patch table does not have"};
    if (!d.height || d.height->width == 0 || d.height->height == 0 ||
        d.height->rgba.size() != size_t(d.height->width) * d.height->height * 4)
        return Error{"--displace: the height texture has no pixels"};
    if (!std::isfinite(d.scale) || !std::isfinite(d.mid))
        return Error{"--displace-scale and --displace-mid must be finite"};
    return uv;
}

double displacementBound(const Displacement& d) {
    if (!d.height) return 0.0;
    double worst = 0.0;
    for (uint32_t y = 0; y < d.height->height; ++y)
        for (uint32_t x = 0; x < d.height->width; ++x) worst = std::max(worst, std::abs(heightTexel(*d.height, x, y) - d.mid));
    return std::abs(d.scale) * worst;
}

DisplacedPoint displacePoint(const PatchTable& table, uint32_t uvAttribute, const PatchCoord& c, const PatchSample& s,
                             const Displacement& d) {
    double uv[2], du[2], dv[2];
    evaluateAttribute(table, uvAttribute, c, uv);
    uvDerivatives(table, uvAttribute, c, du, dv);
    const HeightSample h = sampleHeight(*d.height, uv[0], uv[1]);
    const double offset = (h.h - d.mid) * d.scale;
    const double dU = d.scale * (h.hs * du[0] + h.ht * du[1]), dV = d.scale * (h.hs * dv[0] + h.ht * dv[1]);
    const glm::dvec3 n = glm::cross(s.du + dU * s.normal, s.dv + dV * s.normal);
    return {s.position + offset * s.normal, glm::length(n) > 0.0 ? glm::normalize(n) : s.normal};
}

} // namespace quintess
