// Lights, illuminance, the lighting built-ins and the standard shaders
// against hand-computed values.

#include "vm_test_util.h"

#include <cmath>

namespace slvm::vm::test {
namespace {

struct D3 {
    double x, y, z;
};
D3 Sub(D3 a, D3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
D3 Add(D3 a, D3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
double Dot(D3 a, D3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
D3 Norm(D3 a) {
    double l = std::sqrt(Dot(a, a));
    return {a.x / l, a.y / l, a.z / l};
}

struct Scene {
    DefaultRendererServices svc;
    ShadingGrid grid{svc};
    std::vector<std::unique_ptr<ShaderInstance>> lights;
    int w, h;
    Scene(int w_, int h_) : w(w_), h(h_) { svc.capture = true; }
    ShaderInstance& AddLight(std::shared_ptr<const Shader> s) {
        lights.push_back(std::make_unique<ShaderInstance>(std::move(s)));
        return *lights.back();
    }
    void Run(ShaderInstance& surf, bool scalar = false, Profile* prof = nullptr) {
        SetupGrid(grid, w, h);
        grid.options.scalarReference = scalar;
        grid.options.profile = prof;
        std::vector<const ShaderInstance*> l;
        for (auto& x : lights) l.push_back(x.get());
        grid.SetLights(l);
        grid.SetSurface(&surf);
        std::string error;
        ASSERT_TRUE(grid.Run(surf, &error)) << error;
    }
    float Ci(int i, int c = 0) { return G(grid, "Ci", i, c); }
    D3 P(int i) const { return {double(i % w) / (w - 1), double(i / w) / (h - 1), 1.0}; }
};

TEST(Lights, MatteUnderDistantAndAmbientLight) {
    Scene sc(4, 3);
    ShaderInstance& dl = sc.AddLight(CompileStd("distantlight"));
    dl.Set("intensity", {2});
    dl.Set("to", {1, 0, 1}); // travelling along (1,0,1): L at the surface is -(1,0,1)
    ShaderInstance& al = sc.AddLight(CompileStd("ambientlight"));
    al.Set("intensity", {0.3f});
    al.Set("lightcolor", {1, 0.5f, 0.25f});
    ShaderInstance surf(CompileStd("matte"));
    surf.Set("Kd", {0.7f});
    surf.Set("Ka", {0.5f});
    sc.Run(surf);
    // Nf = (0,0,-1) (faces the eye); N . normalize(-(1,0,1)) = 1/sqrt(2).
    double diffuse = 2 * (1 / std::sqrt(2.0));
    const double amb[3] = {0.3, 0.15, 0.075};
    for (int i = 0; i < 12; ++i)
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sc.Ci(i, c), 0.7 * diffuse + 0.5 * amb[c], 1e-5);
}

TEST(Lights, PlasticUnderDistantLight) {
    Scene sc(5, 4);
    ShaderInstance& dl = sc.AddLight(CompileStd("distantlight"));
    dl.Set("to", {0.3f, -0.2f, 1});
    ShaderInstance surf(CompileStd("plastic"));
    surf.Set("roughness", {0.25f});
    surf.Set("specularcolor", {1, 0.5f, 0});
    sc.Run(surf);
    D3 N = {0, 0, -1};
    D3 L = Norm({-0.3, 0.2, -1});
    for (int i = 0; i < 20; ++i) {
        D3 V = Norm(Sub({0, 0, 0}, sc.P(i)));
        D3 H = Norm(Add(L, V));
        double spec = std::pow(std::fmax(0.0, Dot(N, H)), 1 / 0.25);
        double diff = Dot(N, L);
        const double sc3[3] = {1, 0.5, 0};
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sc.Ci(i, c), 0.5 * diff + sc3[c] * 0.5 * spec, 2e-5) << i;
    }
}

TEST(Lights, MetalAndConstant) {
    Scene sc(3, 3);
    sc.AddLight(CompileStd("distantlight")); // straight along +z
    ShaderInstance metal(CompileStd("metal"));
    sc.Run(metal);
    for (int i = 0; i < 9; ++i) {
        D3 V = Norm(Sub({0, 0, 0}, sc.P(i)));
        D3 H = Norm(Add({0, 0, -1}, V));
        EXPECT_NEAR(sc.Ci(i), std::pow(Dot({0, 0, -1}, H), 10), 2e-5);
    }
    ShaderInstance constant(CompileStd("constant"));
    sc.Run(constant);
    EXPECT_EQ(sc.Ci(4, 1), 1);
}

// The rest of the standard library against closed forms on the slshade
// grid (P = (u, v, 1), N = (0, 0, -1), I = P, Cs = Os = 1).
TEST(Lights, RemainingStandardShadersByHand) {
    // defaultsurface: Ka + Kd * |normalize(I) . N| = .2 + .8 / |P|.
    Scene sc(3, 3);
    ShaderInstance ds(CompileStd("defaultsurface"));
    sc.Run(ds);
    for (int i = 0; i < 9; ++i) {
        D3 P = sc.P(i);
        EXPECT_NEAR(sc.Ci(i), 0.2 + 0.8 / std::sqrt(Dot(P, P)), 1e-5) << i;
    }
    // shinymetal without a map is metal with Ks: ambient 0.5 (Ka 1) plus the
    // highlight of a light along +z.
    Scene sm(3, 3);
    sm.AddLight(CompileStd("distantlight"));
    sm.AddLight(CompileStd("ambientlight")).Set("intensity", {0.5f});
    ShaderInstance shiny(CompileStd("shinymetal"));
    shiny.Set("Ks", {2});
    sm.Run(shiny);
    for (int i = 0; i < 9; ++i) {
        D3 V = Norm(Sub({0, 0, 0}, sm.P(i)));
        D3 H = Norm(Add({0, 0, -1}, V));
        EXPECT_NEAR(sm.Ci(i), 0.5 + 2 * std::pow(Dot({0, 0, -1}, H), 10), 5e-5) << i;
    }
    // paintedplastic without a map is plastic: Ka*0.5 + Kd*1 + Ks*spec.
    ShaderInstance painted(CompileStd("paintedplastic"));
    sm.Run(painted);
    for (int i = 0; i < 9; ++i) {
        D3 V = Norm(Sub({0, 0, 0}, sm.P(i)));
        D3 H = Norm(Add({0, 0, -1}, V));
        EXPECT_NEAR(sm.Ci(i), 0.5 + 0.5 + 0.5 * std::pow(Dot({0, 0, -1}, H), 10), 5e-5) << i;
    }
    // null leaves Ci and Oi as they were.
    Scene sn(2, 1);
    ShaderInstance nul(CompileStd("null"));
    SetupGrid(sn.grid, 2, 1);
    for (int k = 0; k < 6; ++k) sn.grid.Global("Ci")[k] = 0.25f * float(k);
    ASSERT_TRUE(sn.grid.Run(nul));
    for (int k = 0; k < 6; ++k) EXPECT_EQ(sn.grid.Global("Ci")[k], 0.25f * float(k));
    // depthcue: depth(P) = (z - near) / (far - near) with the default
    // clipping 0.01 .. 1e4; P.z = 1 everywhere, so d = clamp((depth - min) /
    // (max - min)) and Ci = mix(Ci, background, d).
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, 2, 1);
    for (int k = 0; k < 6; ++k) g.Global("Ci")[k] = 1;
    ShaderInstance dc(CompileStd("depthcue"));
    double depth = (1 - 0.01) / (1e4 - 0.01);
    dc.Set("mindistance", {0});
    dc.Set("maxdistance", {float(4 * depth)});
    dc.Set("background", {0.5f, 0, 1});
    ASSERT_TRUE(g.Run(dc));
    for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(G(g, "Ci", i, 0), 1 + (0.5 - 1) * 0.25, 1e-4);
        EXPECT_NEAR(G(g, "Ci", i, 1), 1 + (0 - 1) * 0.25, 1e-4);
        EXPECT_NEAR(G(g, "Ci", i, 2), 1, 1e-4);
    }
}

TEST(Lights, PointLightFallsOffWithDistance) {
    Scene sc(4, 4);
    ShaderInstance& pl = sc.AddLight(CompileStd("pointlight"));
    pl.Set("from", {0.5f, 0.5f, 0});
    pl.Set("intensity", {3});
    ShaderInstance surf(CompileStd("matte"));
    sc.Run(surf);
    for (int i = 0; i < 16; ++i) {
        D3 L = Sub({0.5, 0.5, 0}, sc.P(i));
        double d2 = Dot(L, L);
        EXPECT_NEAR(sc.Ci(i), 3 / d2 * Dot({0, 0, -1}, Norm(L)), 1e-5);
    }
}

TEST(Lights, SpotlightCone) {
    Scene sc(9, 9);
    ShaderInstance& sl = sc.AddLight(CompileStd("spotlight"));
    sl.Set("from", {0, 0, 0});
    sl.Set("to", {0, 0, 1});
    const double cone = 20 * M_PI / 180, delta = 5 * M_PI / 180;
    sl.Set("coneangle", {float(cone)});
    sl.Set("conedeltaangle", {float(delta)});
    ShaderInstance surf(CompileStd("matte"));
    sc.Run(surf);
    int lit = 0, dark = 0;
    for (int i = 0; i < 81; ++i) {
        D3 Lls = sc.P(i); // light to surface
        double cosang = Lls.z / std::sqrt(Dot(Lls, Lls));
        double expect = 0;
        if (cosang >= std::cos(cone)) {
            double atten = std::pow(cosang, 2) / Dot(Lls, Lls);
            double lo = std::cos(cone), hi = std::cos(cone - delta);
            double t = cosang >= hi ? 1 : (cosang - lo) / (hi - lo);
            atten *= cosang >= hi ? 1 : t * t * (3 - 2 * t);
            expect = atten * cosang; // N . normalize(-L)
            ++lit;
        } else {
            ++dark;
        }
        EXPECT_NEAR(sc.Ci(i), expect, 1e-5) << i;
    }
    EXPECT_GT(lit, 0);
    EXPECT_GT(dark, 0);
}

const char* kCategoryLight = R"(
light catlight(float intensity = 1; string __category = ""; float __nondiffuse = 0; float __nonspecular = 0;) {
  solar(vector(0, 0, 1), 0) { Cl = intensity; }
}
)";

