#include "slvm/program.h"

#include <array>
#include <sstream>

namespace slvm {

namespace {

constexpr std::array<OpcodeInfo, size_t(Opcode::Count_)> kOpcodeInfo = {{
#define OPCODE(name, operands, meaning) {#name, operands, meaning},
#include "slvm/opcodes.def"
#undef OPCODE
}};

constexpr std::array<std::string_view, 5> kShaderTypeNames = {"surface", "displacement", "light", "volume",
                                                              "imager"};

bool Fail(std::string* error, std::string msg) {
    if (error) *error = std::move(msg);
    return false;
}

// Splits builtin argument tokens ("c c f" -> {"c","c","f"}).
std::vector<std::string_view> SplitTokens(std::string_view s) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && s[i] == ' ') ++i;
        size_t j = i;
        while (j < s.size() && s[j] != ' ') ++j;
        if (j > i) out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

} // namespace

std::string_view BaseTypeName(BaseType b) {
    switch (b) {
    case BaseType::Void: return "void";
    case BaseType::Float: return "float";
    case BaseType::Color: return "color";
    case BaseType::Point: return "point";
    case BaseType::Vector: return "vector";
    case BaseType::Normal: return "normal";
    case BaseType::Matrix: return "matrix";
    case BaseType::String: return "string";
    case BaseType::Bool: return "bool";
    case BaseType::Error: break;
    }
    return "<error>";
}

char BaseTypeCode(BaseType b) {
    switch (b) {
    case BaseType::Void: return 'x';
    case BaseType::Float: return 'f';
    case BaseType::Color: return 'c';
    case BaseType::Point: return 'p';
    case BaseType::Vector: return 'v';
    case BaseType::Normal: return 'n';
    case BaseType::Matrix: return 'm';
    case BaseType::String: return 's';
    case BaseType::Bool: return 'b';
    case BaseType::Error: break;
    }
    return '?';
}

BaseType BaseTypeFromCode(char c) {
    switch (c) {
    case 'x': return BaseType::Void;
    case 'f': return BaseType::Float;
    case 'c': return BaseType::Color;
    case 'p': return BaseType::Point;
    case 'v': return BaseType::Vector;
    case 'n': return BaseType::Normal;
    case 'm': return BaseType::Matrix;
    case 's': return BaseType::String;
    case 'b': return BaseType::Bool;
    default: return BaseType::Error;
    }
}

std::string Type::Name() const {
    std::string s(BaseTypeName(base));
    if (arrayLen > 0) s += "[" + std::to_string(arrayLen) + "]";
    else if (arrayLen < 0) s += "[]";
    return s;
}

bool BuiltinImpliesVarying(const BuiltinRef& b) {
    // Renderer extensions that answer per point (rayinfo, raylevel,
    // isshadowray and isindirectray describe the ray of the whole grid).
    static const char* const names[] = {"random", "ambient", "diffuse", "specular", "phong",
                                        "trace", "surface", "displacement", "atmosphere", "incident",
                                        "opposite", "lightsource", "occlusion", "indirectdiffuse",
                                        "transmission", "bake3d", "texture3d", "photonmap", "caustic",
                                        "visibility"};
    for (const char* n : names)
        if (b.name == n) return true;
    if (b.name == "texture" && b.args == "s ...") return true; // uses s and t
    return false;
}

const OpcodeInfo& GetOpcodeInfo(Opcode op) {
    size_t i = size_t(op);
    if (i >= kOpcodeInfo.size()) i = 0;
    return kOpcodeInfo[i];
}

bool OpcodeFromName(std::string_view name, Opcode& op) {
    for (size_t i = 0; i < kOpcodeInfo.size(); ++i)
        if (kOpcodeInfo[i].name == name) {
            op = Opcode(i);
            return true;
        }
    return false;
}

namespace {
constexpr bool kCompileHint = true;
constexpr bool kRunHint = false;
constexpr std::array<HintKindInfo, 0
#define HINT(name, source, title, change) +1
#include "slvm/hints.def"
#undef HINT
                     >
    kHintKindInfo = {{
#define HINT(name, source, title, change) {#name, source == kCompileHint, title, change},
#define compile kCompileHint
#define run kRunHint
#include "slvm/hints.def"
#undef run
#undef compile
#undef HINT
    }};
} // namespace

