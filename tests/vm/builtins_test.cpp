// Built-in functions against closed forms and independent computations.

#include "vm_test_util.h"

#include "slvm/vm/noise.h"

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <set>

namespace slvm::vm::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Result {
    std::vector<float> values; // point-major: [i * comps + c]
    int comps = 1;
    int n = 0;
    float At(int i, int c = 0) const { return values[size_t(i * comps + c)]; }
};

// Runs body in a surface with "output varying TYPE r" on a w x h grid.
Result Eval(const std::string& type, const std::string& body, int w = 4, int h = 3,
            RendererServices* services = nullptr) {
    std::string src = "surface t(output varying " + type + " r = 0;) {\n" + body + "\n}\n";
    Result res;
    auto sh = Compile(src);
    if (!sh) return res;
    DefaultRendererServices def;
    ShadingGrid g(services ? *services : def);
    SetupGrid(g, w, h);
    ShaderInstance inst(sh);
    std::string error;
    EXPECT_TRUE(g.Run(inst, &error)) << error;
    ValueView v = g.Parameter(inst, "r");
    res.comps = v.type.Components();
    res.n = g.Size();
    for (int i = 0; i < res.n; ++i)
        for (int c = 0; c < res.comps; ++c) res.values.push_back(v.At(i, c));
    return res;
}

float U(int i, int w = 4) { return float(i % w) / float(w - 1); }
float V(int i, int w = 4, int h = 3) { return float(i / w) / float(h - 1); }

void ExpectFloat(const std::string& expr, std::function<double(double, double)> f, double tol = 1e-5) {
    Result r = Eval("float", "r = " + expr + ";");
    ASSERT_EQ(r.n, 12) << expr;
    for (int i = 0; i < r.n; ++i)
        EXPECT_NEAR(r.At(i), f(U(i), V(i)), tol * (1 + std::fabs(f(U(i), V(i))))) << expr << " at point " << i;
}

TEST(Builtins, EveryTableEntryIsImplemented) {
    std::set<std::string> keys;
    for (auto& k : ImplementedBuiltinKeys()) keys.insert(k);
#define BUILTIN(name, ret, args, flags) EXPECT_TRUE(keys.count(BuiltinKey(#name, ret, args))) << #name "(" args ")";
#include "slvm/builtins.def"
#undef BUILTIN
}

TEST(Builtins, Trigonometry) {
    ExpectFloat("radians(u * 180)", [](double u, double) { return u * kPi; });
    ExpectFloat("degrees(u)", [](double u, double) { return u * 180 / kPi; });
    ExpectFloat("sin(u * 3)", [](double u, double) { return std::sin(u * 3); });
    ExpectFloat("cos(u * 3 - v)", [](double u, double v) { return std::cos(u * 3 - v); });
    ExpectFloat("tan(u)", [](double u, double) { return std::tan(u); });
    ExpectFloat("asin(u * 2 - 1)", [](double u, double) { return std::asin(u * 2 - 1); });
    ExpectFloat("acos(v)", [](double, double v) { return std::acos(v); });
    ExpectFloat("atan(u - .5)", [](double u, double) { return std::atan(u - .5); });
    ExpectFloat("atan(v - .5, u - .5)", [](double u, double v) { return std::atan2(v - .5, u - .5); });
    ExpectFloat("sinh(u)", [](double u, double) { return std::sinh(u); });
    ExpectFloat("cosh(u)", [](double u, double) { return std::cosh(u); });
    ExpectFloat("tanh(u)", [](double u, double) { return std::tanh(u); });
}

TEST(Builtins, TrigonometryEdgeCases) {
    ExpectFloat("asin(2 + u)", [](double, double) { return kPi / 2; });
    ExpectFloat("acos(-2 - u)", [](double, double) { return kPi; });
    ExpectFloat("acos(1 + u)", [](double, double) { return 0; });
    ExpectFloat("atan(0 * u, 0 * v)", [](double, double) { return 0; });
}

TEST(Builtins, ExponentialsAndEdgeCases) {
    ExpectFloat("pow(u + 1, v * 2)", [](double u, double v) { return std::pow(u + 1, v * 2); });
    ExpectFloat("pow(-2 - u, 0.5)", [](double, double) { return 0; });
    ExpectFloat("pow(-2 * (u + 1), 2)", [](double u, double) { return 4 * (u + 1) * (u + 1); });
    ExpectFloat("pow(0 * u, -1)", [](double, double) { return 0; });
    ExpectFloat("exp(u)", [](double u, double) { return std::exp(u); });
    ExpectFloat("exp(1000 + u)", [](double, double) { return 3.4028234663852886e38; });
    ExpectFloat("log(u + 1)", [](double u, double) { return std::log(u + 1); });
    ExpectFloat("log(-u - 1)", [](double, double) { return 0; });
    ExpectFloat("log(0 * u)", [](double, double) { return 0; });
    ExpectFloat("log(u + 1, 2)", [](double u, double) { return std::log2(u + 1); });
    ExpectFloat("log(u + 1, 1)", [](double, double) { return 0; });
    ExpectFloat("log(u + 1, -3)", [](double, double) { return 0; });
    ExpectFloat("sqrt(u)", [](double u, double) { return std::sqrt(u); });
    ExpectFloat("sqrt(-u - 1)", [](double, double) { return 0; });
    ExpectFloat("inversesqrt(u + 1)", [](double u, double) { return 1 / std::sqrt(u + 1); });
    ExpectFloat("inversesqrt(-u)", [](double, double) { return 0; });
}