TEST(Lights, CategoriesAndNonDiffuse) {
    Scene sc(2, 2);
    auto cat = Compile(kCategoryLight);
    ShaderInstance& key = sc.AddLight(cat);
    key.Set("intensity", {1});
    key.SetString("__category", {"key,rim"});
    ShaderInstance& fill = sc.AddLight(cat);
    fill.Set("intensity", {10});
    fill.SetString("__category", {"fill"});
    fill.Set("__nondiffuse", {1});
    auto surf = Compile(R"(
surface t() {
  color a = 0, b = 0, c = 0, d = 0;
  illuminance("key", P) { a += Cl; }
  illuminance("-key", P) { b += Cl; }
  illuminance("rim", P) { c += Cl; }
  illuminance(P) { d += Cl; }
  Ci = color(comp(a, 0), comp(b, 0), comp(c, 0) * 100 + comp(d, 0));
  Oi = diffuse(normal(0, 0, -1)) + specular(normal(0, 0, -1), vector(0, 0, -1), .1) * 1000;
}
)");
    ShaderInstance s(surf);
    sc.Run(s);
    EXPECT_FLOAT_EQ(sc.Ci(0, 0), 1);
    EXPECT_FLOAT_EQ(sc.Ci(0, 1), 10);
    EXPECT_FLOAT_EQ(sc.Ci(0, 2), 100 + 11);
    // diffuse skips the __nondiffuse light; specular sees both.
    EXPECT_NEAR(G(sc.grid, "Oi", 0), 1 + 11 * 1000, 1e-2);
}

