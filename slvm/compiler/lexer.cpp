#include "slvm/compiler/lexer.h"

#include <cstdlib>
#include <unordered_map>

namespace slvm::compiler {

namespace {

const std::unordered_map<std::string_view, Tok>& Keywords() {
    static const std::unordered_map<std::string_view, Tok> k = {
        {"surface", Tok::KwSurface}, {"displacement", Tok::KwDisplacement}, {"light", Tok::KwLight},
        {"volume", Tok::KwVolume}, {"imager", Tok::KwImager}, {"float", Tok::KwFloat}, {"color", Tok::KwColor},
        {"point", Tok::KwPoint}, {"vector", Tok::KwVector}, {"normal", Tok::KwNormal},
        {"matrix", Tok::KwMatrix}, {"string", Tok::KwString}, {"void", Tok::KwVoid},
        {"uniform", Tok::KwUniform}, {"varying", Tok::KwVarying}, {"output", Tok::KwOutput},
        {"extern", Tok::KwExtern}, {"if", Tok::KwIf}, {"else", Tok::KwElse}, {"while", Tok::KwWhile},
        {"for", Tok::KwFor}, {"break", Tok::KwBreak}, {"continue", Tok::KwContinue},
        {"return", Tok::KwReturn}, {"illuminance", Tok::KwIlluminance}, {"illuminate", Tok::KwIlluminate},
        {"solar", Tok::KwSolar},
    };
    return k;
}

bool IsIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
public:
    Lexer(const std::string& text, int file, Diagnostics& diags) : s_(text), file_(file), diags_(diags) {}

    std::vector<Token> Run() {
        std::vector<Token> out;
        StartLine();
        while (true) {
            SkipSpaceAndComments();
            if (pos_ >= s_.size()) break;
            Token t = Next();
            t.end = Here();
            if (t.kind != Tok::Error) out.push_back(std::move(t));
        }
        Token end;
        end.kind = Tok::End;
        end.loc = {file_, line_, int(pos_ - lineStart_) + 1};
        out.push_back(end);
        return out;
    }

private:
    SourceLoc Here() const { return {file_, line_, int(pos_ - lineStart_) + 1}; }
    char Peek(size_t k = 0) const { return pos_ + k < s_.size() ? s_[pos_ + k] : '\0'; }

    // Called at the beginning of each physical line: handles #line markers
    // and records the line's text.
    void StartLine() {
        while (pos_ < s_.size()) {
            lineStart_ = pos_;
            size_t p = pos_;
            while (p < s_.size() && (s_[p] == ' ' || s_[p] == '\t')) ++p;
            if (p < s_.size() && s_[p] == '#') {
                size_t eol = s_.find('\n', p);
                if (eol == std::string::npos) eol = s_.size();
                Directive(s_.substr(p + 1, eol - p - 1));
                pos_ = eol < s_.size() ? eol + 1 : eol;
                continue;
            }
            size_t eol = s_.find('\n', pos_);
            if (eol == std::string::npos) eol = s_.size();
            std::string text = s_.substr(pos_, eol - pos_);
            if (!text.empty() && text.back() == '\r') text.pop_back();
            diags_.SetLineText(file_, line_, std::move(text));
            return;
        }
        lineStart_ = pos_;
    }

    void Directive(const std::string& d) {
        size_t i = 0;
        while (i < d.size() && (d[i] == ' ' || d[i] == '\t')) ++i;
        if (d.compare(i, 4, "line") == 0) i += 4;
        else if (d.compare(i, 6, "pragma") == 0) { ++line_; return; }
        while (i < d.size() && (d[i] == ' ' || d[i] == '\t')) ++i;
        if (i >= d.size() || !IsDigit(d[i])) {
            if (i < d.size()) diags_.Error({file_, line_, 1}, "unexpected preprocessor directive '#" + d + "'");
            ++line_;
            return;
        }
        long n = std::strtol(d.c_str() + i, nullptr, 10);
        while (i < d.size() && IsDigit(d[i])) ++i;
        while (i < d.size() && (d[i] == ' ' || d[i] == '\t')) ++i;
        if (i < d.size() && d[i] == '"') {
            size_t close = d.find('"', i + 1);
            if (close != std::string::npos) file_ = diags_.AddFile(d.substr(i + 1, close - i - 1));
        }
        line_ = int(n < 1 ? 1 : (n > 100000000 ? 100000000 : n));
    }

    void NewLine() {
        ++pos_;
        ++line_;
        StartLine();
    }

    void SkipSpaceAndComments() {
        while (pos_ < s_.size()) {
            char c = s_[pos_];
            if (c == '\n') NewLine();
            else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') ++pos_;
            else if (c == '/' && Peek(1) == '/') {
                while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
            } else if (c == '/' && Peek(1) == '*') {
                SourceLoc start = Here();
                pos_ += 2;
                bool closed = false;
                while (pos_ < s_.size()) {
                    if (s_[pos_] == '*' && Peek(1) == '/') {
                        pos_ += 2;
                        closed = true;
                        break;
                    }
                    if (s_[pos_] == '\n') NewLine();
                    else ++pos_;
                }
                if (!closed) diags_.Error(start, "unterminated comment");
            } else {
                break;
            }
        }
    }