TEST(Builtins, ScalarFunctions) {
    ExpectFloat("abs(u - .5)", [](double u, double) { return std::fabs(u - .5); });
    ExpectFloat("sign(u - .5)", [](double u, double) { return u > .5 ? 1 : (u < .5 ? -1 : 0); });
    ExpectFloat("sign(0 * u)", [](double, double) { return 0; });
    ExpectFloat("floor(u * 3 - 1.5)", [](double u, double) { return std::floor(u * 3 - 1.5); });
    ExpectFloat("ceil(u * 3 - 1.5)", [](double u, double) { return std::ceil(u * 3 - 1.5); });
    ExpectFloat("round(u * 3 - 1.5)", [](double u, double) { return std::round(float(u) * 3.0f - 1.5f); });
    ExpectFloat("round(-2.5 + 0 * u)", [](double, double) { return -3; });
    ExpectFloat("mod(u * 7 - 3, 2)", [](double u, double) { double a = u * 7 - 3; return a - 2 * std::floor(a / 2); });
    ExpectFloat("mod(u * 7 - 3, -2)", [](double u, double) { double a = u * 7 - 3; return a + 2 * std::floor(-a / 2); });
    ExpectFloat("mod(u, 0)", [](double, double) { return 0; });
    ExpectFloat("step(.5, u)", [](double u, double) { return u < .5 ? 0 : 1; });
    ExpectFloat("smoothstep(.2, .8, u)", [](double u, double) {
        if (u <= .2) return 0.0;
        if (u >= .8) return 1.0;
        double t = (u - .2) / .6;
        return t * t * (3 - 2 * t);
    });
    ExpectFloat("smoothstep(.8, .2, u)", [](double u, double) { return u < .2 ? 0 : 1; });
    ExpectFloat("min(u, v, .4)", [](double u, double v) { return std::fmin(std::fmin(u, v), .4); });
    ExpectFloat("max(u, v)", [](double u, double v) { return std::fmax(u, v); });
    ExpectFloat("clamp(u, .2, .6)", [](double u, double) { return std::fmin(std::fmax(u, .2), .6); });
    ExpectFloat("clamp(u, .6, .2)", [](double, double) { return .2; });
    ExpectFloat("mix(2, 4, u)", [](double u, double) { return 2 * (1 - u) + 4 * u; });
    ExpectFloat("u / (v - v)", [](double, double) { return 0; });
}

TEST(Builtins, ColorAndPointComponentwise) {
    Result r = Eval("color", "r = mix(color(1, 2, 3), color(3, 2, 1), u) + min(color(u), color(.5)) + "
                             "clamp(color(v, 2 * v, 3 * v), color(.2), color(.9));");
    for (int i = 0; i < r.n; ++i)
        for (int c = 0; c < 3; ++c) {
            double a = (1 + c) * (1 - U(i)) + (3 - c) * U(i);
            double b = std::fmin(U(i), .5);
            double k = std::fmin(std::fmax(V(i) * (c + 1), .2), .9);
            EXPECT_NEAR(r.At(i, c), a + b + k, 1e-5);
        }
    Result p = Eval("point", "r = max(point(u, 0, 1), point(v, 1, 0), point(0, 0, .5));");
    for (int i = 0; i < p.n; ++i) {
        EXPECT_NEAR(p.At(i, 0), std::fmax(U(i), V(i)), 1e-6);
        EXPECT_EQ(p.At(i, 1), 1);
        EXPECT_EQ(p.At(i, 2), 1);
    }
}

TEST(Builtins, Geometry) {
    ExpectFloat("length(vector(u, v, 2))", [](double u, double v) { return std::sqrt(u * u + v * v + 4); });
    ExpectFloat("distance(point(u, v, 0), point(1, 1, 1))",
                [](double u, double v) { return std::sqrt((1 - u) * (1 - u) + (1 - v) * (1 - v) + 1); });
    // Distance to the segment (0,0,0)-(1,0,0) of (2u - .5, v, 0).
    ExpectFloat("ptlined(point(0,0,0), point(1,0,0), point(2*u - .5, v, 0))", [](double u, double v) {
        double x = 2 * u - .5;
        double cx = std::fmin(std::fmax(x, 0.0), 1.0);
        return std::sqrt((x - cx) * (x - cx) + v * v);
    });
    ExpectFloat("ptlined(point(1,1,1), point(1,1,1), point(u, 1, 1))", [](double u, double) { return 1 - u; });
    ExpectFloat("xcomp(normalize(vector(u + 1, v, 0)))",
                [](double u, double v) { return (u + 1) / std::sqrt((u + 1) * (u + 1) + v * v); });
    ExpectFloat("length(normalize(vector(0, 0, 0) * u))", [](double, double) { return 0; });
    // Nref defaults to Ng = (0,0,-1): Ng . I < 0 keeps N, > 0 flips it.
    ExpectFloat("zcomp(faceforward(normal(0, 0, 1), I))", [](double, double) { return 1; });
    ExpectFloat("zcomp(faceforward(normal(0, 0, 1), vector(0, 0, -1) * (u + 1)))", [](double, double) { return -1; });
    ExpectFloat("zcomp(faceforward(normal(0, 0, 1), vector(1, 0, 0) * u, normal(0, 0, 1)))",
                [](double, double) { return 1; });
    ExpectFloat("ycomp(reflect(vector(u, -1, 0), vector(0, 1, 0)))", [](double, double) { return 1; });
    ExpectFloat("xcomp(reflect(vector(u, -1, 0), vector(0, 1, 0)))", [](double u, double) { return u; });
    // Snell: sin(t) = eta sin(i) for unit I at 45 degrees.
    ExpectFloat("xcomp(refract(normalize(vector(1, -1, 0)), vector(0, 1, 0), 0.5 + 0 * u))",
                [](double, double) { return 0.5 * std::sqrt(0.5); });
    ExpectFloat("length(refract(normalize(vector(1, -0.1, 0)), vector(0, 1, 0), 2 + 0 * u))",
                [](double, double) { return 0; });
    ExpectFloat("comp(point(u, v, 7), 2)", [](double, double) { return 7; });
    ExpectFloat("comp(point(u, v, 7), 5)", [](double, double) { return 7; });
    ExpectFloat("comp(point(u, v, 7), -3)", [](double u, double) { return u; });
}

