#include "slvm/compiler/constfold.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

namespace slvm::compiler {

namespace {

using Floats = std::vector<float>;

bool AllFinite(const Floats& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

Floats MatMul(const Floats& a, const Floats& b) {
    Floats c(16, 0.0f);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            float s = 0;
            for (int k = 0; k < 4; ++k) s += a[size_t(i * 4 + k)] * b[size_t(k * 4 + j)];
            c[size_t(i * 4 + j)] = s;
        }
    return c;
}

float SafeDiv(float a, float b) { return b == 0 ? 0.0f : a / b; }

// Built-ins evaluated at compile time: name + argument tokens -> function.
std::optional<Floats> FoldBuiltin(const BuiltinRef& b, const std::vector<const Floats*>& a) {
    if (b.flags.find_first_of("DLNT") != std::string::npos) return std::nullopt;
    auto f1 = [&](float (*fn)(float)) -> std::optional<Floats> {
        if (a.size() != 1 || a[0]->size() != 1) return std::nullopt;
        return Floats{fn((*a[0])[0])};
    };
    const std::string& n = b.name;
    bool floatArgs = std::all_of(a.begin(), a.end(), [](const Floats* v) { return v->size() == 1; });
    if (floatArgs && b.ret == "f") {
        if (n == "radians") return f1([](float x) { return x * float(M_PI / 180.0); });
        if (n == "degrees") return f1([](float x) { return x * float(180.0 / M_PI); });
        if (n == "sin") return f1([](float x) { return std::sin(x); });
        if (n == "cos") return f1([](float x) { return std::cos(x); });
        if (n == "tan") return f1([](float x) { return std::tan(x); });
        if (n == "asin") return f1([](float x) { return std::asin(std::clamp(x, -1.0f, 1.0f)); });
        if (n == "acos") return f1([](float x) { return std::acos(std::clamp(x, -1.0f, 1.0f)); });
        if (n == "sinh") return f1([](float x) { return std::sinh(x); });
        if (n == "cosh") return f1([](float x) { return std::cosh(x); });
        if (n == "tanh") return f1([](float x) { return std::tanh(x); });
        if (n == "exp") return f1([](float x) { return std::exp(x); });
        if (n == "sqrt") return f1([](float x) { return x < 0 ? 0.0f : std::sqrt(x); });
        if (n == "inversesqrt") return f1([](float x) { return x <= 0 ? 0.0f : 1.0f / std::sqrt(x); });
        if (n == "abs") return f1([](float x) { return std::fabs(x); });
        if (n == "sign") return f1([](float x) { return x > 0 ? 1.0f : (x < 0 ? -1.0f : 0.0f); });
        if (n == "floor") return f1([](float x) { return std::floor(x); });
        if (n == "ceil") return f1([](float x) { return std::ceil(x); });
        if (n == "round") return f1([](float x) { return std::round(x); });
        if (n == "atan" && a.size() == 1) return f1([](float x) { return std::atan(x); });
        if (a.size() == 2) {
            float x = (*a[0])[0], y = (*a[1])[0];
            if (n == "atan") return Floats{(x == 0 && y == 0) ? 0.0f : std::atan2(x, y)};
            if (n == "pow") {
                if (x < 0 && y != std::floor(y)) return Floats{0.0f};
                if (x == 0 && y < 0) return Floats{0.0f};
                return Floats{std::pow(x, y)};
            }
            if (n == "log") {
                if (x <= 0 || y <= 0 || y == 1) return Floats{0.0f};
                return Floats{std::log(x) / std::log(y)};
            }
            if (n == "mod") return Floats{y == 0 ? 0.0f : x - y * std::floor(x / y)};
            if (n == "step") return Floats{y < x ? 0.0f : 1.0f};
        }
        if (n == "log" && a.size() == 1) return f1([](float x) { return x <= 0 ? 0.0f : std::log(x); });
        if (n == "smoothstep" && a.size() == 3) {
            float e0 = (*a[0])[0], e1 = (*a[1])[0], x = (*a[2])[0];
            if (e0 >= e1) return Floats{x < e1 ? 0.0f : 1.0f};
            if (x <= e0) return Floats{0.0f};
            if (x >= e1) return Floats{1.0f};
            float t = (x - e0) / (e1 - e0);
            return Floats{t * t * (3 - 2 * t)};
        }
    }
    // Componentwise families over float, color and point-like values.
    if (n == "min" || n == "max") {
        if (a.size() < 2) return std::nullopt;
        Floats r = *a[0];
        for (size_t k = 1; k < a.size(); ++k) {
            if (a[k]->size() != r.size()) return std::nullopt;
            for (size_t c = 0; c < r.size(); ++c)
                r[c] = n == "min" ? std::min(r[c], (*a[k])[c]) : std::max(r[c], (*a[k])[c]);
        }
        return r;
    }
    if (n == "clamp" && a.size() == 3 && a[1]->size() == a[0]->size() && a[2]->size() == a[0]->size()) {
        Floats r = *a[0];
        for (size_t c = 0; c < r.size(); ++c) r[c] = std::min(std::max(r[c], (*a[1])[c]), (*a[2])[c]);
        return r;
    }
    if (n == "mix" && a.size() == 3 && a[1]->size() == a[0]->size() && a[2]->size() == 1) {
        Floats r = *a[0];
        float t = (*a[2])[0];
        for (size_t c = 0; c < r.size(); ++c) r[c] = r[c] * (1 - t) + (*a[1])[c] * t;
        return r;
    }
    if (a.size() >= 1 && a[0]->size() == 3) {
        const Floats& v = *a[0];
        if (n == "xcomp" && a.size() == 1) return Floats{v[0]};
        if (n == "ycomp" && a.size() == 1) return Floats{v[1]};
        if (n == "zcomp" && a.size() == 1) return Floats{v[2]};
        if (n == "comp" && a.size() == 2 && a[1]->size() == 1) {
            float i = std::trunc((*a[1])[0]);
            int k = int(std::clamp(i, 0.0f, 2.0f));
            return Floats{v[size_t(k)]};
        }
        if (n == "length" && a.size() == 1) return Floats{std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])};
        if (n == "normalize" && a.size() == 1) {
            float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
            if (l == 0) return Floats{0, 0, 0};
            return Floats{v[0] / l, v[1] / l, v[2] / l};
        }
        if (n == "distance" && a.size() == 2 && a[1]->size() == 3) {
            const Floats& w = *a[1];
            float dx = v[0] - w[0], dy = v[1] - w[1], dz = v[2] - w[2];
            return Floats{std::sqrt(dx * dx + dy * dy + dz * dz)};
        }
    }
    return std::nullopt;
}

} // namespace