const HintKindInfo& GetHintKindInfo(HintKind kind) {
    size_t i = size_t(kind);
    if (i >= kHintKindInfo.size()) i = 0;
    return kHintKindInfo[i];
}

bool HintKindFromName(std::string_view name, HintKind& kind) {
    for (size_t i = 0; i < kHintKindInfo.size(); ++i)
        if (kHintKindInfo[i].name == name) {
            kind = HintKind(i);
            return true;
        }
    return false;
}

std::string_view ShaderTypeName(ShaderType t) { return kShaderTypeNames[size_t(t) % kShaderTypeNames.size()]; }

bool ShaderTypeFromName(std::string_view name, ShaderType& t) {
    for (size_t i = 0; i < kShaderTypeNames.size(); ++i)
        if (kShaderTypeNames[i] == name) {
            t = ShaderType(i);
            return true;
        }
    return false;
}

std::string_view RegisterKindName(RegisterKind k) {
    switch (k) {
    case RegisterKind::Constant: return "const";
    case RegisterKind::Global: return "global";
    case RegisterKind::Parameter: return "param";
    case RegisterKind::Local: return "local";
    case RegisterKind::Temporary: return "temp";
    }
    return "temp";
}

bool BuiltinArgIsOutput(const BuiltinRef& b, size_t i) {
    auto toks = SplitTokens(b.args);
    if (i < toks.size()) return !toks[i].empty() && toks[i][0] == 'o';
    return false;
}

bool Program::Link(std::string* error) {
    struct Open {
        Opcode op;
        int32_t index;
        int32_t middle; // else or loopnext
    };
    std::vector<Open> stack;
    for (auto& ins : code) ins.match = -1;
    auto closeTo = [&](int32_t pos, Opcode opener, Opcode closer) -> bool {
        if (stack.empty() || stack.back().op != opener)
            return Fail(error, "instruction " + std::to_string(pos) + ": " +
                                   std::string(GetOpcodeInfo(closer).name) + " without " +
                                   std::string(GetOpcodeInfo(opener).name));
        Open o = stack.back();
        stack.pop_back();
        code[size_t(o.index)].match = pos;
        code[size_t(pos)].match = o.index;
        if (o.middle >= 0) code[size_t(o.middle)].match = pos;
        return true;
    };
    std::vector<std::vector<int32_t>> pendingJumps; // per open loop: break/continue/looptest indices
    for (int32_t pos = 0; pos < int32_t(code.size()); ++pos) {
        Instruction& ins = code[size_t(pos)];
        switch (ins.op) {
        case Opcode::if_: stack.push_back({ins.op, pos, -1}); break;
        case Opcode::else_:
            if (stack.empty() || stack.back().op != Opcode::if_ || stack.back().middle >= 0)
                return Fail(error, "instruction " + std::to_string(pos) + ": else without if");
            code[size_t(stack.back().index)].match = pos;
            stack.back().middle = pos;
            break;
        case Opcode::endif_: {
            if (stack.empty() || stack.back().op != Opcode::if_)
                return Fail(error, "instruction " + std::to_string(pos) + ": endif without if");
            Open o = stack.back();
            stack.pop_back();
            if (o.middle < 0) code[size_t(o.index)].match = pos;
            else code[size_t(o.middle)].match = pos;
            ins.match = o.index;
            break;
        }
        case Opcode::loop_:
            stack.push_back({ins.op, pos, -1});
            pendingJumps.emplace_back();
            break;
        case Opcode::looptest_:
        case Opcode::loopnext_:
            if (stack.empty() || stack.back().op != Opcode::loop_)
                return Fail(error, "instruction " + std::to_string(pos) + ": loop part outside a loop");
            if (ins.op == Opcode::loopnext_) {
                if (stack.back().middle >= 0)
                    return Fail(error, "instruction " + std::to_string(pos) + ": second loopnext");
                stack.back().middle = pos;
            } else {
                pendingJumps.back().push_back(pos);
            }
            break;
        case Opcode::break_:
        case Opcode::continue_: {
            if (ins.args.size() != 1 || ins.args[0] < 1 || size_t(ins.args[0]) > pendingJumps.size())
                return Fail(error, "instruction " + std::to_string(pos) + ": bad loop depth");
            pendingJumps[pendingJumps.size() - size_t(ins.args[0])].push_back(pos);
            break;
        }
        case Opcode::endloop_: {
            if (stack.empty() || stack.back().op != Opcode::loop_)
                return Fail(error, "instruction " + std::to_string(pos) + ": endloop without loop");
            Open o = stack.back();
            stack.pop_back();
            code[size_t(o.index)].match = pos;
            ins.match = o.index;
            if (o.middle >= 0) code[size_t(o.middle)].match = pos;
            int32_t continueTarget = o.middle >= 0 ? o.middle : pos;
            for (int32_t j : pendingJumps.back())
                code[size_t(j)].match = code[size_t(j)].op == Opcode::continue_ ? continueTarget : pos;
            pendingJumps.pop_back();
            break;
        }
        case Opcode::fnbegin_: stack.push_back({ins.op, pos, -1}); break;
        case Opcode::fnreturn_: {
            bool found = false;
            for (auto& s : stack) found |= s.op == Opcode::fnbegin_;
            if (!found) return Fail(error, "instruction " + std::to_string(pos) + ": fnreturn outside a function");
            break;
        }
        case Opcode::fnend_:
            if (!closeTo(pos, Opcode::fnbegin_, ins.op)) return false;
            break;
        case Opcode::illuminance_:
        case Opcode::illuminate_:
        case Opcode::solar_: stack.push_back({ins.op, pos, -1}); break;
        case Opcode::endilluminance_:
            if (!closeTo(pos, Opcode::illuminance_, ins.op)) return false;
            break;
        case Opcode::endilluminate_:
            if (!closeTo(pos, Opcode::illuminate_, ins.op)) return false;
            break;
        case Opcode::endsolar_:
            if (!closeTo(pos, Opcode::solar_, ins.op)) return false;
            break;
        default: break;
        }
    }
    if (!stack.empty()) return Fail(error, "unterminated " + std::string(GetOpcodeInfo(stack.back().op).name));
    // fnreturn jumps to the innermost enclosing fnend.
    std::vector<int32_t> fnStack;
    for (int32_t pos = 0; pos < int32_t(code.size()); ++pos) {
        Instruction& ins = code[size_t(pos)];
        if (ins.op == Opcode::fnbegin_) fnStack.push_back(ins.match);
        else if (ins.op == Opcode::fnend_ && !fnStack.empty()) fnStack.pop_back();
        else if (ins.op == Opcode::fnreturn_ && !fnStack.empty()) ins.match = fnStack.back();
    }
    return true;
}