TEST(Lights, IlluminanceConeSelectsLights) {
    Scene sc(2, 1);
    auto dir = Compile(R"(light d(vector dir = vector(0, 0, 1); float k = 1;) { solar(dir, 0) { Cl = k; } })");
    ShaderInstance& a = sc.AddLight(dir); // from the front: L = (0,0,-1)
    a.Set("k", {1});
    ShaderInstance& b = sc.AddLight(dir); // 60 degrees off the normal
    b.Set("dir", {float(std::sin(M_PI / 3)), 0, float(std::cos(M_PI / 3))});
    b.Set("k", {10});
    ShaderInstance& c = sc.AddLight(dir); // from behind
    c.Set("dir", {0, 0, -1});
    c.Set("k", {100});
    auto surf = Compile(R"(
surface t() {
  color narrow = 0, half = 0, all = 0;
  illuminance(P, normal(0, 0, -1), radians(45)) { narrow += Cl; }
  illuminance(P, normal(0, 0, -1), PI / 2) { half += Cl; }
  illuminance(P) { all += Cl; }
  Ci = color(comp(narrow, 0), comp(half, 0), comp(all, 0));
  Oi = diffuse(normal(0, 0, -1));
}
)");
    ShaderInstance s(surf);
    sc.Run(s);
    EXPECT_FLOAT_EQ(sc.Ci(0, 0), 1);
    EXPECT_FLOAT_EQ(sc.Ci(0, 1), 11);
    EXPECT_FLOAT_EQ(sc.Ci(0, 2), 111);
    EXPECT_NEAR(G(sc.grid, "Oi", 0), 1 + 10 * 0.5, 1e-5);
}