std::optional<Value> FoldInstruction(const Program& prog, const Instruction& ins) {
    const auto& regs = prog.registers;
    auto isConst = [&](int r) { return r >= 0 && regs[size_t(r)].kind == RegisterKind::Constant; };
    auto val = [&](int r) -> const Value& { return regs[size_t(r)].value; };
    auto fl = [&](int r) -> const Floats& { return regs[size_t(r)].value.floats; };
    const auto& a = ins.args;
    auto allConst = [&](size_t from) {
        for (size_t i = from; i < a.size(); ++i)
            if (!isConst(a[i])) return false;
        return true;
    };
    Value out;
    switch (ins.op) {
    case Opcode::promote_: {
        if (!allConst(1)) return std::nullopt;
        Type t = regs[size_t(a[0])].type;
        float x = fl(a[1]).at(0);
        if (t.IsTriple()) out.floats = {x, x, x};
        else if (t.Is(BaseType::Matrix)) {
            out.floats.assign(16, 0.0f);
            for (int i = 0; i < 4; ++i) out.floats[size_t(i * 5)] = x;
        } else return std::nullopt;
        return out;
    }
    case Opcode::neg_:
        if (!allConst(1)) return std::nullopt;
        out.floats = fl(a[1]);
        for (float& x : out.floats) x = -x;
        return out;
    case Opcode::not_:
        if (!allConst(1)) return std::nullopt;
        out.floats = {fl(a[1]).at(0) != 0 ? 0.0f : 1.0f};
        return out;
    case Opcode::add_: case Opcode::sub_: case Opcode::mul_: case Opcode::div_: {
        if (!allConst(1)) return std::nullopt;
        const Floats& x = fl(a[1]);
        const Floats& y = fl(a[2]);
        if (x.size() != y.size()) return std::nullopt;
        bool matrix = regs[size_t(a[0])].type.Is(BaseType::Matrix);
        if (matrix && ins.op == Opcode::div_) return std::nullopt;
        if (matrix && ins.op == Opcode::mul_) {
            out.floats = MatMul(x, y);
        } else {
            out.floats.resize(x.size());
            for (size_t i = 0; i < x.size(); ++i) {
                switch (ins.op) {
                case Opcode::add_: out.floats[i] = x[i] + y[i]; break;
                case Opcode::sub_: out.floats[i] = x[i] - y[i]; break;
                case Opcode::mul_: out.floats[i] = x[i] * y[i]; break;
                default: out.floats[i] = SafeDiv(x[i], y[i]); break;
                }
            }
        }
        break;
    }
    case Opcode::dot_:
    case Opcode::cross_: {
        if (!allConst(1)) return std::nullopt;
        const Floats& x = fl(a[1]);
        const Floats& y = fl(a[2]);
        if (x.size() != 3 || y.size() != 3) return std::nullopt;
        if (ins.op == Opcode::dot_) out.floats = {x[0] * y[0] + x[1] * y[1] + x[2] * y[2]};
        else out.floats = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
        break;
    }
    case Opcode::eq_: case Opcode::ne_: {
        if (!allConst(1)) return std::nullopt;
        bool eq = val(a[1]) == val(a[2]);
        out.floats = {(eq == (ins.op == Opcode::eq_)) ? 1.0f : 0.0f};
        return out;
    }
    case Opcode::lt_: case Opcode::le_: case Opcode::gt_: case Opcode::ge_: {
        if (!allConst(1)) return std::nullopt;
        float x = fl(a[1]).at(0), y = fl(a[2]).at(0);
        bool r = ins.op == Opcode::lt_ ? x < y : ins.op == Opcode::le_ ? x <= y : ins.op == Opcode::gt_ ? x > y : x >= y;
        out.floats = {r ? 1.0f : 0.0f};
        return out;
    }
    case Opcode::and_: case Opcode::or_: {
        if (!allConst(1)) return std::nullopt;
        bool x = fl(a[1]).at(0) != 0, y = fl(a[2]).at(0) != 0;
        out.floats = {(ins.op == Opcode::and_ ? (x && y) : (x || y)) ? 1.0f : 0.0f};
        return out;
    }
    case Opcode::triple_:
    case Opcode::matrix16_:
        if (!allConst(1)) return std::nullopt;
        for (size_t i = 1; i < a.size(); ++i) out.floats.push_back(fl(a[i]).at(0));
        break;
    case Opcode::aref_: {
        if (!allConst(1)) return std::nullopt;
        Type t = regs[size_t(a[1])].type;
        if (t.arrayLen <= 0) return std::nullopt;
        float fi = std::trunc(fl(a[2]).at(0));
        size_t i = size_t(std::clamp(fi, 0.0f, float(t.arrayLen - 1)));
        if (t.base == BaseType::String) {
            out.strings = {val(a[1]).strings.at(i)};
            return out;
        }
        size_t n = size_t(t.Components());
        const Floats& v = fl(a[1]);
        out.floats.assign(v.begin() + long(i * n), v.begin() + long((i + 1) * n));
        break;
    }
    case Opcode::call_: {
        if (a.size() < 2 || a[1] < 0 || !allConst(2)) return std::nullopt;
        const BuiltinRef& b = prog.builtins[size_t(a[0])];
        if (b.name == "concat") { // of constant strings
            std::string joined;
            for (size_t i = 2; i < a.size(); ++i) {
                const auto& strs = val(a[i]).strings;
                if (strs.size() != 1) return std::nullopt;
                joined += strs[0];
            }
            out.strings = {joined};
            return out;
        }
        std::vector<const Floats*> args;
        for (size_t i = 2; i < a.size(); ++i) {
            if (regs[size_t(a[i])].type.base == BaseType::String || regs[size_t(a[i])].type.IsArray())
                return std::nullopt;
            args.push_back(&fl(a[i]));
        }
        auto r = FoldBuiltin(b, args);
        if (!r) return std::nullopt;
        if (int(r->size()) != regs[size_t(a[1])].type.Components()) return std::nullopt;
        out.floats = std::move(*r);
        break;
    }
    default: return std::nullopt;
    }
    if (!AllFinite(out.floats)) return std::nullopt;
    return out;
}

} // namespace slvm::compiler
