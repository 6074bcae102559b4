// The JSON input of `quintess bb` (issue contract, docs/FORMATS.md):
//   {"kind": "surface", "rows": R, "cols": C, "points": [[x,y,z], ...], "weights": [...],
//    "u": "natural"|"closed"|"given", "v": ...}
//   {"kind": "curve", "points": [...], "weights": [...], "end": ...}
//   both optionally with "uv": [[u, v], ...] and "color": [[r, g, b(, a)], ...], one per point.
// Strict: unknown keys are errors (a misspelt "weights" would otherwise silently mean all ones),
// numbers must be finite, counts positive integers. Shared by the CLI, the renderer, the viewer
// and the fuzzer, so every tool accepts and rejects the same documents.
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/file_io.h"
#include "quintess/bb_spline.h"

namespace quintess {
namespace {

using nlohmann::json;

Result<EndCondition> parseEnd(const json& j, const std::string& key) {
    if (!j.is_string()) return Error{"\"" + key + "\" must be \"natural\", \"closed\" or \"given\""};
    const std::string s = j.get<std::string>();
    if (s == "natural") return EndCondition::Natural;
    if (s == "closed") return EndCondition::Closed;
    if (s == "given") return EndCondition::Given;
    return Error{"\"" + key + "\" is \"" + s + "\"; expected \"natural\", \"closed\" or \"given\""};
}

Result<uint32_t> parseCount(const json& j, const std::string& key) {
    // Integral and positive; 1e9 bounds the grid long before memory does.
    if (!j.is_number_integer() || j.get<long long>() < 1 || j.get<long long>() > 1000000000)
        return Error{"\"" + key + "\" must be a positive integer"};
    return uint32_t(j.get<long long>());
}

Result<double> parseNumber(const json& j, const std::string& where) {
    if (!j.is_number()) return Error{where + " is not a number"};
    const double x = j.get<double>();
    if (!std::isfinite(x)) return Error{where + " is not finite"};
    return x;
}

// A per-point attribute array: one entry per point, each `minLength` to `maxLength` numbers;
// entries shorter than `components` are completed with 1 (a colour's alpha).
Result<BBPointAttribute> parseAttribute(const json& j, const std::string& key, size_t points, uint32_t components,
                                        size_t minLength) {
    const std::string shape = minLength == components ? std::to_string(components) + " numbers"
                                                      : std::to_string(minLength) + " or " + std::to_string(components) + " numbers";
    if (!j.is_array()) return Error{"\"" + key + "\" must be an array with one entry of " + shape + " per point"};
    if (j.size() != points)
        return Error{"\"" + key + "\" has " + std::to_string(j.size()) + " entries; expected " + std::to_string(points) +
                     " (one per point)"};
    BBPointAttribute a{key, components, {}};
    a.values.reserve(points * components);
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string where = key + "[" + std::to_string(i) + "]";
        if (!j[i].is_array() || j[i].size() < minLength || j[i].size() > components)
            return Error{where + " must be an array of " + shape};
        for (size_t k = 0; k < components; ++k) {
            if (k >= j[i].size()) {
                a.values.push_back(1.0);
                continue;
            }
            Result<double> x = parseNumber(j[i][k], where + "[" + std::to_string(k) + "]");
            if (!x) return x.error();
            a.values.push_back(*x);
        }
    }
    return a;
}

Result<BBSplineInput> parseDocument(std::string_view text, const std::string& path) {
    auto fail = [&](const std::string& why) { return Error{"'" + path + "': " + why}; };
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) { // parse_error, and out_of_range for number overflow
        // e.what() names the byte and the reason, e.g. "number overflow parsing '1e999'" (JSON
        // has no NaN or Infinity, so non-finite numbers end up here).
        return fail(std::string("malformed JSON: ") + e.what());
    }
    if (!doc.is_object()) return fail("expected a JSON object");
    if (!doc.contains("kind") || !doc["kind"].is_string())
        return fail("missing \"kind\" (\"surface\" or \"curve\")");
    BBSplineInput in;
    const std::string kind = doc["kind"].get<std::string>();
    if (kind != "surface" && kind != "curve") return fail("\"kind\" is \"" + kind + "\"; expected \"surface\" or \"curve\"");
    in.curve = kind == "curve";
    const std::set<std::string> allowed = in.curve ? std::set<std::string>{"kind", "points", "weights", "end", "uv", "color"}
                                                   : std::set<std::string>{"kind", "rows", "cols", "points", "weights", "u", "v", "uv", "color"};
    // Unknown keys are errors: a misspelt "weights" would otherwise silently mean all ones.
    for (const auto& item : doc.items())
        if (!allowed.count(item.key())) return fail("unknown key \"" + item.key() + "\" for a " + kind);
    for (const std::string& key : in.curve ? std::vector<std::string>{"points", "end"}
                                           : std::vector<std::string>{"rows", "cols", "points", "u", "v"})
        if (!doc.contains(key)) return fail("missing \"" + key + "\"");