// solar(axis, angle) emits a cone of directions: the surface sees the
// direction of the cone nearest its axis (N for diffuse()).
TEST(Lights, SolarConeOfDirections) {
    auto cone = Compile(R"(light c(vector dir = vector(0, 0, 1); float spread = 0;) { solar(dir, spread) { Cl = 1; } })");
    auto surf = Compile(R"(
surface t() {
  color narrow = 0;
  illuminance(P, N, radians(20)) { narrow += Cl * (normalize(L) . N); }
  Ci = diffuse(N);
  Oi = narrow;
}
)");
    // The light travels 60 degrees off -N, so the centre of the cone is 60
    // degrees from N.
    const float dir[3] = {float(std::sin(M_PI / 3)), 0, float(std::cos(M_PI / 3))};
    struct Case {
        double spread, diffuse, narrow;
    } cases[] = {
        {0, 0.5, 0},                                            // a single direction: cos 60
        {M_PI / 6, std::cos(M_PI / 6), 0},                      // nearest at 30 degrees: outside the 20-degree cone
        {M_PI / 4, std::cos(M_PI / 12), std::cos(M_PI / 12)},   // nearest at 15 degrees
        {M_PI / 2, 1, 1},                                       // the cone holds N itself
    };
    for (const Case& k : cases) {
        Scene sc(2, 1);
        ShaderInstance& l = sc.AddLight(cone);
        l.Set("dir", {dir[0], dir[1], dir[2]});
        l.Set("spread", {float(k.spread)});
        ShaderInstance s(surf);
        sc.Run(s);
        for (int i = 0; i < 2; ++i) {
            EXPECT_NEAR(sc.Ci(i), k.diffuse, 1e-5) << "spread " << k.spread;
            EXPECT_NEAR(G(sc.grid, "Oi", i), k.narrow, 1e-5) << "spread " << k.spread;
        }
    }
}