bool Program::Verify(std::string* error) {
    auto validReg = [&](int32_t r) { return r >= 0 && size_t(r) < registers.size(); };
    for (size_t i = 0; i < registers.size(); ++i) {
        const Register& r = registers[i];
        if (r.type.base == BaseType::Error || r.type.base == BaseType::Void || r.type.arrayLen < 0 ||
            r.type.arrayLen > (1 << 20))
            return Fail(error, "register " + std::to_string(i) + ": bad type");
        size_t n = size_t(r.type.arrayLen > 0 ? r.type.arrayLen : 1);
        bool hasValue = !r.value.floats.empty() || !r.value.strings.empty();
        if (r.kind == RegisterKind::Constant || hasValue) {
            if (r.type.base == BaseType::String) {
                if (r.value.strings.size() != n || !r.value.floats.empty())
                    return Fail(error, "register " + std::to_string(i) + ": bad string value");
            } else if (r.type.base == BaseType::Bool) {
                if (r.value.floats.size() != n || !r.value.strings.empty())
                    return Fail(error, "register " + std::to_string(i) + ": bad bool value");
            } else if (r.value.floats.size() != n * size_t(r.type.Components()) || !r.value.strings.empty()) {
                return Fail(error, "register " + std::to_string(i) + ": bad value size");
            }
        }
    }
    if (bodyBegin < 0 || size_t(bodyBegin) > code.size()) return Fail(error, "bad body start");
    for (const Parameter& p : parameters) {
        if (!validReg(p.reg) || registers[size_t(p.reg)].kind != RegisterKind::Parameter)
            return Fail(error, "bad parameter register");
        if (p.initBegin < 0 || p.initEnd < p.initBegin || p.initEnd > bodyBegin)
            return Fail(error, "bad parameter init range");
    }
    for (size_t pos = 0; pos < code.size(); ++pos) {
        const Instruction& ins = code[pos];
        if (size_t(ins.op) >= size_t(Opcode::Count_)) return Fail(error, "bad opcode");
        std::string_view sig = GetOpcodeInfo(ins.op).operands;
        bool variadic = !sig.empty() && sig.back() == '*';
        size_t fixed = variadic ? sig.size() - 1 : sig.size();
        if (variadic ? ins.args.size() < fixed - 1 : ins.args.size() != fixed)
            return Fail(error, "instruction " + std::to_string(pos) + ": wrong operand count");
        if (ins.file < 0 || (ins.file > 0 && size_t(ins.file) >= files.size()))
            return Fail(error, "instruction " + std::to_string(pos) + ": bad file index");
        for (size_t k = 0; k < ins.args.size(); ++k) {
            int32_t a = ins.args[k];
            char kind = OperandKind(sig, k);
            bool ok = true;
            switch (kind) {
            case 'd': case 's': case 'u': ok = validReg(a); break;
            case 'c': ok = validReg(a) && registers[size_t(a)].type == Type(BaseType::Bool); break;
            case 'D': case 'o': ok = a == -1 || validReg(a); break;
            case 'a': ok = validReg(a); break;
            case 'b': ok = a >= 0 && size_t(a) < builtins.size(); break;
            case 'i': ok = a >= 1 && a < (1 << 16); break;
            default: break;
            }
            if (!ok) return Fail(error, "instruction " + std::to_string(pos) + ": bad operand " + std::to_string(k));
        }
    }
    for (size_t pos = 0; pos < code.size(); ++pos)
        if (!CheckTypes(code[pos]))
            return Fail(error, "instruction " + std::to_string(pos) + " (" +
                                   std::string(GetOpcodeInfo(code[pos].op).name) + "): operand types do not fit");
    for (const CodeHint& h : hints) {
        bool ok = size_t(h.kind) < kHintKindInfo.size() &&
                  (h.anchor == -1 || (h.anchor >= 0 && size_t(h.anchor) < code.size()));
        for (int32_t pc : h.pcs) ok = ok && pc >= 0 && size_t(pc) < code.size();
        if (!ok) return Fail(error, "bad hint");
    }
    return Link(error);
}