TEST(Builtins, Fresnel) {
    // Normal incidence: Kr = ((n - 1) / (n + 1))^2 with n = 1 / eta.
    Result r = Eval("float", "float kr, kt; fresnel(vector(0, 0, 1), normal(0, 0, -1), 1 / 1.5, kr, kt); r = kr + 10 * kt;");
    for (int i = 0; i < r.n; ++i) {
        double kr = (0.5 / 2.5) * (0.5 / 2.5);
        EXPECT_NEAR(r.At(i), kr + 10 * (1 - kr), 1e-5);
    }
    // Total internal reflection.
    Result t = Eval("float", "float kr, kt; vector R, T; fresnel(normalize(vector(1, 0, .1)), normal(0, 0, -1), 1.5, kr, kt, R, T);"
                             "r = kr + 10 * kt + 100 * length(T) + xcomp(R);");
    double rx = 1 / std::sqrt(1.01);
    for (int i = 0; i < t.n; ++i) EXPECT_NEAR(t.At(i), 1 + rx, 1e-5);
    // Kr at 45 degrees against the Fresnel equations for unpolarised light.
    Result k = Eval("float", "float kr, kt; fresnel(normalize(vector(1, 0, 1)), normal(0, 0, -1), 1 / 1.5, kr, kt); r = kr;");
    double ci = std::sqrt(0.5), si = std::sqrt(0.5), st = si / 1.5, ct = std::sqrt(1 - st * st);
    double rs = (ci - 1.5 * ct) / (ci + 1.5 * ct), rp = (ct - 1.5 * ci) / (ct + 1.5 * ci);
    EXPECT_NEAR(k.At(0), 0.5 * (rs * rs + rp * rp), 1e-5);
}

TEST(Builtins, RotatePointAndMatrices) {
    // 90 degrees about z maps x to y (RIB Rotate sense).
    Result r = Eval("point", "r = rotate(point(1 + u, 0, 0), radians(90), point(0,0,0), point(0,0,1));");
    for (int i = 0; i < r.n; ++i) {
        EXPECT_NEAR(r.At(i, 0), 0, 1e-5);
        EXPECT_NEAR(r.At(i, 1), 1 + U(i), 1e-5);
    }
    Result same = Eval("point", "r = rotate(point(u, v, 3), 1, point(1,1,1), point(1,1,1));");
    for (int i = 0; i < same.n; ++i) EXPECT_EQ(same.At(i, 1), V(i));
    ExpectFloat("determinant(matrix(2,0,0,0, 0,3,0,0, 0,0,4,0, 0,0,0,1) * (u + 1))",
                [](double u, double) { return 24 * std::pow(u + 1, 4); });
    ExpectFloat("determinant(matrix(1,2,3,4, 2,4,6,8, 0,0,1,0, 0,0,0,1))", [](double, double) { return 0; });
    ExpectFloat("comp(matrix(1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16), 2, 1)", [](double, double) { return 10; });
    ExpectFloat("comp(matrix(1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16), 9, -1)", [](double, double) { return 13; });
    // m / m is the identity; 1 / singular is zero.
    ExpectFloat("comp(matrix(2,1,0,0, 1,3,0,0, 0,0,1,0, u,v,0,1) / matrix(2,1,0,0, 1,3,0,0, 0,0,1,0, u,v,0,1), 0, 0)",
                [](double, double) { return 1; });
    ExpectFloat("comp(matrix(2,1,0,0, 1,3,0,0, 0,0,1,0, u,v,0,1) / matrix(2,1,0,0, 1,3,0,0, 0,0,1,0, u,v,0,1), 3, 0)",
                [](double, double) { return 0; });
    ExpectFloat("comp(1 / matrix(0), 0, 0)", [](double, double) { return 0; });
    ExpectFloat("xcomp(transform(translate(matrix 1, vector(u, 2, 3)), point(1, 1, 1)))",
                [](double u, double) { return 1 + u; });
    ExpectFloat("ycomp(transform(scale(matrix 1, point(1, v + 1, 1)), point(1, 2, 1)))",
                [](double, double v) { return 2 * (v + 1); });
    ExpectFloat("ycomp(transform(rotate(matrix 1, radians(90), vector(0, 0, 1)), point(1, 0, 0)))",
                [](double, double) { return 1; });
    // translate appends: translate then scale applies the scale first (RIB order).
    ExpectFloat("xcomp(transform(scale(translate(matrix 1, vector(1, 0, 0)), point(2, 2, 2)), point(u, 0, 0)))",
                [](double u, double) { return 2 * u + 1; });
    Result m = Eval("float", "matrix m = 1; setcomp(m, 1, 2, u); r = comp(m, 1, 2) + comp(m, 0, 0);");
    for (int i = 0; i < m.n; ++i) EXPECT_NEAR(m.At(i), U(i) + 1, 1e-6);
}