// illuminance(position): a light at a point is seen from position, so L is
// the light's position minus position; a distant light keeps its direction.
TEST(Lights, IlluminancePositionMovesTheViewpoint) {
    Scene sc(3, 2);
    ShaderInstance& pl = sc.AddLight(CompileStd("pointlight"));
    pl.Set("from", {1, 2, 3});
    auto surf = Compile(R"(
surface t() {
  color a = 0, b = 0;
  illuminance(point(0, 0, 5)) { a += color(xcomp(L), ycomp(L), zcomp(L)); }
  illuminance(P) { b += color(xcomp(L), ycomp(L), zcomp(L)); }
  Ci = a;
  Oi = b;
}
)");
    ShaderInstance s(surf);
    sc.Run(s);
    for (int i = 0; i < 6; ++i) {
        D3 P = sc.P(i);
        EXPECT_NEAR(sc.Ci(i, 0), 1, 1e-5);
        EXPECT_NEAR(sc.Ci(i, 1), 2, 1e-5);
        EXPECT_NEAR(sc.Ci(i, 2), -2, 1e-5);
        EXPECT_NEAR(G(sc.grid, "Oi", i, 0), 1 - P.x, 1e-5);
        EXPECT_NEAR(G(sc.grid, "Oi", i, 1), 2 - P.y, 1e-5);
        EXPECT_NEAR(G(sc.grid, "Oi", i, 2), 3 - P.z, 1e-5);
    }
    Scene sd(2, 1);
    ShaderInstance& dl = sd.AddLight(CompileStd("distantlight"));
    dl.Set("to", {0.5f, 0, 1});
    ShaderInstance s2(surf);
    sd.Run(s2);
    for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(sd.Ci(i, 0), -0.5, 1e-5);
        EXPECT_NEAR(sd.Ci(i, 2), -1, 1e-5);
    }
}

// Ol is kept per light with Cl and L.
TEST(Lights, OlIsCachedPerLight) {
    Scene sc(2, 1);
    auto src = Compile(R"(light o(float k = 1;) { solar(vector(0, 0, 1), 0) { Cl = k; Ol = color(k, 2 * k, 3 * k); } })");
    sc.AddLight(src).Set("k", {1});
    sc.AddLight(src).Set("k", {10});
    auto surf = Compile(R"(
surface t() {
  color o = 0, c = 0;
  illuminance(P) { o += Ol; c += Cl; }
  Ci = o;
  Oi = c;
}
)");
    ShaderInstance s(surf);
    sc.Run(s);
    for (int i = 0; i < 2; ++i) {
        EXPECT_FLOAT_EQ(sc.Ci(i, 0), 11);
        EXPECT_FLOAT_EQ(sc.Ci(i, 1), 22);
        EXPECT_FLOAT_EQ(sc.Ci(i, 2), 33);
        EXPECT_FLOAT_EQ(G(sc.grid, "Oi", i), 11);
    }
    EXPECT_FLOAT_EQ(sc.grid.LightGlobal(1, "Ol").At(1, 2), 30);
    EXPECT_FLOAT_EQ(sc.grid.LightGlobal(0, "Cl").At(0, 0), 1);
}

TEST(Lights, LightsRunOncePerGridAndAreCached) {
    Scene sc(8, 8);
    sc.AddLight(CompileStd("pointlight"));
    auto surf = Compile(R"(
surface t() {
  color a = diffuse(normalize(N)) + specular(normalize(N), -normalize(I), .2) + ambient();
  color b = 0;
  illuminance(P) { b += Cl; }
  illuminance(P, N, PI / 2) { b += Cl; }
  Ci = a + b;
}
)");
    ShaderInstance s(surf);
    Profile prof;
    sc.Run(s, false, &prof);
    bool sawLight = false;
    for (const ShaderProfile& sp : prof.shaders) {
        if (sp.program->type != ShaderType::Light) continue;
        sawLight = true;
        for (const InstructionCounters& c : sp.instructions) EXPECT_LE(c.executions, 1u);
    }
    EXPECT_TRUE(sawLight);
    EXPECT_EQ(sc.grid.LightCount(), 1u);
}