    if (!in.curve) {
        Result<uint32_t> rows = parseCount(doc["rows"], "rows"), cols = parseCount(doc["cols"], "cols");
        if (!rows) return fail(rows.error().message);
        if (!cols) return fail(cols.error().message);
        in.rows = *rows;
        in.cols = *cols;
        Result<EndCondition> u = parseEnd(doc["u"], "u"), v = parseEnd(doc["v"], "v");
        if (!u) return fail(u.error().message);
        if (!v) return fail(v.error().message);
        in.endU = *u;
        in.endV = *v;
    } else {
        Result<EndCondition> e = parseEnd(doc["end"], "end");
        if (!e) return fail(e.error().message);
        in.endU = *e;
    }
    const json& pts = doc["points"];
    if (!pts.is_array()) return fail("\"points\" must be an array of [x, y, z]");
    in.points.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
        const std::string where = "points[" + std::to_string(i) + "]";
        if (!pts[i].is_array() || pts[i].size() != 3) return fail(where + " must be [x, y, z]");
        glm::dvec3 p;
        for (int k = 0; k < 3; ++k) {
            Result<double> x = parseNumber(pts[i][k], where + "[" + std::to_string(k) + "]");
            if (!x) return fail(x.error().message);
            p[k] = *x;
        }
        in.points.push_back(p);
    }
    if (doc.contains("weights")) {
        const json& ws = doc["weights"];
        if (!ws.is_array()) return fail("\"weights\" must be an array of numbers");
        for (size_t i = 0; i < ws.size(); ++i) {
            Result<double> x = parseNumber(ws[i], "weights[" + std::to_string(i) + "]");
            if (!x) return fail(x.error().message);
            in.weights.push_back(*x);
        }
    }
    if (in.curve) in.cols = uint32_t(std::min<size_t>(in.points.size(), UINT32_MAX));
    const size_t expected = in.curve ? in.points.size() : size_t(in.rows) * in.cols;
    for (const auto& [key, components, minLength] :
         {std::tuple<const char*, uint32_t, size_t>{"uv", 2, 2}, {"color", 4, 3}}) {
        if (!doc.contains(key)) continue;
        Result<BBPointAttribute> a = parseAttribute(doc[key], key, expected, components, minLength);
        if (!a) return fail(a.error().message);
        in.attributes.push_back(std::move(*a));
    }
    return in;
}

} // namespace

Result<BBSplineInput> parseBBSplineJson(std::string_view text, const std::string& name) {
    return parseDocument(text, name);
}

Result<BBSplineInput> readBBSplineJson(const std::string& path) {
    Result<std::string> text = io::readWholeFile(path, size_t(1) << 32);
    if (!text) return text.error();
    return parseDocument(*text, path);
}

Result<BBSpline> buildBBSpline(const BBSplineInput& in, const BBSplineOptions& options) {
    Result<BBSpline> s = in.curve ? buildBBSplineCurve(in.points, in.weights, in.endU, options)
                                  : buildBBSplineSurface(in.rows, in.cols, in.points, in.weights, in.endU,
                                                         in.endV, options);
    if (!s) return s;
    if (Status st = addBBSplineAttributes(*s, in.attributes); !st) return st.error();
    return s;
}

} // namespace quintess