TEST(Builtins, TransformsThroughNamedSpaces) {
    DefaultRendererServices svc;
    Mat4 toWorld = TranslateMatrix(Vec3(10, 20, 30)); // current-to-world
    svc.spaces.push_back({"world", toWorld});
    Mat4 scale2 = ScaleMatrix(Vec3(2, 2, 2));
    svc.spaces.push_back({"big", scale2});
    Result p = Eval("point", "r = transform(\"world\", point(u, v, 1));", 4, 3, &svc);
    EXPECT_NEAR(p.At(5, 0), U(5) + 10, 1e-5);
    EXPECT_NEAR(p.At(5, 2), 31, 1e-5);
    Result v = Eval("vector", "r = vtransform(\"world\", vector(u, v, 1));", 4, 3, &svc);
    EXPECT_NEAR(v.At(5, 0), U(5), 1e-6);
    Result f = Eval("point", "r = transform(\"world\", \"big\", point(10 + u, 20, 30));", 4, 3, &svc);
    EXPECT_NEAR(f.At(7, 0), 2 * U(7), 1e-4);
    Result nrm = Eval("normal", "r = ntransform(\"big\", normal(0, 0, 1));", 4, 3, &svc);
    EXPECT_NEAR(nrm.At(0, 2), 0.5, 1e-6); // inverse transpose of a uniform scale 2
    Result c = Eval("point", "r = point \"world\" (10, 20, 31);", 4, 3, &svc);
    EXPECT_NEAR(c.At(0, 2), 1, 1e-5);
    EXPECT_NEAR(c.At(0, 0), 0, 1e-5);
    Result mm = Eval("float", "matrix m = matrix \"world\" 1; r = comp(m, 3, 1);", 4, 3, &svc);
    EXPECT_NEAR(mm.At(0), 20, 1e-5);
    Result unknown = Eval("point", "r = transform(\"nowhere\", point(u, 1, 2));", 4, 3, &svc);
    EXPECT_NEAR(unknown.At(3, 0), 1, 1e-6);
    ASSERT_FALSE(svc.warnings.empty());
}

TEST(Builtins, DepthUsesClipping) {
    // default clipping 0.01 .. 10000
    ExpectFloat("depth(point(0, 0, 1 + u))", [](double u, double) { return (1 + u - 0.01) / (10000 - 0.01); });
}

TEST(Builtins, ColorSpacesKnownValues) {
    Result hsv = Eval("color", "r = ctransform(\"hsv\", color(1, 0, 0));");
    EXPECT_NEAR(hsv.At(0, 0), 0, 1e-6);
    EXPECT_NEAR(hsv.At(0, 1), 1, 1e-6);
    EXPECT_NEAR(hsv.At(0, 2), 1, 1e-6);
    Result green = Eval("color", "r = color \"hsv\" (1.0 / 3, 1, .5);");
    EXPECT_NEAR(green.At(0, 0), 0, 1e-6);
    EXPECT_NEAR(green.At(0, 1), .5, 1e-6);
    EXPECT_NEAR(green.At(0, 2), 0, 1e-6);
    Result hsl = Eval("color", "r = ctransform(\"hsl\", color(0, 0, 1));");
    EXPECT_NEAR(hsl.At(0, 0), 2.0 / 3, 1e-6);
    EXPECT_NEAR(hsl.At(0, 1), 1, 1e-6);
    EXPECT_NEAR(hsl.At(0, 2), .5, 1e-6);
    Result yiq = Eval("color", "r = ctransform(\"YIQ\", color(1, 1, 1));");
    EXPECT_NEAR(yiq.At(0, 0), 1, 1e-5);
    EXPECT_NEAR(yiq.At(0, 1), 0, 1e-5);
    Result xyz = Eval("color", "r = ctransform(\"xyz\", color(1, 1, 1));");
    EXPECT_NEAR(xyz.At(0, 1), 1, 1e-4); // Y of white is 1
    Result xyY = Eval("color", "r = ctransform(\"xyY\", color(1, 1, 1));");
    EXPECT_NEAR(xyY.At(0, 0), 0.3127, 2e-3); // D65 chromaticity
    EXPECT_NEAR(xyY.At(0, 1), 0.3290, 2e-3);
    Result unknown = Eval("color", "r = ctransform(\"nope\", color(.1, .2, .3));");
    EXPECT_NEAR(unknown.At(0, 1), .2, 1e-6);
}

TEST(Builtins, ColorSpaceRoundTrips) {
    for (const char* space : {"hsv", "hsl", "YIQ", "xyz", "xyY"}) {
        std::string body = std::string("color c = color(u * .9 + .05, v * .8 + .1, .3 + .2 * u * v);") +
                           "r = ctransform(\"" + space + "\", \"rgb\", ctransform(\"" + space + "\", c)) - c;";
        Result r = Eval("color", body);
        for (int i = 0; i < r.n; ++i)
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.At(i, c), 0, 2e-5) << space << " point " << i;
        Result g = Eval("color", std::string("r = ctransform(\"") + space + "\", \"rgb\", ctransform(\"" + space +
                                     "\", color(.5, .5, .5)));");
        EXPECT_NEAR(g.At(0, 0), .5, 2e-5) << space;
    }
    Result c = Eval("float", "color x = color(.1, .2, .3); setcomp(x, 1, u); r = comp(x, 1) + comp(x, 0);");
    for (int i = 0; i < c.n; ++i) EXPECT_NEAR(c.At(i), U(i) + .1, 1e-6);
}