    Token Make(Tok k, size_t len, SourceLoc loc) {
        Token t;
        t.kind = k;
        t.text = s_.substr(pos_, len);
        t.loc = loc;
        pos_ += len;
        return t;
    }

    Token Next() {
        SourceLoc loc = Here();
        char c = s_[pos_];
        if (IsIdentStart(c)) {
            size_t e = pos_;
            while (e < s_.size() && (IsIdentStart(s_[e]) || IsDigit(s_[e]))) ++e;
            Token t = Make(Tok::Identifier, e - pos_, loc);
            auto it = Keywords().find(t.text);
            if (it != Keywords().end()) t.kind = it->second;
            return t;
        }
        if (IsDigit(c) || (c == '.' && IsDigit(Peek(1)))) return NumberToken(loc);
        if (c == '"') return StringToken(loc);
        char n = Peek(1);
        switch (c) {
        case '(': return Make(Tok::LParen, 1, loc);
        case ')': return Make(Tok::RParen, 1, loc);
        case '{': return Make(Tok::LBrace, 1, loc);
        case '}': return Make(Tok::RBrace, 1, loc);
        case '[': return Make(Tok::LBracket, 1, loc);
        case ']': return Make(Tok::RBracket, 1, loc);
        case ';': return Make(Tok::Semicolon, 1, loc);
        case ',': return Make(Tok::Comma, 1, loc);
        case '?': return Make(Tok::Question, 1, loc);
        case ':': return Make(Tok::Colon, 1, loc);
        case '.': return Make(Tok::Dot, 1, loc);
        case '~': return Make(Tok::Tilde, 1, loc);
        case '+':
            if (n == '+') return Make(Tok::PlusPlus, 2, loc);
            if (n == '=') return Make(Tok::PlusAssign, 2, loc);
            return Make(Tok::Plus, 1, loc);
        case '-':
            if (n == '-') return Make(Tok::MinusMinus, 2, loc);
            if (n == '=') return Make(Tok::MinusAssign, 2, loc);
            return Make(Tok::Minus, 1, loc);
        case '*': return n == '=' ? Make(Tok::StarAssign, 2, loc) : Make(Tok::Star, 1, loc);
        case '/': return n == '=' ? Make(Tok::SlashAssign, 2, loc) : Make(Tok::Slash, 1, loc);
        case '^': return n == '=' ? Make(Tok::BadAssignOp, 2, loc) : Make(Tok::Caret, 1, loc);
        case '%': return n == '=' ? Make(Tok::BadAssignOp, 2, loc) : Make(Tok::Percent, 1, loc);
        case '=': return n == '=' ? Make(Tok::Eq, 2, loc) : Make(Tok::Assign, 1, loc);
        case '!': return n == '=' ? Make(Tok::Ne, 2, loc) : Make(Tok::Not, 1, loc);
        case '<':
            if (n == '<') return Make(Tok::Shift, 2, loc);
            return n == '=' ? Make(Tok::Le, 2, loc) : Make(Tok::Lt, 1, loc);
        case '>':
            if (n == '>') return Make(Tok::Shift, 2, loc);
            return n == '=' ? Make(Tok::Ge, 2, loc) : Make(Tok::Gt, 1, loc);
        case '&':
            if (n == '&') return Make(Tok::AndAnd, 2, loc);
            return n == '=' ? Make(Tok::BadAssignOp, 2, loc) : Make(Tok::Amp, 1, loc);
        case '|':
            if (n == '|') return Make(Tok::OrOr, 2, loc);
            return n == '=' ? Make(Tok::BadAssignOp, 2, loc) : Make(Tok::Pipe, 1, loc);
        default: break;
        }
        std::string shown = (unsigned char)c >= 32 && (unsigned char)c < 127 ? std::string(1, c)
                                                                             : "\\x" + Hex((unsigned char)c);
        diags_.Error(loc, "unexpected character '" + shown + "'");
        ++pos_;
        Token t;
        t.kind = Tok::Error;
        return t;
    }

    static std::string Hex(unsigned v) {
        const char* d = "0123456789abcdef";
        return std::string{d[(v >> 4) & 15], d[v & 15]};
    }

