// Message passing (surface, displacement, atmosphere, lightsource,
// incident, opposite), attribute/option/rendererinfo and shadername.

#include "slvm/vm/exec.h"

namespace slvm::vm {

bool WriteQuery(CallContext& c, const ValueView& out, const QueryValue& q);

namespace {

bool SameType(Type want, Type have) {
    if (want.arrayLen != have.arrayLen) return false;
    if (want.base == have.base) return true;
    auto pointLike = [](BaseType b) { return b == BaseType::Point || b == BaseType::Vector || b == BaseType::Normal; };
    return pointLike(want.base) && pointLike(have.base);
}

void SetResult(CallContext& c, bool ok) {
    const ValueView& d = *c.dest;
    c.ForEach([&](int i) { Ref(d, i) = ok ? 1.0f : 0.0f; });
}

// Copies parameter name of a run into the output argument.
bool ReadParameter(CallContext& c, RunRecord* run) {
    if (!run) return false;
    const Program& p = run->shader->program();
    int k = p.FindParameter(c.Str(0));
    if (k < 0) return false;
    const ValueView& src = run->regs[size_t(p.parameters[size_t(k)].reg)];
    const ValueView& out = c.Arg(1);
    if (!SameType(out.type, src.type)) return false;
    int len = out.type.arrayLen > 0 ? out.type.arrayLen : 1;
    if (out.type.base == BaseType::String) {
        for (int e = 0; e < len; ++e) out.s[e] = src.s[e];
        return true;
    }
    int comps = out.type.Components();
    c.ForEach([&](int i) {
        for (int e = 0; e < len; ++e)
            for (int ch = 0; ch < comps; ++ch) Ref(Element(out, e), i, ch) = Get(Element(src, e), i, ch);
    });
    return true;
}

template <int Role>
void Message(CallContext& c) {
    ShadingGrid& g = c.grid();
    RunRecord* run = nullptr;
    switch (Role) {
    case 0: run = g.FindRun(g.Bound("surface")); break;
    case 1: run = g.FindRun(g.Bound("displacement")); break;
    case 2: run = g.FindRun(g.Bound("atmosphere")); break;
    case 3: run = g.currentLight ? g.currentLight->run : nullptr; break;
    case 4:
        // incident(): in a volume shader, the surface at the end of the ray
        // being attenuated. Without ray tracing the only volume is the
        // atmosphere between the shaded surface and the eye, so that is the
        // surface of this grid; elsewhere there is no incident side.
        if (c.ex.prog.type == ShaderType::Volume) run = g.FindRun(g.Bound("surface"));
        break;
    default: break; // opposite(): the eye's end of the atmosphere's ray has no shader
    }
    SetResult(c, ReadParameter(c, run));
}

template <int Which>
void Query(CallContext& c) {
    QueryValue q;
    RendererServices& s = c.grid().services();
    bool ok = Which == 0 ? s.Attribute(c.Str(0), q) : Which == 1 ? s.Option(c.Str(0), q) : s.RendererInfo(c.Str(0), q);
    ok = ok && WriteQuery(c, c.Arg(1), q);
    SetResult(c, ok);
}

void ShaderName(CallContext& c) { c.dest->s[0] = c.ex.prog.name; }

void ShaderNameOf(CallContext& c) {
    const std::string& role = c.Str(0);
    ShadingGrid& g = c.grid();
    const ShaderInstance* inst = nullptr;
    if (role == "surface" || role == "displacement" || role == "atmosphere") inst = g.Bound(role);
    else if (role == "lightsource" && g.currentLight) inst = g.currentLight->inst;
    c.dest->s[0] = inst && inst->shader ? inst->shader->program().name : std::string();
}

} // namespace

void RegisterQueryBuiltins(void (*add)(const char*, const char*, const char*, BuiltinFn)) {
    static const char* const kTypes[] = {"s of", "s oc", "s op", "s ov", "s on", "s om", "s os",
                                         "s of[]", "s oc[]", "s op[]", "s ov[]", "s on[]", "s om[]", "s os[]"};
    for (const char* a : kTypes) {
        add("surface", "f", a, Message<0>);
        add("displacement", "f", a, Message<1>);
        add("atmosphere", "f", a, Message<2>);
        add("lightsource", "f", a, Message<3>);
        add("incident", "f", a, Message<4>);
        add("opposite", "f", a, Message<5>);
        add("attribute", "f", a, Query<0>);
        add("option", "f", a, Query<1>);
        add("rendererinfo", "f", a, Query<2>);
    }
    add("shadername", "s", "", ShaderName);
    add("shadername", "s", "s", ShaderNameOf);
}

} // namespace slvm::vm