TEST(Lights, MessagePassing) {
    Scene sc(3, 1);
    auto light = Compile(R"(
light msg(float power = 4;) {
  float kd = 0;
  surface("Kd", kd);
  solar(vector(0, 0, 1), 0) { Cl = power + kd * 100; }
}
)");
    sc.AddLight(light);
    auto surf = Compile(R"(
surface s(float Kd = .5;) {
  float p = 0, got = 0, missing = 1;
  illuminance(P) {
    got = lightsource("power", p);
    missing = lightsource("nope", p);
  }
  string other = shadername("surface");
  Ci = color(p, got * 10 + missing, match("^s$", other) + match("^s$", shadername()) * 2);
  illuminance(P) { Oi = Cl; }
}
)");
    ShaderInstance s(surf);
    sc.Run(s);
    EXPECT_FLOAT_EQ(sc.Ci(0, 0), 4);
    EXPECT_FLOAT_EQ(sc.Ci(0, 1), 10);
    EXPECT_FLOAT_EQ(sc.Ci(0, 2), 3);
    EXPECT_FLOAT_EQ(G(sc.grid, "Oi", 2), 54);
}

TEST(Lights, StandardShadersMatchScalarPath) {
    for (const char* name : {"plastic", "matte", "metal", "shinymetal", "paintedplastic", "constant", "defaultsurface"}) {
        Scene a(6, 5), b(6, 5);
        for (Scene* sc : {&a, &b}) {
            ShaderInstance& pl = sc->AddLight(CompileStd("pointlight"));
            pl.Set("from", {0.2f, 0.8f, -1});
            ShaderInstance& sp = sc->AddLight(CompileStd("spotlight"));
            sp.Set("coneangle", {0.6f});
            sc->AddLight(CompileStd("ambientlight"));
        }
        ShaderInstance s(CompileStd(name));
        a.Run(s, false);
        b.Run(s, true);
        for (int i = 0; i < 30; ++i)
            for (int c = 0; c < 3; ++c) EXPECT_EQ(a.Ci(i, c), b.Ci(i, c)) << name << " " << i;
    }
}