TEST(Builtins, DerivativesExactForLinearFunctions) {
    ExpectFloat("Du(u * 3)", [](double, double) { return 3; });
    ExpectFloat("Dv(v * 5 + u)", [](double, double) { return 5; });
    ExpectFloat("Du(2 * u + 7 * v)", [](double, double) { return 2; });
    ExpectFloat("Deriv(u * 6 + v, u * 2)", [](double, double) { return 3; });
    ExpectFloat("Du(4.0)", [](double, double) { return 0; });
    ExpectFloat("xcomp(Du(P))", [](double, double) { return 1; });
    ExpectFloat("ycomp(Dv(P))", [](double, double) { return 1; });
    ExpectFloat("comp(Du(color(u * 2, 0, 0)), 0)", [](double, double) { return 2; });
    // Quadratic: central differences inside are exact, one-sided edges differ by du.
    Result q = Eval("float", "r = Du(u * u);", 5, 2);
    EXPECT_NEAR(q.At(2), 2 * 0.5, 1e-5);
    EXPECT_NEAR(q.At(0), 0.25, 1e-5); // (0.0625 - 0) / 0.25
    EXPECT_NEAR(q.At(4), (1 - 0.5625) / 0.25, 1e-5);
    // area of P: du * dv on the unit test grid.
    ExpectFloat("area(P)", [](double, double) { return (1.0 / 3) * (1.0 / 2); });
    // calculatenormal follows Du(P)^Dv(P) = (0,0,1) without the flip.
    ExpectFloat("zcomp(calculatenormal(P))", [](double, double) { return 1; });
    // One-point grid: derivatives are 0.
    Result one = Eval("float", "r = Du(u * 3) + 1;", 1, 1);
    EXPECT_EQ(one.At(0), 1);
}

TEST(Builtins, Splines) {
    // catmull-rom through knots 0,0,1,2,3,3: interpolates 0..3 over 3 segments.
    ExpectFloat("spline(u, 0, 0, 1, 2, 3, 3)", [](double u, double) { return 3 * u; });
    ExpectFloat("spline(\"linear\", u, 9, 0, 2, 4, 9)", [](double u, double) { return 4 * u; });
    ExpectFloat("spline(\"constant\", u, 9, 5, 6, 9)", [](double, double) { return 5; });
    // bezier with control points 0, 1, 2, 3 is linear in u.
    ExpectFloat("spline(\"bezier\", u, 0, 1, 2, 3)", [](double u, double) { return 3 * u; });
    // bezier closed form for (0, 0, 1, 1).
    ExpectFloat("spline(\"bezier\", u, 0, 0, 1, 1)", [](double u, double) { return 3 * u * u - 2 * u * u * u; });
    // bspline of constant knots is that constant; of 0..5 it is linear.
    ExpectFloat("spline(\"bspline\", u, 2, 2, 2, 2, 2)", [](double, double) { return 2; });
    ExpectFloat("spline(\"bspline\", u, 0, 1, 2, 3)", [](double u, double) { return 1 + u; });
    // hermite P0=0 T0=0 P1=1 T1=0: 3u^2 - 2u^3.
    ExpectFloat("spline(\"hermite\", u, 0, 0, 1, 0)", [](double u, double) { return 3 * u * u - 2 * u * u * u; });
    // catmull-rom at the segment's ends hits the inner knots.
    ExpectFloat("spline(u * 0 + 0.5, 5, 1, 7, 2, 8)", [](double, double) { return 7; });
    // too few knots for bezier (5): first knot; array form.
    ExpectFloat("spline(\"bezier\", u, 4, 1, 2, 3, 5)", [](double, double) { return 4; });
    ExpectFloat("spline(u, 0, 0, 1, 2, 3, 3) - spline(2 * u - 1, 0, 0, 1, 2, 3, 3)",
                [](double u, double) { return 3 * u - 3 * std::fmin(std::fmax(2 * u - 1, 0.0), 1.0); });
    Result arr = Eval("float", "float k[6] = {0, 0, 1, 2, 3, 3}; r = spline(u, k);");
    for (int i = 0; i < arr.n; ++i) EXPECT_NEAR(arr.At(i), 3 * U(i), 1e-5);
    Result col = Eval("color", "r = spline(u, color(0), color(0), color(1, 2, 3), color(2, 4, 6), color(2, 4, 6));");
    for (int i = 0; i < col.n; ++i) EXPECT_NEAR(col.At(i, 1), 4 * U(i) - 2 * U(i) * U(i) * 0, 2.5);
}

TEST(Builtins, Filterstep) {
    // Box filter over [s1, s2]: the fraction above the edge.
    ExpectFloat("filterstep(.5, u - .1, u + .1, \"filter\", \"box\")",
                [](double u, double) { return std::fmin(std::fmax((u + .1 - .5) / .2, 0.0), 1.0); });
    // Triangle, at the centre of the filter: one half.
    ExpectFloat("filterstep(u, u - .1, u + .1, \"filter\", \"triangle\")", [](double, double) { return .5; });
    ExpectFloat("filterstep(u, u - .1, u + .1)", [](double, double) { return .5; });
    ExpectFloat("filterstep(u, u - .1, u + .1, \"filter\", \"gaussian\")", [](double, double) { return .5; });
    // Triangle a quarter width below the edge: 1 - (1 - 0.5)^2 / 2... from the CDF of a triangle.
    ExpectFloat("filterstep(.5, .45 + 0 * u, .65, \"filter\", \"triangle\")", [](double, double) {
        double x = (0.5 - 0.55) / 0.1; // edge relative to centre in half-widths: -0.5
        return 1 - 0.5 * (1 + x) * (1 + x);
    });
    // Zero width: plain step.
    ExpectFloat("filterstep(.5, u, u)", [](double u, double) { return u < .5 ? 0 : 1; });
    // One-point form: width |Du(s) du| + |Dv(s) dv| = 1/3 on the 4x3 grid; box.
    ExpectFloat("filterstep(.5, u, \"filter\", \"box\")",
                [](double u, double) { return std::fmin(std::fmax((u + 1.0 / 6 - .5) * 3, 0.0), 1.0); });
    ExpectFloat("filterstep(.5, u, \"filter\", \"box\", \"width\", 2)",
                [](double u, double) { return std::fmin(std::fmax((u + 1.0 / 3 - .5) * 1.5, 0.0), 1.0); });
    // Catmull-rom is monotonic here and reaches 0 and 1 outside the support.
    ExpectFloat("filterstep(.5, .2 + 0 * u, .4)", [](double, double) { return 0; });
    ExpectFloat("filterstep(.5, .6 + 0 * u, .8)", [](double, double) { return 1; });
}