bool Program::CheckTypes(const Instruction& ins) const {
    auto t = [&](size_t k) -> Type {
        int32_t r = ins.args[k];
        return r >= 0 ? registers[size_t(r)].type : Type(BaseType::Error);
    };
    auto absent = [&](size_t k) { return ins.args[k] < 0; };
    auto isFloat = [](Type x) { return x == Type(BaseType::Float); };
    auto isBool = [](Type x) { return x == Type(BaseType::Bool); };
    // Same layout: equal, or point-like with point-like of the same length.
    auto same = [](Type a, Type b) {
        if (a == b) return true;
        return a.arrayLen == b.arrayLen && Type(a.base).IsPointLike() && Type(b.base).IsPointLike();
    };
    switch (ins.op) {
    case Opcode::mov_: return same(t(0), t(1)) || (t(0).IsTriple() && t(1).IsTriple());
    case Opcode::promote_: return isFloat(t(1)) && (t(0).IsTriple() || t(0).Is(BaseType::Matrix));
    case Opcode::neg_: return same(t(0), t(1)) && t(0).IsNumeric();
    case Opcode::add_: case Opcode::sub_:
        return same(t(0), t(1)) && same(t(0), t(2)) && (isFloat(t(0)) || t(0).IsTriple());
    case Opcode::mul_: case Opcode::div_: return same(t(0), t(1)) && same(t(0), t(2)) && t(0).IsNumeric();
    case Opcode::dot_: return isFloat(t(0)) && t(1).IsTriple() && t(2).IsTriple();
    case Opcode::cross_: return t(0).IsTriple() && t(1).IsTriple() && t(2).IsTriple();
    case Opcode::eq_: case Opcode::ne_:
        return isBool(t(0)) && same(t(1), t(2)) && !t(1).IsArray() && !isBool(t(1));
    case Opcode::lt_: case Opcode::le_: case Opcode::gt_: case Opcode::ge_:
        return isBool(t(0)) && isFloat(t(1)) && isFloat(t(2));
    case Opcode::and_: case Opcode::or_: return isBool(t(0)) && isBool(t(1)) && isBool(t(2));
    case Opcode::not_: return isBool(t(0)) && isBool(t(1));
    case Opcode::aref_: return t(1).IsArray() && isFloat(t(2)) && same(t(0), t(1).Element());
    case Opcode::aset_: return t(0).IsArray() && isFloat(t(1)) && same(t(2), t(0).Element());
    case Opcode::triple_: return t(0).IsTriple() && isFloat(t(1)) && isFloat(t(2)) && isFloat(t(3));
    case Opcode::matrix16_:
        for (size_t k = 1; k < 17; ++k)
            if (!isFloat(t(k))) return false;
        return t(0).Is(BaseType::Matrix);
    case Opcode::fromspace_:
        return t(1).Is(BaseType::String) && same(t(0), t(2)) && (t(0).IsTriple() || t(0).Is(BaseType::Matrix));
    case Opcode::illuminance_:
        return (absent(0) || t(0).Is(BaseType::String)) && (absent(1) || t(1).IsPointLike()) &&
               (absent(2) || t(2).IsPointLike()) && (absent(3) || isFloat(t(3)));
    case Opcode::illuminate_:
        return t(0).IsPointLike() && (absent(1) || t(1).IsPointLike()) && (absent(2) || isFloat(t(2)));
    case Opcode::solar_: return (absent(0) || t(0).IsPointLike()) && (absent(1) || isFloat(t(1)));
    default: return true;
    }
}

