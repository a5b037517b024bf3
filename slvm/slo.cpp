#include "slvm/slo.h"

#include <charconv>
#include <fstream>
#include <sstream>

namespace slvm {

namespace {

std::string Quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        default:
            if ((unsigned char)c < 32 || c == 127) {
                const char* hex = "0123456789abcdef";
                out += "\\x";
                out += hex[(unsigned char)c >> 4];
                out += hex[(unsigned char)c & 15];
            } else {
                out += c;
            }
        }
    }
    return out + "\"";
}

std::string FloatText(float f) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, f);
    return std::string(buf, r.ptr);
}

std::string TypeText(Type t) {
    std::string s(1, BaseTypeCode(t.base));
    if (t.arrayLen > 0) s += "[" + std::to_string(t.arrayLen) + "]";
    return s;
}

// Splits .slo text into whitespace-separated words and quoted strings, line by line.
class Reader {
public:
    explicit Reader(const std::string& text) : s_(text) {}

    bool Word(std::string& w) {
        SkipSpace();
        if (pos_ >= s_.size()) return false;
        if (s_[pos_] == '"') return QuotedString(w);
        size_t b = pos_;
        while (pos_ < s_.size() && !IsSpace(s_[pos_])) ++pos_;
        w = s_.substr(b, pos_ - b);
        return true;
    }
    bool Expect(const char* keyword) {
        std::string w;
        if (!Word(w) || w != keyword) return Fail(std::string("expected '") + keyword + "'");
        return true;
    }
    bool Int(int64_t& v, int64_t lo, int64_t hi) {
        std::string w;
        if (!Word(w)) return Fail("expected a number");
        auto r = std::from_chars(w.data(), w.data() + w.size(), v);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size() || v < lo || v > hi)
            return Fail("bad number '" + w + "'");
        return true;
    }
    bool Float(float& v) {
        std::string w;
        if (!Word(w)) return Fail("expected a float");
        auto r = std::from_chars(w.data(), w.data() + w.size(), v);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size()) return Fail("bad float '" + w + "'");
        return true;
    }
    bool String(std::string& v) {
        SkipSpace();
        if (pos_ >= s_.size() || s_[pos_] != '"') return Fail("expected a quoted string");
        return QuotedString(v);
    }
    /// True when the next word is a quoted string (an optional field).
    bool AtString() {
        SkipSpace();
        return pos_ < s_.size() && s_[pos_] == '"';
    }
    bool Fail(std::string msg) {
        if (error_.empty()) error_ = "line " + std::to_string(line_) + ": " + msg;
        return false;
    }
    const std::string& Error() const { return error_; }

private:
    static bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    void SkipSpace() {
        while (pos_ < s_.size()) {
            if (s_[pos_] == '#') { // comment to end of line
                while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
                continue;
            }
            if (!IsSpace(s_[pos_])) break;
            if (s_[pos_] == '\n') ++line_;
            ++pos_;
        }
    }
    bool QuotedString(std::string& w) {
        ++pos_;
        w.clear();
        while (pos_ < s_.size() && s_[pos_] != '"') {
            char c = s_[pos_++];
            if (c == '\n') return Fail("newline in string");
            if (c != '\\') {
                w += c;
                continue;
            }
            if (pos_ >= s_.size()) break;
            char e = s_[pos_++];
            switch (e) {
            case 'n': w += '\n'; break;
            case 't': w += '\t'; break;
            case 'r': w += '\r'; break;
            case 'x': {
                if (pos_ + 2 > s_.size()) return Fail("bad escape");
                int v = 0;
                for (int k = 0; k < 2; ++k) {
                    char h = s_[pos_++];
                    int d = (h >= '0' && h <= '9') ? h - '0' : (h >= 'a' && h <= 'f') ? h - 'a' + 10 : -1;
                    if (d < 0) return Fail("bad escape");
                    v = v * 16 + d;
                }
                w += char(v);
                break;
            }
            default: w += e; break;
            }
        }
        if (pos_ >= s_.size()) return Fail("unterminated string");
        ++pos_;
        return true;
    }

    const std::string& s_;
    size_t pos_ = 0;
    int line_ = 1;
    std::string error_;
};

bool ParseType(const std::string& w, Type& t) {
    if (w.empty()) return false;
    t.base = BaseTypeFromCode(w[0]);
    t.arrayLen = 0;
    if (t.base == BaseType::Error || t.base == BaseType::Void) return false;
    if (w.size() == 1) return true;
    if (w[1] != '[' || w.back() != ']') return false;
    int64_t len = 0;
    auto r = std::from_chars(w.data() + 2, w.data() + w.size() - 1, len);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size() - 1 || len < 1 || len > (1 << 20)) return false;
    t.arrayLen = int(len);
    return true;
}

constexpr int64_t kMaxCount = 1 << 22;

} // namespace