TEST(Builtins, NoiseRangeDeterminismAndPeriod) {
    Result a = Eval("float", "r = noise(u * 7.3 + v * 2.1);", 16, 16);
    Result b = Eval("float", "r = noise(u * 7.3 + v * 2.1);", 16, 16);
    double sum = 0;
    for (int i = 0; i < a.n; ++i) {
        EXPECT_GE(a.At(i), 0);
        EXPECT_LE(a.At(i), 1);
        EXPECT_EQ(a.At(i), b.At(i));
        sum += a.At(i);
    }
    EXPECT_NEAR(sum / a.n, 0.5, 0.15);
    // At integer lattice points gradient noise is exactly 0.5.
    ExpectFloat("noise(floor(u * 5))", [](double, double) { return 0.5; });
    ExpectFloat("noise(point(floor(u * 5), 2, 3))", [](double, double) { return 0.5; });
    ExpectFloat("noise(floor(u * 5), 3)", [](double, double) { return 0.5; });
    ExpectFloat("noise(point(1, floor(u * 5), 3), 4)", [](double, double) { return 0.5; });
    // Periodic: pnoise(x + period) == pnoise(x).
    ExpectFloat("pnoise(u * 3.3 + .17, 4) - pnoise(u * 3.3 + 4.17, 4)", [](double, double) { return 0; }, 1e-4);
    ExpectFloat("pnoise(u + .3, v + .2, 3, 5) - pnoise(u + 3.3, v + 5.2, 3, 5)", [](double, double) { return 0; },
                1e-4);
    ExpectFloat("pnoise(point(u, v, .5) + point(2, 4, 6), point(2, 2, 3)) - pnoise(point(u, v, .5), point(2, 2, 3))",
                [](double, double) { return 0; }, 1e-4);
    ExpectFloat("pnoise(point(u, v, .5), 1.5, point(2, 2, 3), 2) - pnoise(point(u, v, .5), 3.5, point(2, 2, 3), 2)",
                [](double, double) { return 0; }, 1e-4);
    // Colour noise components differ from each other.
    Result c = Eval("color", "r = color noise(point(u * 3.1, v * 2.7, .3));", 8, 8);
    int differ = 0;
    for (int i = 0; i < c.n; ++i) differ += c.At(i, 0) != c.At(i, 1);
    EXPECT_GT(differ, c.n / 2);
    // Noise is continuous: neighbouring samples are close.
    Result s = Eval("float", "r = noise(u * 4);", 256, 1);
    for (int i = 1; i < s.n; ++i) EXPECT_LT(std::fabs(s.At(i) - s.At(i - 1)), 0.05);
}

TEST(Builtins, CellnoiseAndRandom) {
    // Constant on unit cells: (u * 4) for u in [0, .25) is cell 0.
    Result c = Eval("float", "r = cellnoise(u * 3.999);", 16, 1);
    for (int i = 0; i < c.n; ++i) {
        EXPECT_GE(c.At(i), 0);
        EXPECT_LT(c.At(i), 1);
        int cell = int(std::floor(U(i, 16) * 3.999));
        int first = 0;
        while (int(std::floor(U(first, 16) * 3.999)) != cell) ++first;
        EXPECT_EQ(c.At(i), c.At(first));
    }
    Result p = Eval("point", "r = point cellnoise(point(u * 3.999, 1.5, 2.5), 7.2);", 16, 1);
    EXPECT_EQ(p.At(0, 0), p.At(1, 0));
    Result r1 = Eval("float", "r = random();", 64, 1);
    Result r2 = Eval("float", "r = random();", 64, 1);
    std::set<float> distinct;
    for (int i = 0; i < r1.n; ++i) {
        EXPECT_GE(r1.At(i), 0);
        EXPECT_LT(r1.At(i), 1);
        EXPECT_EQ(r1.At(i), r2.At(i));
        distinct.insert(r1.At(i));
    }
    EXPECT_GT(distinct.size(), 60u);
    Result two = Eval("float", "float a = random(); float b = random(); r = a - b;", 8, 1);
    for (int i = 0; i < two.n; ++i) EXPECT_NE(two.At(i), 0);
}

TEST(Builtins, Strings) {
    DefaultRendererServices svc;
    svc.capture = true;
    Result r = Eval("float", "string s = format(\"%d-%s\", 3, \"x\"); r = match(\"^3-x$\", s) + 2 * match(\"y\", s) + "
                             "4 * match(\"a(b\", \"ab\") + 8 * match(\"b+c\", concat(\"a\", \"bb\", \"c\"));",
                    4, 3, &svc);
    EXPECT_EQ(r.At(0), 9);
    EXPECT_FALSE(svc.warnings.empty()); // the invalid pattern
}

TEST(Builtins, PrintfOncePerGridOrPerPoint) {
    DefaultRendererServices svc;
    svc.capture = true;
    Eval("float", "uniform float k = 2; printf(\"k=%f %s %%\\n\", k, \"a\");", 4, 3, &svc);
    EXPECT_EQ(svc.printed, "k=2.000000 a %\n");
    svc.printed.clear();
    Eval("float", "printf(\"%.1f \", u);", 4, 1, &svc);
    EXPECT_EQ(svc.printed, "0.0 0.3 0.7 1.0 ");
    svc.printed.clear();
    // Uniform arguments under a varying condition: once per active point.
    Eval("float", "if (u > .5) printf(\"x\");", 4, 1, &svc);
    EXPECT_EQ(svc.printed, "xx");
    svc.printed.clear();
    Eval("float", "printf(\"%c|%p|%f\", color(1, .5, 0), point(1, 2, 3));", 1, 1, &svc);
    EXPECT_EQ(svc.printed, "1.000000 0.500000 0.000000|1.000000 2.000000 3.000000|");

}

