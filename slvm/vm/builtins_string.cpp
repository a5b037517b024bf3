// printf, format, concat and match.

#include "slvm/vm/exec.h"

#include <cmath>
#include <cstdio>
#include <regex>

namespace slvm::vm {

namespace {

// Formats one float with the printf flags/width/precision in spec and conversion conv.
std::string FormatFloat(const std::string& spec, char conv, float x) {
    char buf[512];
    if (conv == 'd' || conv == 'i') {
        std::string f = "%" + spec + "lld";
        long long v = std::isfinite(x) ? (long long)(std::fmax(std::fmin(x, 9e18f), -9e18f)) : 0;
        std::snprintf(buf, sizeof buf, f.c_str(), v);
    } else {
        std::string f = "%" + spec + conv;
        std::snprintf(buf, sizeof buf, f.c_str(), double(x));
    }
    return buf;
}

// The value of argument a at point i as text, for conversion conv.
std::string FormatArg(const CallContext& c, int a, int i, const std::string& spec, char conv) {
    const ValueView& v = c.Arg(a);
    int len = v.type.arrayLen > 0 ? v.type.arrayLen : 1;
    std::string out;
    for (int e = 0; e < len; ++e) {
        if (e) out += ' ';
        ValueView el = len > 1 ? Element(v, e) : v;
        if (v.type.base == BaseType::String) {
            out += el.s[0];
            continue;
        }
        int comps = v.type.Components();
        char fc = (conv == 'f' || conv == 'g' || conv == 'e' || conv == 'd' || conv == 'i') ? conv : 'f';
        for (int k = 0; k < comps; ++k) {
            if (k) out += ' ';
            out += FormatFloat(spec, fc, Get(el, i, k));
        }
    }
    return out;
}

} // namespace

/// The formatted text of format/printf argument list (format at argument first) at point i.
std::string FormatCall(const CallContext& c, int first, int i) {
    const std::string& fmt = c.Str(first);
    std::string out;
    int next = first + 1;
    for (size_t k = 0; k < fmt.size(); ++k) {
        char ch = fmt[k];
        if (ch != '%') {
            out += ch;
            continue;
        }
        if (k + 1 < fmt.size() && fmt[k + 1] == '%') {
            out += '%';
            ++k;
            continue;
        }
        size_t j = k + 1;
        std::string spec;
        while (j < fmt.size() && std::string_view("-+ #0123456789.").find(fmt[j]) != std::string_view::npos)
            spec += fmt[j++];
        if (j >= fmt.size()) break;
        char conv = fmt[j];
        k = j;
        if (next >= c.nargs) continue; // missing argument prints nothing
        out += FormatArg(c, next++, i, spec, conv);
    }
    return out;
}

namespace {

void Printf(CallContext& c) {
    ShadingGrid& g = c.grid();
    if (c.uniform && !c.ex.UnderVaryingCondition()) {
        g.services().Print(FormatCall(c, 0, 0));
        return;
    }
    ForActive(c.ex, [&](int i) { g.services().Print(FormatCall(c, 0, i)); });
}

int FirstActive(const CallContext& c) {
    if (c.uniform || c.ex.count == c.ex.n) return 0;
    for (int i = 0; i < c.ex.n; ++i)
        if (c.ex.mask[i]) return i;
    return 0;
}

// Strings are uniform: a varying argument is formatted at the first active point.
void Format(CallContext& c) {
    if (!c.uniform)
        c.grid().WarnOnce("format(): varying argument; the (uniform) string holds the first active point's value");
    c.dest->s[0] = FormatCall(c, 0, FirstActive(c));
}

void Concat(CallContext& c) {
    std::string r;
    for (int a = 0; a < c.nargs; ++a) r += c.Str(a);
    c.dest->s[0] = r;
}

void Match(CallContext& c) {
    const ValueView& d = *c.dest;
    float v = 0;
    try {
        std::regex re(c.Str(0), std::regex::extended);
        v = std::regex_search(c.Str(1), re) ? 1.0f : 0.0f;
    } catch (const std::regex_error&) {
        c.grid().WarnOnce("match: invalid regular expression \"" + c.Str(0) + "\"");
    }
    c.ForEach([&](int i) { Ref(d, i) = v; });
}

} // namespace

void RegisterStringBuiltins(void (*add)(const char*, const char*, const char*, BuiltinFn)) {
    add("printf", "x", "s *", Printf);
    add("format", "s", "s *", Format);
    add("concat", "s", "s s*", Concat);
    add("match", "f", "s s", Match);
}

} // namespace slvm::vm