// The scalar reference mode is complete: per-point parameter values,
// outputs, message passing between shaders run in that mode, and the light
// caches all read as after a SIMD run, for every standard shader.
TEST(Lights, ScalarReferenceIsComplete) {
    auto surf = Compile(R"(
surface t(varying float k = 0; output varying color glow = 0; output uniform float seen = 0;) {
  glow = color(k, u, 0) + diffuse(N);
  seen = 7;
  Ci = glow * k;
  Oi = 1;
}
)");
    auto atmo = Compile(R"(
volume a() {
  color g = 0;
  float ok = surface("glow", g);
  color h = 0;
  float inc = incident("glow", h), opp = opposite("glow", h);
  Ci = g + color(ok * 100, inc * 10, opp);
}
)");
    Scene a(5, 3), b(5, 3);
    for (Scene* sc : {&a, &b}) {
        ShaderInstance& dl = sc->AddLight(CompileStd("distantlight"));
        dl.Set("to", {0.4f, 0, 1});
        sc->AddLight(CompileStd("pointlight")).Set("from", {0.5f, 0.5f, 0});
    }
    ShaderInstance s(surf), at(atmo);
    std::vector<float> k(15);
    for (int i = 0; i < 15; ++i) k[size_t(i)] = float(i) * 0.25f;
    s.Set("k", k);
    for (Scene* sc : {&a, &b}) {
        bool scalar = sc == &b;
        sc->Run(s, scalar);
        sc->grid.SetAtmosphere(&at);
        sc->grid.options.scalarReference = scalar;
        std::string error;
        ASSERT_TRUE(sc->grid.Run(at, &error)) << error;
    }
    ASSERT_EQ(b.grid.LightCount(), 2u);
    for (int i = 0; i < 15; ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(a.grid.Parameter(s, "glow").At(i, c), b.grid.Parameter(s, "glow").At(i, c)) << i;
            EXPECT_EQ(a.Ci(i, c), b.Ci(i, c)) << i;
            for (size_t l = 0; l < 2; ++l)
                for (const char* g : {"L", "Cl", "Ol"})
                    EXPECT_EQ(a.grid.LightGlobal(l, g).At(i, c), b.grid.LightGlobal(l, g).At(i, c)) << g << " " << i;
        }
        // The varying parameter reached each point: glow = (k, u, 0) + diffuse.
        EXPECT_NEAR(b.grid.Parameter(s, "glow").At(i, 0) - b.grid.Parameter(s, "glow").At(i, 2), k[size_t(i)], 1e-5);
        // The atmosphere found the surface's output and incident() = the surface.
        EXPECT_NEAR(b.Ci(i, 0), b.grid.Parameter(s, "glow").At(i, 0) + 100, 1e-4);
        EXPECT_NEAR(b.Ci(i, 1), b.grid.Parameter(s, "glow").At(i, 1) + 10, 1e-4);
        EXPECT_NEAR(b.Ci(i, 2), b.grid.Parameter(s, "glow").At(i, 2), 1e-4);
    }
    EXPECT_EQ(b.grid.Parameter(s, "seen").At(0), 7);

    // Every standard shader, SIMD against scalar, bit for bit.
    for (const char* name : {"plastic", "matte", "metal", "shinymetal", "paintedplastic", "constant", "defaultsurface",
                             "bumpy", "null", "fog", "depthcue"}) {
        Scene x(6, 5), y(6, 5);
        for (Scene* sc : {&x, &y}) {
            sc->AddLight(CompileStd("spotlight")).Set("coneangle", {0.6f});
            sc->AddLight(CompileStd("ambientlight"));
        }
        ShaderInstance sh(CompileStd(name));
        x.Run(sh, false);
        y.Run(sh, true);
        for (const char* g : {"Ci", "Oi", "P", "N"})
            for (int i = 0; i < 30; ++i)
                for (int c = 0; c < 3; ++c) EXPECT_EQ(G(x.grid, g, i, c), G(y.grid, g, i, c)) << name << " " << g << " " << i;
    }
}

TEST(Lights, DisplacementMovesPAndRecomputesN) {
    auto disp = Compile(R"(
displacement d(float Km = .5;) {
  P += Km * u * normalize(N);
  N = calculatenormal(P);
}
)");
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, 5, 5);
    ShaderInstance inst(disp);
    g.SetDisplacement(&inst);
    ASSERT_TRUE(g.Run(inst));
    // P.z = 1 - 0.5 u: dP/du = (1, 0, -0.5), dP/dv = (0, 1, 0): N = (0.5, 0, 1).
    for (int i = 0; i < 25; ++i) {
        float u = float(i % 5) / 4;
        EXPECT_NEAR(G(g, "P", i, 2), 1 - 0.5f * u, 1e-6);
        EXPECT_NEAR(G(g, "N", i, 0), 0.5f, 1e-5);
        EXPECT_NEAR(G(g, "N", i, 2), 1.0f, 1e-5);
    }
}

TEST(Lights, VolumeShaders) {
    DefaultRendererServices svc;
    ShadingGrid g(svc);
    SetupGrid(g, 2, 1);
    float* ci = g.Global("Ci");
    for (int k = 0; k < 6; ++k) ci[k] = 1;
    ShaderInstance fog(CompileStd("fog"));
    fog.Set("distance", {2});
    ASSERT_TRUE(g.Run(fog));
    // |I| = 1 at u = 0 and sqrt(2) at u = 1.
    EXPECT_NEAR(G(g, "Ci", 0), std::exp(-0.5), 1e-5);
    EXPECT_NEAR(G(g, "Ci", 1), std::exp(-std::sqrt(2.0) / 2), 1e-5);
}

} // namespace
} // namespace slvm::vm::test