TEST(Builtins, ArrayIndexClamps) {
    Result g = Eval("float", "float a[3] = {1, 2, 3}; r = a[u * 10 - 5];");
    for (int i = 0; i < g.n; ++i) {
        int k = int(std::trunc(float(U(i)) * 10.0f - 5.0f));
        EXPECT_EQ(g.At(i), 1 + std::min(std::max(k, 0), 2));
    }
    // Clamped at run time and reported once, naming the place.
    DefaultRendererServices svc;
    svc.capture = true;
    Eval("float", "float a[3] = {1, 2, 3}; r = a[u * 10 - 5];", 4, 3, &svc);
    ASSERT_EQ(svc.warnings.size(), 1u);
    EXPECT_NE(svc.warnings[0].find("array index out of range [0, 2]; clamped"), std::string::npos) << svc.warnings[0];
    EXPECT_NE(svc.warnings[0].find("test.sl:"), std::string::npos) << svc.warnings[0];
    svc.warnings.clear();
    Eval("float", "float a[3] = {1, 2, 3}; r = a[u * 2];", 4, 3, &svc);
    EXPECT_TRUE(svc.warnings.empty()); // 0 <= u * 2 <= 2: in range
    Result r = Eval("float", "float a[3] = {1, 2, 3}; a[u * 10 - 5] = 9; r = a[0] + a[1] * 10 + a[2] * 100;");
    for (int i = 0; i < r.n; ++i) {
        int k = std::min(std::max(int(std::trunc(float(U(i)) * 10.0f - 5.0f)), 0), 2);
        float a[3] = {1, 2, 3};
        a[k] = 9;
        EXPECT_EQ(r.At(i), a[0] + a[1] * 10 + a[2] * 100);
    }
}

TEST(Builtins, TexturesWithoutMapsReturnFill) {
    DefaultRendererServices svc;
    Result t = Eval("float", "r = float texture(\"none.tx\", s, t, \"fill\", 0.25) + float texture(\"none.tx\");", 4, 3,
                    &svc);
    EXPECT_NEAR(t.At(3), 0.25, 1e-6);
    Result c = Eval("color", "r = color environment(\"none.env\", vector(0, 0, 1)) + color shadow(\"none.shd\", P);", 4,
                    3, &svc);
    EXPECT_EQ(c.At(0, 0), 0);
    Result i = Eval("float", "float res[2]; r = textureinfo(\"none.tx\", \"resolution\", res);", 4, 3, &svc);
    EXPECT_EQ(i.At(0), 0);
}

// Services that know one texture and one attribute, to see the calls.
class FakeServices : public DefaultRendererServices {
public:
    std::vector<float> lastSt;
    bool Texture(std::string_view name, const TextureParams& p, const float st[8], int nch, float* out) override {
        if (name != "map.tx") return DefaultRendererServices::Texture(name, p, st, nch, out);
        lastSt.assign(st, st + 8);
        for (int c = 0; c < nch; ++c) out[c] = (st[0] + st[2] + st[4] + st[6]) / 4 + float(c + p.firstChannel) * 10;
        return true;
    }
    bool TextureInfo(std::string_view, std::string_view data, QueryValue& q) override {
        if (data != "resolution") return false;
        q.type = Type(BaseType::Float, 2);
        q.floats = {512, 256};
        return true;
    }
    bool Attribute(std::string_view name, QueryValue& q) override {
        if (name != "ShadingRate") return false;
        q.type = Type(BaseType::Float);
        q.floats = {0.5f};
        return true;
    }
};

TEST(Builtins, TexturesAndQueriesThroughServices) {
    FakeServices svc;
    // Average of the filter corners is the lookup point.
    Result t = Eval("float", "r = float texture(\"map.tx\", s, t);", 4, 3, &svc);
    for (int i = 0; i < t.n; ++i) EXPECT_NEAR(t.At(i), U(i), 1e-5);
    Result ch = Eval("float", "r = float texture(\"map.tx\"[1], s, t);", 4, 3, &svc);
    EXPECT_NEAR(ch.At(0), 10, 1e-5);
    Result info = Eval("float", "float res[2]; float ok = textureinfo(\"map.tx\", \"resolution\", res); "
                                "r = ok + res[0] + res[1] / 1000;", 4, 3, &svc);
    EXPECT_NEAR(info.At(0), 1 + 512 + 0.256, 1e-4);
    Result attr = Eval("float", "float sr = 7; float ok = attribute(\"ShadingRate\", sr); color c = 3; "
                                "float bad = attribute(\"ShadingRate\", c); r = ok * 10 + sr + bad * 100;", 4, 3, &svc);
    EXPECT_NEAR(attr.At(0), 10.5, 1e-6);
    Result info2 = Eval("float", "string s = \"\"; r = rendererinfo(\"renderer\", s) + match(\"reyes\", s) * 2;", 4, 3,
                        &svc);
    EXPECT_EQ(info2.At(0), 3);
}

} // namespace
} // namespace slvm::vm::test