std::string WriteSlo(const Program& prog) {
    std::ostringstream o;
    o << "SLO " << Program::kFormatVersion << "\n";
    o << "shader " << ShaderTypeName(prog.type) << " " << Quote(prog.name) << "\n";
    o << "derivatives " << (prog.needsDerivatives ? 1 : 0) << "\n";
    o << "files " << prog.files.size() << "\n";
    for (const auto& f : prog.files) o << "  " << Quote(f) << "\n";
    o << "globals_read " << prog.globalsRead.size();
    for (const auto& g : prog.globalsRead) o << " " << g;
    o << "\nglobals_written " << prog.globalsWritten.size();
    for (const auto& g : prog.globalsWritten) o << " " << g;
    o << "\nregisters " << prog.registers.size() << "\n";
    for (size_t i = 0; i < prog.registers.size(); ++i) {
        const Register& r = prog.registers[i];
        o << "  " << RegisterKindName(r.kind) << " " << (r.varying ? "varying" : "uniform") << " " << TypeText(r.type)
          << " " << (r.output ? "output" : "-") << " " << Quote(r.name);
        if (!r.value.strings.empty()) {
            o << " s " << r.value.strings.size();
            for (const auto& s : r.value.strings) o << " " << Quote(s);
        } else if (!r.value.floats.empty()) {
            o << " f " << r.value.floats.size();
            for (float f : r.value.floats) o << " " << FloatText(f);
        } else {
            o << " none";
        }
        o << "   # r" << i << "\n";
    }
    o << "builtins " << prog.builtins.size() << "\n";
    for (const auto& b : prog.builtins)
        o << "  " << Quote(b.name) << " " << Quote(b.ret) << " " << Quote(b.args) << " " << Quote(b.flags) << "\n";
    o << "parameters " << prog.parameters.size() << "\n";
    for (const auto& p : prog.parameters) {
        o << "  " << p.reg << " " << p.initBegin << " " << p.initEnd;
        if (!p.source.empty()) o << " " << Quote(p.source);
        o << "\n";
    }
    o << "body " << prog.bodyBegin << "\n";
    o << "code " << prog.code.size() << "\n";
    for (size_t i = 0; i < prog.code.size(); ++i) {
        const Instruction& ins = prog.code[i];
        o << "  " << GetOpcodeInfo(ins.op).name << " " << ins.file << ":" << ins.line << ":" << ins.col << " "
          << ins.args.size();
        for (int32_t a : ins.args) o << " " << a;
        o << "   # " << i << "\n";
    }
    if (!prog.hints.empty()) {
        o << "hints " << prog.hints.size() << "\n";
        for (const CodeHint& h : prog.hints) {
            o << "  " << GetHintKindInfo(h.kind).name << " " << h.file << ":" << h.line << ":" << h.col << " "
              << Quote(h.subject) << " " << h.anchor << " " << h.pcs.size();
            for (int32_t pc : h.pcs) o << " " << pc;
            o << "\n";
        }
    }
    o << "end\n";
    return o.str();
}