int Program::FindParameter(std::string_view paramName) const {
    for (size_t i = 0; i < parameters.size(); ++i)
        if (registers[size_t(parameters[i].reg)].name == paramName) return int(i);
    return -1;
}

std::string Program::Disassemble() const {
    std::ostringstream out;
    auto regName = [&](int32_t r) -> std::string {
        if (r < 0) return "-";
        if (size_t(r) >= registers.size()) return "r?" + std::to_string(r);
        const Register& reg = registers[size_t(r)];
        std::string s = "r" + std::to_string(r);
        if (!reg.name.empty()) s += "(" + reg.name + ")";
        else if (reg.kind == RegisterKind::Constant) {
            if (!reg.value.strings.empty()) s += "(\"" + reg.value.strings[0] + "\")";
            else if (!reg.value.floats.empty()) {
                std::ostringstream v;
                v << reg.value.floats[0];
                s += "(" + v.str() + (reg.value.floats.size() > 1 ? ",..." : "") + ")";
            }
        }
        return s;
    };
    out << ShaderTypeName(type) << " " << name << "\n";
    for (size_t i = 0; i < registers.size(); ++i) {
        const Register& r = registers[i];
        out << "  r" << i << ": " << RegisterKindName(r.kind) << " " << (r.varying ? "varying " : "uniform ")
            << r.type.Name() << " " << r.name << (r.output ? " output" : "") << "\n";
    }
    int depth = 0;
    for (size_t pos = 0; pos < code.size(); ++pos) {
        const Instruction& ins = code[pos];
        if (int(pos) == bodyBegin) out << "body:\n";
        switch (ins.op) {
        case Opcode::else_: case Opcode::endif_: case Opcode::endloop_: case Opcode::fnend_:
        case Opcode::endilluminance_: case Opcode::endilluminate_: case Opcode::endsolar_:
        case Opcode::looptest_: case Opcode::loopnext_:
            --depth;
            break;
        default: break;
        }
        out << "  " << pos << ":" << std::string(size_t(depth < 0 ? 0 : depth) * 2 + 1, ' ')
            << GetOpcodeInfo(ins.op).name;
        std::string_view sig = GetOpcodeInfo(ins.op).operands;
        for (size_t k = 0; k < ins.args.size(); ++k) {
            char kind = OperandKind(sig, k);
            if (kind == 'i') out << " " << ins.args[k];
            else if (kind == 'b' && ins.args[k] >= 0 && size_t(ins.args[k]) < builtins.size())
                out << " " << builtins[size_t(ins.args[k])].name << "(" << builtins[size_t(ins.args[k])].args << ")";
            else out << " " << regName(ins.args[k]);
        }
        out << "    ; line " << ins.line << "\n";
        switch (ins.op) {
        case Opcode::if_: case Opcode::else_: case Opcode::loop_: case Opcode::fnbegin_:
        case Opcode::illuminance_: case Opcode::illuminate_: case Opcode::solar_:
        case Opcode::looptest_: case Opcode::loopnext_:
            ++depth;
            break;
        default: break;
        }
    }
    return out.str();
}

} // namespace slvm