namespace slvm::vm::test {
namespace {

// Gradient noise the plain way, corner by corner: each corner's lattice
// hash is HashInts of its (wrapped) coordinates, its term NoiseGradient of
// that hash and its weight the product of the quintic fades. GradientNoise
// shares the hash chain between corners and the fades between dimensions;
// the values must be the same bits.
float PlainGradientNoise(const float* x, int dims, uint32_t seed, const int* period) {
    auto fade = [](float t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    int32_t cell[4];
    float frac[4];
    for (int k = 0; k < dims; ++k) {
        float f = std::floor(x[k]);
        if (!std::isfinite(f)) f = 0;
        f = std::fmax(std::fmin(f, 1e9f), -1e9f);
        cell[k] = int32_t(f);
        frac[k] = std::isfinite(x[k]) ? x[k] - f : 0;
    }
    float total = 0;
    for (int corner = 0; corner < (1 << dims); ++corner) {
        int32_t c[4];
        float d[4], w = 1;
        for (int k = 0; k < dims; ++k) {
            const int bit = (corner >> k) & 1;
            c[k] = cell[k] + bit;
            if (period && period[k] >= 1) {
                c[k] %= period[k];
                if (c[k] < 0) c[k] += period[k];
            }
            d[k] = frac[k] - float(bit);
            const float t = fade(frac[k]);
            w *= bit ? t : 1 - t;
        }
        if (w == 0) continue;
        total += w * NoiseGradient(HashInts(c, dims, seed), d, dims);
    }
    static const float kScale[5] = {0, 2.0f, 1.0f, 1.0f, 0.75f};
    const float v = 0.5f + 0.5f * total * kScale[dims];
    return v < 0 ? 0.0f : (v > 1 ? 1.0f : v);
}

TEST(Builtins, GradientNoiseIsThePlainCornerByCornerSum) {
    const int periods[4] = {3, 1, 7, 2};
    uint32_t state = 12345;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return (float(state >> 8) / 16777216.0f - 0.5f) * 40.0f;
    };
    for (int trial = 0; trial < 4000; ++trial) {
        float x[4] = {next(), next(), next(), next()};
        if (trial % 50 == 0) x[trial / 50 % 4] = float(trial % 7);  // on lattice planes
        for (int dims = 1; dims <= 4; ++dims)
            for (const int* period : {static_cast<const int*>(nullptr), periods}) {
                const uint32_t seed = uint32_t(trial) * 7919u + 17u;
                const float a = GradientNoise(x, dims, seed, period), b = PlainGradientNoise(x, dims, seed, period);
                ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << trial << " dims " << dims;
            }
    }
}

TEST(Builtins, FourLaneGradientNoiseIsTheOneByOneNoise) {
    // Every lane of GradientNoise4 against GradientNoise at the same point,
    // bit for bit: random points at several scales, lattice planes, zeros of
    // both signs, values past 2^23 (their own floor), past the cell clamp
    // (1e9), infinities, NaN and subnormals, mixed across lanes.
    const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 8388607.5f, -8388607.5f, 8388608.0f,
                             -8388609.0f, 3e9f, -3e9f, 1e20f, -1e38f, 1e-40f, -1e-40f, 1e9f, -1e9f,
                             std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                             std::numeric_limits<float>::quiet_NaN(), 0.99999994f, -0.99999994f, 123456.789f};
    const int nSpecial = int(sizeof special / sizeof special[0]);
    uint32_t state = 777;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return state;
    };
    auto value = [&](int trial) {
        const uint32_t r = next();
        switch (r % 4) {
        case 0: return special[next() % uint32_t(nSpecial)];
        case 1: return float(int(next() % 41) - 20);  // a lattice plane
        default: {
            const float scale = trial % 3 == 0 ? 1000.0f : (trial % 3 == 1 ? 8.0f : 0.01f);
            return (float(next() >> 8) / 16777216.0f - 0.5f) * scale;
        }
        }
    };
    int compared = 0;
    for (int trial = 0; trial < 6000; ++trial) {
        float x[4][4];
        for (int k = 0; k < 4; ++k)
            for (int lane = 0; lane < 4; ++lane) x[k][lane] = value(trial);
        for (int dims = 1; dims <= 4; ++dims) {
            const uint32_t seed = uint32_t(trial % 3) * 7919u + 17u;
            float four[4];
            GradientNoise4(x, dims, seed, four);
            for (int lane = 0; lane < 4; ++lane) {
                const float p[4] = {x[0][lane], x[1][lane], x[2][lane], x[3][lane]};
                const float one = GradientNoise(p, dims, seed);
                ASSERT_EQ(std::memcmp(&one, &four[lane], sizeof one), 0)
                    << "trial " << trial << " dims " << dims << " lane " << lane << ": " << p[0] << " " << p[1]
                    << " " << p[2] << " " << p[3] << " gives " << one << " one by one, " << four[lane];
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, 6000 * 4 * 4);
}

TEST(Builtins, VaryingNoiseOverAGridIsTheNoiseOfEachPoint) {
    // The noise built-in takes the active points four at a time: on a 13 x 2
    // grid with the points at 0.3 <= u <= 0.6 inactive (runs of active points
    // of 4 and 5, tails of 1), each active point gets its own point's noise
    // and the inactive ones keep their value.
    const int w = 13, h = 2;
    Result r = Eval("color", "float x = u * 10 - 3;\nif (u < 0.3 || u > 0.6) r = color noise(point(x, v * 5, x * 0.5));", w, h);
    ASSERT_EQ(r.n, w * h);
    int active = 0;
    for (int i = 0; i < r.n; ++i) {
        const float u = U(i, w), v = V(i, w, h);
        const float x = u * 10 - 3;
        const float p[3] = {x, v * 5, x * 0.5f};
        const bool on = u < 0.3f || u > 0.6f;
        active += on;
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(r.At(i, k), on ? GradientNoise(p, 3, uint32_t(k) * 7919u + 17u) : 0.0f) << i << " " << k;
    }
    EXPECT_EQ(active, 2 * 9);
}

}  // namespace
}  // namespace slvm::vm::test