bool ReadSlo(const std::string& text, Program& prog, std::string* error) {
    Reader in(text);
    Program p;
    int64_t n = 0;
    std::string w;
    auto fail = [&]() {
        if (error) *error = in.Error().empty() ? "malformed .slo" : in.Error();
        return false;
    };
    if (!in.Expect("SLO") || !in.Int(n, 0, 1 << 20)) return fail();
    if (n != Program::kFormatVersion) {
        in.Fail("unsupported .slo version " + std::to_string(n) + " (this build reads version " +
                std::to_string(Program::kFormatVersion) + ")");
        return fail();
    }
    if (!in.Expect("shader") || !in.Word(w)) return fail();
    if (!ShaderTypeFromName(w, p.type)) {
        in.Fail("unknown shader type '" + w + "'");
        return fail();
    }
    if (!in.String(p.name)) return fail();
    if (!in.Expect("derivatives") || !in.Int(n, 0, 1)) return fail();
    p.needsDerivatives = n != 0;
    if (!in.Expect("files") || !in.Int(n, 0, kMaxCount)) return fail();
    p.files.resize(size_t(n));
    for (auto& f : p.files)
        if (!in.String(f)) return fail();
    for (auto* list : {&p.globalsRead, &p.globalsWritten}) {
        if (!in.Expect(list == &p.globalsRead ? "globals_read" : "globals_written") || !in.Int(n, 0, 1000)) return fail();
        list->resize(size_t(n));
        for (auto& g : *list)
            if (!in.Word(g)) return fail();
    }
    if (!in.Expect("registers") || !in.Int(n, 0, kMaxCount)) return fail();
    p.registers.resize(size_t(n));
    for (Register& r : p.registers) {
        std::string kind, storage, type, output;
        if (!in.Word(kind) || !in.Word(storage) || !in.Word(type) || !in.Word(output) || !in.String(r.name))
            return fail();
        bool kindOk = false;
        for (RegisterKind k : {RegisterKind::Constant, RegisterKind::Global, RegisterKind::Parameter,
                               RegisterKind::Local, RegisterKind::Temporary})
            if (RegisterKindName(k) == kind) {
                r.kind = k;
                kindOk = true;
            }
        if (!kindOk || (storage != "uniform" && storage != "varying") || (output != "output" && output != "-") ||
            !ParseType(type, r.type)) {
            in.Fail("bad register description");
            return fail();
        }
        r.varying = storage == "varying";
        r.output = output == "output";
        std::string vk;
        if (!in.Word(vk)) return fail();
        if (vk == "f") {
            if (!in.Int(n, 1, kMaxCount)) return fail();
            r.value.floats.resize(size_t(n));
            for (float& f : r.value.floats)
                if (!in.Float(f)) return fail();
        } else if (vk == "s") {
            if (!in.Int(n, 1, kMaxCount)) return fail();
            r.value.strings.resize(size_t(n));
            for (auto& s : r.value.strings)
                if (!in.String(s)) return fail();
        } else if (vk != "none") {
            in.Fail("bad register value");
            return fail();
        }
    }
    if (!in.Expect("builtins") || !in.Int(n, 0, kMaxCount)) return fail();
    p.builtins.resize(size_t(n));
    for (auto& b : p.builtins)
        if (!in.String(b.name) || !in.String(b.ret) || !in.String(b.args) || !in.String(b.flags)) return fail();
    if (!in.Expect("parameters") || !in.Int(n, 0, kMaxCount)) return fail();
    p.parameters.resize(size_t(n));
    for (auto& par : p.parameters) {
        int64_t a, b, c;
        if (!in.Int(a, 0, kMaxCount) || !in.Int(b, 0, kMaxCount) || !in.Int(c, 0, kMaxCount)) return fail();
        par.reg = int32_t(a);
        par.initBegin = int32_t(b);
        par.initEnd = int32_t(c);
        if (in.AtString() && !in.String(par.source)) return fail();
    }
    if (!in.Expect("body") || !in.Int(n, 0, kMaxCount)) return fail();
    p.bodyBegin = int32_t(n);
    if (!in.Expect("code") || !in.Int(n, 0, kMaxCount)) return fail();
    p.code.resize(size_t(n));
    for (Instruction& ins : p.code) {
        std::string op, where;
        if (!in.Word(op) || !in.Word(where)) return fail();
        if (!OpcodeFromName(op, ins.op)) {
            in.Fail("unknown opcode '" + op + "'");
            return fail();
        }
        int fileNo = 0, line = 0, col = 0;
        if (std::sscanf(where.c_str(), "%d:%d:%d", &fileNo, &line, &col) != 3) {
            in.Fail("bad source position '" + where + "'");
            return fail();
        }
        ins.file = fileNo;
        ins.line = line;
        ins.col = col;
        int64_t count = 0;
        if (!in.Int(count, 0, 1 << 16)) return fail();
        ins.args.resize(size_t(count));
        for (auto& a : ins.args) {
            int64_t v;
            if (!in.Int(v, -1, kMaxCount)) return fail();
            a = int32_t(v);
        }
    }
    std::string section;
    if (!in.Word(section)) return in.Fail("expected 'end'"), fail();
    if (section == "hints") {
        if (!in.Int(n, 0, kMaxCount)) return fail();
        p.hints.resize(size_t(n));
        for (CodeHint& h : p.hints) {
            std::string kind, where;
            int64_t anchor = 0, count = 0;
            if (!in.Word(kind) || !in.Word(where) || !in.String(h.subject) || !in.Int(anchor, -1, kMaxCount) ||
                !in.Int(count, 0, kMaxCount))
                return fail();
            if (!HintKindFromName(kind, h.kind)) {
                in.Fail("unknown hint kind '" + kind + "'");
                return fail();
            }
            if (std::sscanf(where.c_str(), "%d:%d:%d", &h.file, &h.line, &h.col) != 3) {
                in.Fail("bad source position '" + where + "'");
                return fail();
            }
            h.anchor = int32_t(anchor);
            h.pcs.resize(size_t(count));
            for (auto& pc : h.pcs) {
                int64_t v;
                if (!in.Int(v, 0, kMaxCount)) return fail();
                pc = int32_t(v);
            }
        }
        if (!in.Word(section)) return in.Fail("expected 'end'"), fail();
    }
    if (section != "end") return in.Fail("expected 'end'"), fail();
    std::string verifyError;
    if (!p.Verify(&verifyError)) {
        if (error) *error = "invalid program: " + verifyError;
        return false;
    }
    prog = std::move(p);
    return true;
}

bool SaveSlo(const Program& prog, const std::string& path, std::string* error) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) {
        if (error) *error = "cannot write '" + path + "'";
        return false;
    }
    f << WriteSlo(prog);
    f.close();
    if (!f) {
        if (error) *error = "error writing '" + path + "'";
        return false;
    }
    return true;
}

bool LoadSlo(const std::string& path, Program& prog, std::string* error) {
    std::ifstream f(path, std::ios::binary);
    if (!f) {
        if (error) *error = "cannot read '" + path + "'";
        return false;
    }
    std::ostringstream s;
    s << f.rdbuf();
    return ReadSlo(s.str(), prog, error);
}

} // namespace slvm