    Token NumberToken(SourceLoc loc) {
        size_t e = pos_;
        while (e < s_.size() && IsDigit(s_[e])) ++e;
        if (e < s_.size() && s_[e] == '.') {
            ++e;
            while (e < s_.size() && IsDigit(s_[e])) ++e;
        }
        if (e < s_.size() && (s_[e] == 'e' || s_[e] == 'E')) {
            size_t f = e + 1;
            if (f < s_.size() && (s_[f] == '+' || s_[f] == '-')) ++f;
            if (f < s_.size() && IsDigit(s_[f])) {
                while (f < s_.size() && IsDigit(s_[f])) ++f;
                e = f;
            }
        }
        Token t = Make(Tok::Number, e - pos_, loc);
        t.number = std::strtod(t.text.c_str(), nullptr);
        // A C float suffix is harmless; accept it.
        if (pos_ < s_.size() && (s_[pos_] == 'f' || s_[pos_] == 'F') &&
            !(pos_ + 1 < s_.size() && (IsIdentStart(s_[pos_ + 1]) || IsDigit(s_[pos_ + 1]))))
            ++pos_;
        return t;
    }

    Token StringToken(SourceLoc loc) {
        ++pos_;
        std::string value;
        while (true) {
            if (pos_ >= s_.size() || s_[pos_] == '\n') {
                diags_.Error(loc, "unterminated string literal");
                break;
            }
            char c = s_[pos_++];
            if (c == '"') break;
            if (c != '\\') {
                value += c;
                continue;
            }
            if (pos_ >= s_.size()) continue;
            char e = s_[pos_++];
            switch (e) {
            case 'n': value += '\n'; break;
            case 't': value += '\t'; break;
            case 'r': value += '\r'; break;
            case 'a': value += '\a'; break;
            case 'b': value += '\b'; break;
            case 'f': value += '\f'; break;
            case 'v': value += '\v'; break;
            case '\\': value += '\\'; break;
            case '"': value += '"'; break;
            case '\'': value += '\''; break;
            case '\n': // line continuation inside a string
                --pos_;
                NewLine();
                break;
            default:
                if (e >= '0' && e <= '7') {
                    int v = e - '0';
                    for (int k = 0; k < 2 && pos_ < s_.size() && s_[pos_] >= '0' && s_[pos_] <= '7'; ++k)
                        v = v * 8 + (s_[pos_++] - '0');
                    value += char(v);
                } else {
                    diags_.Warning({file_, line_, int(pos_ - lineStart_)},
                                   std::string("unknown escape sequence '\\") + e + "'");
                    value += e;
                }
            }
        }
        Token t;
        t.kind = Tok::String;
        t.text = std::move(value);
        t.loc = loc;
        return t;
    }

    const std::string& s_;
    int file_;
    Diagnostics& diags_;
    size_t pos_ = 0;
    size_t lineStart_ = 0;
    int line_ = 1;
};

} // namespace

int BinaryLevel(Tok k) {
    switch (k) {
    case Tok::OrOr: return 0;
    case Tok::AndAnd: return 1;
    case Tok::Eq: case Tok::Ne: return 2;
    case Tok::Lt: case Tok::Le: case Tok::Gt: case Tok::Ge: return 3;
    case Tok::Plus: case Tok::Minus: return 4;
    case Tok::Caret: return 5;
    case Tok::Star: case Tok::Slash: return 6;
    case Tok::Dot: return 7;
    default: return -1;
    }
}

std::string TokName(Tok t) {
    switch (t) {
    case Tok::End: return "end of file";
    case Tok::Identifier: return "identifier";
    case Tok::Number: return "number";
    case Tok::String: return "string literal";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::Semicolon: return "';'";
    case Tok::Comma: return "','";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Dot: return "'.'";
    case Tok::Question: return "'?'";
    case Tok::Colon: return "':'";
    case Tok::Not: return "'!'";
    case Tok::Assign: return "'='";
    case Tok::PlusAssign: return "'+='";
    case Tok::MinusAssign: return "'-='";
    case Tok::StarAssign: return "'*='";
    case Tok::SlashAssign: return "'/='";
    case Tok::Eq: return "'=='";
    case Tok::Ne: return "'!='";
    case Tok::Lt: return "'<'";
    case Tok::Le: return "'<='";
    case Tok::Gt: return "'>'";
    case Tok::Ge: return "'>='";
    case Tok::AndAnd: return "'&&'";
    case Tok::OrOr: return "'||'";
    case Tok::Percent: return "'%'";
    case Tok::Amp: return "'&'";
    case Tok::Pipe: return "'|'";
    case Tok::Tilde: return "'~'";
    case Tok::PlusPlus: return "'++'";
    case Tok::MinusMinus: return "'--'";
    case Tok::BadAssignOp: return "bitwise assignment";
    case Tok::Shift: return "shift operator";
    case Tok::Error: return "invalid token";
    default: break;
    }
    for (const auto& [name, kind] : Keywords())
        if (kind == t) return "'" + std::string(name) + "'";
    return "token";
}

std::vector<Token> Tokenize(const std::string& text, int initialFile, Diagnostics& diags) {
    return Lexer(text, initialFile, diags).Run();
}

} // namespace slvm::compiler
