#include "reyes/conditional.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <regex.h>

namespace reyes {
namespace {

/// A recursive-descent reader of one expression; every method leaves `pos_`
/// after what it read and sets `error_` (and returns false) on failure.
class ConditionReader {
 public:
  ConditionReader(std::string_view text, const ConditionLookup& lookup)
      : text_(text), lookup_(lookup) {}

  bool Evaluate(bool* result, std::string* error) {
    bool value = false;
    if (!Or(&value)) {
      *error = error_;
      return false;
    }
    SkipBlanks();
    if (pos_ < text_.size()) {
      *error = "unexpected '" + std::string(text_.substr(pos_, 12)) + "'";
      return false;
    }
    *result = value;
    return true;
  }

 private:
  bool Fail(const std::string& message) {
    if (error_.empty()) error_ = message;
    return false;
  }
  void SkipBlanks() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool Accept(std::string_view token) {
    SkipBlanks();
    if (text_.substr(pos_, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }
  static bool IsNameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '.';
  }
  std::string_view Name() {
    size_t start = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  bool Or(bool* out) { return Chain(out, "||", &ConditionReader::And); }
  bool And(bool* out) { return Chain(out, "&&", &ConditionReader::Unary); }
  /// operand (op operand)*, for op "||" or "&&" (every operand is read, so
  /// that a malformed one is an error whatever the ones before gave).
  bool Chain(bool* out, std::string_view op, bool (ConditionReader::*operand)(bool*)) {
    if (!(this->*operand)(out)) return false;
    while (Accept(op)) {
      bool rhs = false;
      if (!(this->*operand)(&rhs)) return false;
      *out = op == "||" ? (*out || rhs) : (*out && rhs);
    }
    return true;
  }
  bool Unary(bool* out) {
    // Nesting ('!', parentheses) is bounded so that no input runs the stack out.
    if (depth_ >= 200) return Fail("the expression is nested too deeply");
    ++depth_;
    bool ok = UnaryBody(out);
    --depth_;
    return ok;
  }
  bool UnaryBody(bool* out) {
    SkipBlanks();
    if (text_.substr(pos_, 2) != "!=" && Accept("!")) {
      if (!Unary(out)) return false;
      *out = !*out;
      return true;
    }
    return Comparison(out);
  }
  bool Comparison(bool* out) {
    ConditionValue lhs;
    bool isLogic = false;
    if (!Operand(&lhs, out, &isLogic)) return false;
    if (isLogic) return true;  // a parenthesised expression or defined()
    SkipBlanks();
    static constexpr std::string_view kOps[] = {"==", "!=", "<=", ">=", "<", ">"};
    std::string_view op;
    for (std::string_view candidate : kOps)
      if (Accept(candidate)) {
        op = candidate;
        break;
      }
    if (op.empty() && Accept("=~")) return Match(lhs, out);
    if (op.empty()) {
      *out = lhs.isString ? !lhs.text.empty() : lhs.defined && lhs.number != 0;
      return true;
    }
    ConditionValue rhs;
    bool rhsLogic = false;
    bool ignored = false;
    if (!Operand(&rhs, &ignored, &rhsLogic)) return false;
    if (rhsLogic) return Fail("'" + std::string(op) + "' needs a value on its right");
    int order = 0;  // <0, 0, >0
    bool comparable = lhs.isString == rhs.isString;
    if (comparable && lhs.isString)
      order = lhs.text.compare(rhs.text);
    else if (comparable)
      order = lhs.number < rhs.number ? -1 : lhs.number > rhs.number ? 1 : 0;
    if (op == "==") *out = comparable && order == 0;
    else if (op == "!=") *out = !comparable || order != 0;
    else if (!comparable) *out = false;
    else if (op == "<") *out = order < 0;
    else if (op == ">") *out = order > 0;
    else if (op == "<=") *out = order <= 0;
    else *out = order >= 0;
    return true;
  }
  /// lhs =~ 'pattern': whether the POSIX extended regular expression matches
  /// part of the string (as Perl's and the shell's =~ do). The C library's
  /// regcomp/regexec, whose matcher takes time polynomial in the lengths
  /// (a backtracking one, as std::regex's, takes exponential time on
  /// '(a*)*b' against a run of a's); back-references, which no matcher
  /// bounds, are refused.
  bool Match(const ConditionValue& lhs, bool* out) {
    ConditionValue pattern;
    bool rhsLogic = false, ignored = false;
    if (!Operand(&pattern, &ignored, &rhsLogic)) return false;
    if (rhsLogic || !pattern.isString) return Fail("'=~' needs a string pattern on its right");
    constexpr size_t kMaxLength = 1024;
    if (pattern.text.size() > kMaxLength || lhs.text.size() > kMaxLength)
      return Fail("'=~' takes strings and patterns of at most 1024 characters");
    for (size_t i = 0; i + 1 < pattern.text.size(); ++i)
      if (pattern.text[i] == '\\' && std::isdigit(static_cast<unsigned char>(pattern.text[i + 1])))
        return Fail("'=~' patterns have no back-references ('" + pattern.text.substr(i, 2) + "')");
    // Counted repetitions are expanded when compiled ('((a{1,100}){1,100}){1,100}'
    // took 1.2 GB): their counts, multiplied, are bounded.
    double expansion = 1.0;
    for (size_t i = 0; i < pattern.text.size(); ++i) {
      if (pattern.text[i] == '\\') {
        ++i;
        continue;
      }
      if (pattern.text[i] != '{') continue;
      // {m}, {m,}, {m,n} or {,n}: the upper count when there is one, else m.
      double bounds[2] = {0.0, 0.0};
      int which = 0;
      bool upper = false;
      for (size_t k = i + 1; k < pattern.text.size(); ++k) {
        const char ch = pattern.text[k];
        if (ch == ',' && which == 0) {
          which = 1;
        } else if (std::isdigit(static_cast<unsigned char>(ch))) {
          bounds[which] = std::min(1e6, bounds[which] * 10.0 + (ch - '0'));
          upper = upper || which == 1;
        } else {
          break;
        }
      }
      expansion *= std::max(1.0, upper ? bounds[1] : bounds[0]);
      if (expansion > 1024.0) return Fail("'=~' pattern repeats too much (its counts multiply past 1024)");
    }
    if (pattern.text.find('\0') != std::string::npos || lhs.text.find('\0') != std::string::npos)
      return Fail("'=~' takes no NUL character");
    regex_t re;
    if (regcomp(&re, pattern.text.c_str(), REG_EXTENDED | REG_NOSUB) != 0)
      return Fail("bad regular expression '" + pattern.text + "'");
    // An undefined variable or a number matches no pattern.
    *out = lhs.isString && regexec(&re, lhs.text.c_str(), 0, nullptr, 0) == 0;
    regfree(&re);
    return true;
  }
  /// A value, or (isLogic) a parenthesised expression or defined() whose
  /// truth goes to `logic`.
  bool Operand(ConditionValue* value, bool* logic, bool* isLogic) {
    SkipBlanks();
    if (pos_ >= text_.size()) return Fail("the expression ends where a value is expected");
    char c = text_[pos_];
    if (c == '(') {
      ++pos_;
      if (!Or(logic)) return false;
      if (!Accept(")")) return Fail("missing ')'");
      *isLogic = true;
      return true;
    }
    if (c == '\'' || c == '"') {
      size_t end = text_.find(c, pos_ + 1);
      if (end == std::string_view::npos) return Fail("unterminated string");
      value->defined = value->isString = true;
      value->text = std::string(text_.substr(pos_ + 1, end - pos_ - 1));
      pos_ = end + 1;
      return true;
    }
    if (c == '$') {
      ++pos_;
      std::string_view name = Name();
      if (name.empty()) return Fail("'$' without a variable name");
      *value = lookup_(name);
      return true;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
      std::string number(text_.substr(pos_, 40));
      char* end = nullptr;
      double v = std::strtod(number.c_str(), &end);
      if (end == number.c_str()) return Fail("bad number");
      pos_ += static_cast<size_t>(end - number.c_str());
      value->defined = true;
      value->number = v;
      return true;
    }
    std::string_view name = Name();
    if (name.empty()) return Fail("unexpected '" + std::string(1, c) + "'");
    if (name == "true" || name == "false") {
      value->defined = true;
      value->number = name == "true" ? 1 : 0;
      return true;
    }
    if (name != "defined") return Fail("the function '" + std::string(name) + "' is not supported");
    if (!Accept("(")) return Fail("defined needs '('");
    SkipBlanks();
    if (pos_ < text_.size() && text_[pos_] == '$') ++pos_;
    std::string_view variable = Name();
    if (variable.empty() || !Accept(")")) return Fail("defined needs a variable name and ')'");
    *logic = lookup_(variable).defined;
    *isLogic = true;
    return true;
  }

  std::string_view text_;
  const ConditionLookup& lookup_;
  size_t pos_ = 0;
  int depth_ = 0;
  std::string error_;
};

}  // namespace

bool EvaluateCondition(std::string_view expression, const ConditionLookup& lookup, bool* result,
                       std::string* error) {
  ConditionReader reader(expression, lookup);
  return reader.Evaluate(result, error);
}

}  // namespace reyes
