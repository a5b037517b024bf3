#include "rib/parser.h"

#include <sys/stat.h>

#include <climits>
#include <cmath>
#include <cstdio>

#include "rib/counts.h"
#include "rib/lexer.h"
#include "rib/searchpath.h"
#include "rib/source.h"

namespace rib {

struct Parser::ScalarValue {
  TokenKind kind = TokenKind::Int;
  int i = 0;
  float f = 0;
  std::string s;
};

namespace {

// Request names bucketed by first character: a few comparisons per lookup.
class RequestLookup {
 public:
  RequestLookup() {
    for (size_t i = 0; i < static_cast<size_t>(RequestId::Count); ++i) {
      RequestId id = static_cast<RequestId>(i);
      buckets_[static_cast<unsigned char>(RequestName(id)[0]) & 127].push_back(id);
    }
  }
  bool Find(std::string_view name, RequestId* id) const {
    if (name.empty()) return false;
    for (RequestId candidate : buckets_[static_cast<unsigned char>(name[0]) & 127])
      if (RequestName(candidate) == name) {
        *id = candidate;
        return true;
      }
    return false;
  }

 private:
  std::vector<RequestId> buckets_[128];
};

const RequestLookup& Requests() {
  static const RequestLookup lookup;
  return lookup;
}

std::string Quote(std::string_view s) {
  std::string q = "'";
  q.append(s.substr(0, 60));
  if (s.size() > 60) q += "...";
  return q + "'";
}

std::string Describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::End:
      return "end of file";
    case TokenKind::Name:
      return "request " + Quote(t.text);
    case TokenKind::String:
      return "string \"" + std::string(t.text.substr(0, 60)) + "\"";
    case TokenKind::Int:
      return "integer " + std::to_string(t.intValue);
    case TokenKind::Float: {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", static_cast<double>(t.floatValue));
      return std::string("number ") + buf;
    }
    case TokenKind::ArrayBegin:
      return "'['";
    case TokenKind::ArrayEnd:
      return "']'";
    case TokenKind::Structure:
      return "structure comment";
    case TokenKind::Error:
      return "bad token";
  }
  return "token";
}

const char* LetterName(char letter) {
  switch (letter) {
    case 'f':
      return "a float";
    case 'i':
      return "an integer";
    case 's':
      return "a string";
    case 'H':
      return "a handle (integer or string)";
    case 'F':
      return "a float array";
    case 'I':
      return "an integer array";
    case 'S':
      return "a string array";
    case 'B':
      return "a basis name or 16 floats";
  }
  return "a value";
}

std::string FormatFloat(float f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(f));
  return std::string("number ") + buf;
}

bool IntegralFloat(float f, int* out) {
  if (!(f >= -2147483648.0f && f < 2147483648.0f) || std::floor(f) != f) return false;
  *out = static_cast<int>(f);
  return true;
}

// A parameter read without a declaration, typed integer: its numbers
// become its integers; false, with *bad the first, when one is not integral.
bool FloatsToInts(Parameter& p, float* bad) {
  p.ints.reserve(p.floats.size());
  for (float f : p.floats) {
    int asInt = 0;
    if (!IntegralFloat(f, &asInt)) {
      *bad = f;
      return false;
    }
    p.ints.push_back(asInt);
  }
  p.floats.clear();
  return true;
}

// The error of a parameter whose number `bad` is not integral.
std::string NotAnInteger(RequestId id, const std::string& name, float bad) {
  return std::string(RequestName(id)) + ": parameter " + Quote(name) + ": expected an integer, found " +
         FormatFloat(bad);
}

bool IsFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string DirName(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return "";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string CanonicalPath(const std::string& path) {
  char* real = ::realpath(path.c_str(), nullptr);
  if (!real) return path;
  std::string s(real);
  std::free(real);
  return s;
}

bool BasisStep(std::string_view name, int* step) {
  if (name == "bezier")
    *step = 3;
  else if (name == "b-spline" || name == "catmull-rom")
    *step = 1;
  else if (name == "hermite")
    *step = 2;
  else if (name == "power")
    *step = 4;
  else
    return false;
  return true;
}

}  // namespace

Parser::Parser(Target& target, DiagnosticSink& diag, ParseOptions options)
    : target_(target), diag_(diag), options_(std::move(options)) {
  archivePath_ = options_.archivePath;
  basis_.push_back(BasisSteps{});
  if (options_.maxArchiveDepth < 0) options_.maxArchiveDepth = 0;
}

Parser::~Parser() = default;

void Parser::BeginTop() {
  if (topLevel_++ == 0) {
    errorsAtStart_ = diag_.ErrorCount();
    aborted_ = false;
    replayed_ = 0;
  }
}

bool Parser::EndTop() {
  if (--topLevel_ == 0 && recording_) {
    Fail(recordLoc_, "ArchiveBegin " + Quote(recordName_) + " has no ArchiveEnd");
    recording_ = false;
    recorded_.clear();
  }
  return diag_.ErrorCount() == errorsAtStart_;
}

bool Parser::ParseFile(const std::string& path) {
  BeginTop();
  ParsePath(path, nullptr);
  return EndTop();
}

bool Parser::ParseString(std::string_view text, const std::string& name) {
  BeginTop();
  StringSource source(text);
  ParseSource(source, std::make_shared<const std::string>(name), DirName(name));
  return EndTop();
}

void Parser::ParsePath(const std::string& path, const Location* from) {
  FileSource source(path);
  auto file = std::make_shared<const std::string>(path == "-" ? "<stdin>" : path);
  if (!source.IsOpen()) {
    std::string message = "cannot open " + Quote(path) + ": " + source.ErrorMessage();
    if (from)
      Fail(*from, message);
    else
      Fail(Location{file, 0}, message);
    return;
  }
  std::string canonical = path == "-" ? path : CanonicalPath(path);
  includeStack_.push_back(canonical);
  ParseSource(source, std::move(file), path == "-" ? std::string() : DirName(path));
  includeStack_.pop_back();
}

void Parser::ParseSource(ByteSource& source, std::shared_ptr<const std::string> file,
                         std::string dir) {
  LexerOptions lexOptions;
  lexOptions.bufferSize = options_.bufferSize;
  lexOptions.keepStructureComments = options_.keepStructureComments;
  Lexer lexer(source, std::move(file), diag_, lexOptions);
  // A nested parse (ReadArchive, or a target parsing from inside Handle)
  // must leave the outer request and its pending comments as they were.
  Lexer* savedLex = lex_;
  std::string savedDir = std::move(dir_);
  bool savedInRequest = inRequest_;
  Request savedRequest = std::move(req_);
  std::vector<std::pair<std::string, int>> savedStructure = std::move(structure_);
  req_ = Request{};
  structure_.clear();
  lex_ = &lexer;
  dir_ = std::move(dir);
  inRequest_ = false;
  Run();
  lex_ = savedLex;
  dir_ = std::move(savedDir);
  inRequest_ = savedInRequest;
  req_ = std::move(savedRequest);
  structure_ = std::move(savedStructure);
}

const Token& Parser::Tok() const {
  return lex_->Current();
}

void Parser::Advance() {
  const Token* t = &lex_->Next();
  while (t->kind == TokenKind::Structure && inRequest_) {
    structure_.emplace_back(std::string(t->text), t->line);
    t = &lex_->Next();
  }
}

void Parser::Fail(int line, const std::string& message) {
  diag_.Error(lex_->Loc(line), message);
}

void Parser::Fail(const Location& loc, const std::string& message) {
  diag_.Error(loc, message);
}

void Parser::CheckStrict() {
  if (options_.strict && diag_.ErrorCount() > errorsAtStart_) aborted_ = true;
}

void Parser::SkipToNextRequest() {
  while (Tok().kind != TokenKind::Name && Tok().kind != TokenKind::End) Advance();
}

void Parser::Run() {
  Advance();
  while (!aborted_) {
    const Token& t = Tok();
    if (t.kind == TokenKind::End) break;
    if (t.kind == TokenKind::Structure) {
      EmitStructure(t.text, t.line);
      Advance();
      CheckStrict();
      continue;
    }
    if (t.kind != TokenKind::Name) {
      if (t.kind == TokenKind::ArrayEnd)
        Fail(t.line, "unbalanced ']'");
      else if (t.kind != TokenKind::Error)
        Fail(t.line, "expected a request name, found " + Describe(t));
      inRequest_ = true;
      Advance();
      SkipToNextRequest();
      inRequest_ = false;
      FlushStructure();
      CheckStrict();
      continue;
    }
    RequestId id = RequestId::Count;
    if (!Requests().Find(t.text, &id)) {
      Fail(t.line, "unknown request " + Quote(t.text));
      inRequest_ = true;
      Advance();
      SkipToNextRequest();
      inRequest_ = false;
      FlushStructure();
      CheckStrict();
      continue;
    }
    if (ParseRequest(id, t.line)) Execute(req_);
    FlushStructure();
    CheckStrict();
  }
}

bool Parser::ParseRequest(RequestId id, int line) {
  req_.id = id;
  if (req_.loc.file != lex_->File()) req_.loc.file = lex_->File();
  req_.loc.line = line;
  Recycle();
  pending_.clear();
  pendingPos_ = 0;
  inRequest_ = true;
  Advance();
  bool ok = ParseArgs(RequestSignature(id));
  if (!ok) SkipToNextRequest();
  inRequest_ = false;
  return ok;
}

void Parser::Recycle() {
  // Keep the vectors of the last request for the next one, unless huge.
  constexpr size_t kKeep = size_t(1) << 16;
  for (Arg& a : req_.args) {
    if (a.floats.capacity() > kKeep || a.ints.capacity() > kKeep || a.strings.capacity() > 64 ||
        argPool_.size() >= 64)
      continue;
    a.floats.clear();
    a.ints.clear();
    a.strings.clear();
    argPool_.push_back(std::move(a));
  }
  req_.args.clear();
  for (Parameter& p : req_.params) {
    if (p.floats.capacity() > kKeep || p.ints.capacity() > kKeep || p.strings.capacity() > 64 ||
        paramPool_.size() >= 64)
      continue;
    p.floats.clear();
    p.ints.clear();
    p.strings.clear();
    paramPool_.push_back(std::move(p));
  }
  req_.params.clear();
}

Arg& Parser::NewArg(Arg::Kind kind) {
  if (argPool_.empty()) {
    req_.args.emplace_back();
  } else {
    req_.args.push_back(std::move(argPool_.back()));
    argPool_.pop_back();
  }
  req_.args.back().kind = kind;
  return req_.args.back();
}

Parameter& Parser::NewParam() {
  if (paramPool_.empty()) {
    req_.params.emplace_back();
  } else {
    req_.params.push_back(std::move(paramPool_.back()));
    paramPool_.pop_back();
  }
  return req_.params.back();
}

bool Parser::Unexpected(const std::string& expected) {
  const Token& t = Tok();
  std::string req(RequestName(req_.id));
  if (t.kind == TokenKind::Error) return false;  // already reported by the lexer
  if (t.kind == TokenKind::ArrayEnd) {
    Fail(t.line, req + ": unbalanced ']'");
  } else if (t.kind == TokenKind::Name || t.kind == TokenKind::End) {
    Fail(req_.loc.line, req + ": missing " + expected + " (found " + Describe(t) + ")");
  } else {
    Fail(t.line, req + ": expected " + expected + ", found " + Describe(t));
  }
  return false;
}

bool Parser::ArrayFailure(int openLine, const char* expected) {
  const Token& t = Tok();
  std::string req(RequestName(req_.id));
  if (t.kind == TokenKind::Error) return false;
  if (t.kind == TokenKind::End || t.kind == TokenKind::Name) {
    Fail(openLine, req + ": unterminated array (found " + Describe(t) + ")");
  } else {
    Fail(t.line, req + ": expected " + expected + " in array, found " + Describe(t));
  }
  return false;
}

bool Parser::ExpectEndOfRequest() {
  const Token& t = Tok();
  if (t.kind == TokenKind::Name || t.kind == TokenKind::End) return true;
  if (t.kind == TokenKind::Error) return false;
  if (t.kind == TokenKind::ArrayEnd) {
    Fail(t.line, std::string(RequestName(req_.id)) + ": unbalanced ']'");
  } else {
    Fail(t.line, std::string(RequestName(req_.id)) + ": unexpected extra argument " + Describe(t));
  }
  return false;
}

bool Parser::ParseArgs(std::string_view sig) {
  int argNumber = 0;
  for (size_t i = 0; i < sig.size();) {
    char letter = sig[i++];
    if (letter == '|') {
      // The optional tail is all there or all absent; it starts with a
      // number or an array, never a bare string (that begins the parameters).
      TokenKind k = Tok().kind;
      bool present = k == TokenKind::ArrayBegin || k == TokenKind::Int || k == TokenKind::Float;
      if (!present)
        while (i < sig.size() && sig[i] != 'P') ++i;
      continue;
    }
    if (letter == 'P') {
      if (!FinishScalars()) return false;
      return ParseParams();
    }
    int count = -1;
    while (i < sig.size() && sig[i] >= '0' && sig[i] <= '9') {
      count = (count < 0 ? 0 : count * 10) + (sig[i] - '0');
      ++i;
    }
    ++argNumber;
    if (letter == 'f' || letter == 'i' || letter == 's' || letter == 'H') {
      if (!ParseScalar(letter, argNumber)) return false;
    } else {
      if (!FinishScalars()) return false;
      if (!ParseArrayArg(letter, count, argNumber)) return false;
    }
  }
  if (!FinishScalars()) return false;
  return ExpectEndOfRequest();
}

bool Parser::FinishScalars() {
  if (pendingPos_ < pending_.size()) {
    Fail(req_.loc.line, std::string(RequestName(req_.id)) + ": too many values in array (" +
                            std::to_string(pending_.size() - pendingPos_) + " extra)");
    return false;
  }
  pending_.clear();
  pendingPos_ = 0;
  return true;
}

bool Parser::ParseScalar(char letter, int argNumber) {
  if (pendingPos_ == pending_.size() && Tok().kind == TokenKind::ArrayBegin) {
    // An array standing for consecutive scalars: Translate [1 2 3].
    pending_.clear();
    pendingPos_ = 0;
    int openLine = Tok().line;
    Advance();
    for (;;) {
      const Token& t = Tok();
      if (t.kind == TokenKind::ArrayEnd) break;
      if (!t.IsNumber() && t.kind != TokenKind::String) return ArrayFailure(openLine, "values");
      ScalarValue v;
      v.kind = t.kind;
      v.i = t.intValue;
      v.f = t.floatValue;
      if (t.kind == TokenKind::String) v.s = std::string(t.text);
      pending_.push_back(std::move(v));
      Advance();
    }
    Advance();
    if (pending_.empty()) {
      Fail(req_.loc.line, std::string(RequestName(req_.id)) + ": argument " +
                              std::to_string(argNumber) + ": empty array where " +
                              LetterName(letter) + " is expected");
      return false;
    }
  }
  bool fromPending = pendingPos_ < pending_.size();
  TokenKind kind;
  int intValue;
  float floatValue;
  std::string_view text;
  if (fromPending) {
    const ScalarValue& v = pending_[pendingPos_];
    kind = v.kind;
    intValue = v.i;
    floatValue = v.f;
    text = v.s;
  } else {
    const Token& t = Tok();
    if (!t.IsNumber() && t.kind != TokenKind::String)
      return Unexpected(std::string("argument ") + std::to_string(argNumber) + " (" +
                        LetterName(letter) + ")");
    kind = t.kind;
    intValue = t.intValue;
    floatValue = t.floatValue;
    text = t.text;
  }
  bool isString = kind == TokenKind::String;
  int asInt = 0;
  bool ok = true;
  if (letter == 'f') {
    ok = !isString;
    if (ok) NewArg(Arg::Kind::Float).floats.push_back(floatValue);
  } else if (letter == 's' || (letter == 'H' && isString)) {
    ok = isString;
    if (ok) NewArg(Arg::Kind::String).strings.emplace_back(text);
  } else {  // 'i' and numeric handles
    if (kind == TokenKind::Int)
      asInt = intValue;
    else
      ok = kind == TokenKind::Float && IntegralFloat(floatValue, &asInt);
    if (ok) NewArg(Arg::Kind::Int).ints.push_back(asInt);
  }
  if (!ok) {
    std::string found;
    if (isString) {
      found = "string \"" + std::string(text.substr(0, 60)) + "\"";
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", static_cast<double>(floatValue));
      found = std::string("number ") + buf;
    }
    Fail(fromPending ? req_.loc.line : Tok().line,
         std::string(RequestName(req_.id)) + ": argument " + std::to_string(argNumber) +
             ": expected " + LetterName(letter) + ", found " + found);
    return false;
  }
  if (fromPending)
    ++pendingPos_;
  else
    Advance();
  return true;
}

bool Parser::ReadFloats(std::vector<float>* out) {
  int openLine = Tok().line;
  lex_->ScanNumbers(out);
  Advance();
  for (;;) {
    const Token& t = Tok();
    if (t.kind == TokenKind::Int || t.kind == TokenKind::Float) {
      out->push_back(t.floatValue);
      Advance();
    } else if (t.kind == TokenKind::ArrayEnd) {
      Advance();
      return true;
    } else {
      return ArrayFailure(openLine, "a number");
    }
  }
}

bool Parser::ReadInts(std::vector<int>* out, int argNumber, const std::string* paramName) {
  int openLine = Tok().line;
  lex_->ScanNumbers(out);
  Advance();
  for (;;) {
    const Token& t = Tok();
    int asInt = 0;
    if (t.kind == TokenKind::Int) {
      out->push_back(t.intValue);
      Advance();
    } else if (t.kind == TokenKind::Float) {
      if (!IntegralFloat(t.floatValue, &asInt)) {
        std::string what =
            paramName ? "parameter " + Quote(*paramName) : "argument " + std::to_string(argNumber);
        Fail(t.line, std::string(RequestName(req_.id)) + ": " + what +
                         ": expected an integer, found " + Describe(t));
        return false;
      }
      out->push_back(asInt);
      Advance();
    } else if (t.kind == TokenKind::ArrayEnd) {
      Advance();
      return true;
    } else {
      return ArrayFailure(openLine, "an integer");
    }
  }
}

bool Parser::ReadStrings(std::vector<std::string>* out) {
  int openLine = Tok().line;
  Advance();
  for (;;) {
    const Token& t = Tok();
    if (t.kind == TokenKind::String) {
      out->emplace_back(t.text);
      Advance();
    } else if (t.kind == TokenKind::ArrayEnd) {
      Advance();
      return true;
    } else {
      return ArrayFailure(openLine, "a string");
    }
  }
}

bool Parser::ParseArrayArg(char letter, int count, int argNumber) {
  const Token& t = Tok();
  auto unexpected = [&] {
    return Unexpected("argument " + std::to_string(argNumber) + " (" + LetterName(letter) + ")");
  };
  Arg* arg = nullptr;
  switch (letter) {
    case 'B':
      if (t.kind == TokenKind::String) {
        NewArg(Arg::Kind::String).strings.emplace_back(t.text);
        Advance();
        return true;
      }
      count = 16;
      [[fallthrough]];
    case 'F':
      if (t.kind != TokenKind::ArrayBegin && !t.IsNumber()) return unexpected();
      arg = &NewArg(Arg::Kind::FloatArray);
      if (t.kind == TokenKind::ArrayBegin) {
        if (!ReadFloats(&arg->floats)) return false;
      } else {
        // A run of bare numbers.
        while (Tok().IsNumber()) {
          arg->floats.push_back(Tok().floatValue);
          Advance();
        }
      }
      break;
    case 'I':
      if (t.kind != TokenKind::ArrayBegin && !t.IsNumber()) return unexpected();
      arg = &NewArg(Arg::Kind::IntArray);
      if (t.kind == TokenKind::ArrayBegin) {
        if (!ReadInts(&arg->ints, argNumber, nullptr)) return false;
      } else {
        while (Tok().IsNumber()) {
          int asInt = 0;
          if (Tok().kind == TokenKind::Int)
            asInt = Tok().intValue;
          else if (!IntegralFloat(Tok().floatValue, &asInt))
            return unexpected();
          arg->ints.push_back(asInt);
          Advance();
        }
      }
      break;
    case 'S':
      if (t.kind != TokenKind::ArrayBegin && t.kind != TokenKind::String) return unexpected();
      arg = &NewArg(Arg::Kind::StringArray);
      if (t.kind == TokenKind::ArrayBegin) {
        if (!ReadStrings(&arg->strings)) return false;
      } else {
        arg->strings.emplace_back(t.text);
        Advance();
      }
      break;
    default:
      return unexpected();
  }
  if (count >= 0) {
    size_t got = arg->kind == Arg::Kind::IntArray      ? arg->ints.size()
                 : arg->kind == Arg::Kind::StringArray ? arg->strings.size()
                                                       : arg->floats.size();
    if (got != static_cast<size_t>(count)) {
      Fail(req_.loc.line, std::string(RequestName(req_.id)) + ": argument " +
                              std::to_string(argNumber) + ": expected " + std::to_string(count) +
                              " values, got " + std::to_string(got));
      return false;
    }
  }
  return true;
}

bool Parser::SkipValue() {
  const Token& t = Tok();
  if (t.kind == TokenKind::ArrayBegin) {
    int openLine = t.line;
    Advance();
    while (Tok().IsNumber() || Tok().kind == TokenKind::String) Advance();
    if (Tok().kind != TokenKind::ArrayEnd) return ArrayFailure(openLine, "a value");
    Advance();
    return true;
  }
  if (t.IsNumber() || t.kind == TokenKind::String) {
    Advance();
    return true;
  }
  return Unexpected("a parameter value");
}

bool Parser::ReadParamValue(Parameter& p) {
  const Token& t = Tok();
  DataType type = p.decl.type;
  auto mismatch = [&](const char* expects) {
    Fail(t.line, std::string(RequestName(req_.id)) + ": parameter " + Quote(p.name) + " expects " +
                     expects + ", found " + Describe(t));
    return false;
  };
  if (t.kind == TokenKind::ArrayBegin) {
    if (type == DataType::Integer) return ReadInts(&p.ints, 0, &p.name);
    if (type == DataType::String) return ReadStrings(&p.strings);
    return ReadFloats(&p.floats);
  }
  if (t.IsNumber()) {
    if (type == DataType::String) return mismatch("strings");
    if (type == DataType::Integer) {
      int asInt = 0;
      if (t.kind == TokenKind::Int)
        asInt = t.intValue;
      else if (!IntegralFloat(t.floatValue, &asInt))
        return mismatch("integers");
      p.ints.push_back(asInt);
    } else {
      p.floats.push_back(t.floatValue);
    }
    Advance();
    return true;
  }
  if (t.kind == TokenKind::String) {
    if (type != DataType::String) return mismatch("numbers");
    p.strings.emplace_back(t.text);
    Advance();
    return true;
  }
  return Unexpected("a value for parameter " + Quote(p.name));
}

bool Parser::ReadUndeclaredValue(Parameter& p) {
  // Numbers or strings as written, for the target to type (a bare value or
  // a bracketed array whose first element decides which).
  p.declared = false;
  p.decl = Declaration{};
  const Token& t = Tok();
  if (t.IsNumber()) {
    p.floats.push_back(t.floatValue);
    Advance();
    return true;
  }
  if (t.kind == TokenKind::String) {
    p.decl.type = DataType::String;
    p.strings.emplace_back(t.text);
    Advance();
    return true;
  }
  if (t.kind != TokenKind::ArrayBegin) return Unexpected("a value for parameter " + Quote(p.name));
  int openLine = t.line;
  Advance();
  bool strings = Tok().kind == TokenKind::String;
  if (strings) p.decl.type = DataType::String;
  for (;;) {
    const Token& v = Tok();
    if (v.kind == TokenKind::ArrayEnd) {
      Advance();
      return true;
    }
    if (strings && v.kind == TokenKind::String) {
      p.strings.emplace_back(v.text);
    } else if (!strings && v.IsNumber()) {
      p.floats.push_back(v.floatValue);
    } else {
      return ArrayFailure(openLine, strings ? "a string" : "a number");
    }
    Advance();
  }
}

bool Parser::ParseParams() {
  // Option, Attribute and Hider read the values of their names by what was
  // written, so that a name given another type than its declaration (by
  // older or newer files) is converted or dropped, not an error.
  const bool byWritten = req_.id == RequestId::Option || req_.id == RequestId::Attribute ||
                         req_.id == RequestId::Hider;
  while (Tok().kind == TokenKind::String) {
    nameScratch_.assign(Tok().text.data(), Tok().text.size());
    int line = Tok().line;
    Advance();
    Parameter& p = NewParam();
    p.declared = true;
    std::string error, note;
    bool undeclared = false;
    if (!decls_.Resolve(nameScratch_, &p.decl, &p.name, &error, &undeclared, &note)) {
      if (undeclared && KeepsUndeclaredParameters(req_.id)) {
        if (!ReadUndeclaredValue(p)) return false;
        continue;
      }
      // The parameter is dropped; the request still goes through.
      req_.params.pop_back();
      Fail(line, std::string(RequestName(req_.id)) + ": " + error);
      if (!SkipValue()) return false;
      continue;
    }
    if (!note.empty())
      WarnOncePerRender(note, lex_->Loc(line),
                        std::string(RequestName(req_.id)) + ": parameter " + Quote(p.name) + ": " + note);
    if (p.decl.type == DataType::Color) p.decl.colorSamples = colorSamples_;
    if (byWritten) {
      if (!ReadWrittenValue(p, line)) return false;
      continue;
    }
    if (!ReadParamValue(p)) return false;
  }
  return ExpectEndOfRequest();
}

bool Parser::ReadWrittenValue(Parameter& p, int line) {
  const Declaration decl = p.decl;
  if (!ReadUndeclaredValue(p)) return false;
  const bool strings = p.decl.type == DataType::String;
  const bool empty = p.floats.empty() && p.strings.empty();
  const std::string category = req_.args.empty() || req_.args[0].strings.empty()
                                   ? std::string()
                                   : req_.args[0].strings[0];
  const std::string what = std::string(RequestName(req_.id)) + " \"" + category +
                           "\": parameter " + Quote(p.name);
  p.declared = true;
  // A documented older spelling of a name this renderer declares integer
  // (written bare, or inline as "string transmission") becomes its value.
  const Declaration* own = decls_.Find(p.name);
  int converted = 0;
  if (strings && p.strings.size() == 1 && own && own->type == DataType::Integer &&
      ConvertLegacyValue(RequestName(req_.id), category, p.name, p.strings[0], &converted)) {
    p.decl = *own;
    p.strings.clear();
    p.ints.assign(1, converted);
    return true;
  }
  if (!empty && strings && decl.type != DataType::String) {
    req_.params.pop_back();
    WarnOncePerRender(what, lex_->Loc(line),
                      what + " is declared \"" + decl.ToString() +
                          "\" but given strings; ignored");
    return true;
  }
  if (!empty && !strings && decl.type == DataType::String) {
    req_.params.pop_back();
    WarnOncePerRender(what, lex_->Loc(line),
                      what + " is declared \"" + decl.ToString() + "\" but given numbers; ignored");
    return true;
  }
  p.decl = decl;
  float bad = 0.0f;
  if (decl.type != DataType::Integer || FloatsToInts(p, &bad)) return true;
  Fail(line, NotAnInteger(req_.id, p.name, bad));
  return false;
}

void Parser::WarnOncePerRender(const std::string& key, const Location& loc,
                               const std::string& message) {
  if (warned_.insert(key).second) diag_.Warning(loc, message);
}

void Parser::EmitStructure(std::string_view text, int line) {
  Request r;
  r.id = RequestId::ArchiveRecord;
  r.loc = lex_->Loc(line);
  Arg kind, body;
  kind.kind = body.kind = Arg::Kind::String;
  kind.strings.emplace_back("structure");
  body.strings.emplace_back(text);
  r.args.push_back(std::move(kind));
  r.args.push_back(std::move(body));
  Execute(r);
}

void Parser::FlushStructure() {
  if (structure_.empty()) return;
  std::vector<std::pair<std::string, int>> pending;
  pending.swap(structure_);
  for (const auto& [text, line] : pending) EmitStructure(text, line);
}

void Parser::Execute(const Request& r) {
  if (recording_) {
    if (r.id == RequestId::ArchiveBegin) {
      ++recordDepth_;
    } else if (r.id == RequestId::ArchiveEnd) {
      if (recordDepth_ == 0) {
        archives_[recordName_] = std::make_shared<const std::vector<Request>>(std::move(recorded_));
        recorded_.clear();
        recording_ = false;
        return;
      }
      --recordDepth_;
    } else if (r.id == RequestId::Declare) {
      // Later requests of the archive are typed with this declaration.
      if (!ApplyDeclare(r)) return;
    }
    recorded_.push_back(r);
    return;
  }
  Dispatch(r);
}

bool Parser::ApplyDeclare(const Request& r) {
  std::string error, note;
  if (!decls_.Declare(r.S(0), r.S(1), &error, &note)) {
    Fail(r.loc, "Declare " + Quote(r.S(0)) + ": " + error);
    return false;
  }
  if (!note.empty()) WarnOncePerRender(note, r.loc, "Declare " + Quote(r.S(0)) + ": " + note);
  return true;
}

bool Parser::ApplyBasis(const Request& r) {
  int steps[2] = {r.I(1), r.I(3)};
  for (int k = 0; k < 2; ++k) {
    const Arg& basis = r.args[2 * k];
    if (basis.kind == Arg::Kind::String) {
      int named = 0;
      if (!BasisStep(basis.strings[0], &named)) {
        Fail(r.loc, "Basis: unknown basis " + Quote(basis.strings[0]));
        return false;
      }
    }
    if (steps[k] <= 0) {
      Fail(r.loc, "Basis: step must be positive, not " + std::to_string(steps[k]));
      return false;
    }
  }
  basis_.back().u = steps[0];
  basis_.back().v = steps[1];
  return true;
}

void Parser::ApplyOption(const Request& r) {
  if (r.S(0) != "searchpath") return;
  for (const Parameter& p : r.params) {
    if (p.name != "archive" || p.strings.empty()) continue;
    std::string expanded = ExpandSearchPath(p.strings[0], JoinSearchPath(archivePath_),
                                            JoinSearchPath(options_.archivePath));
    archivePath_ = SplitSearchPath(expanded);
  }
}

void Parser::Dispatch(const Request& r) {
  switch (r.id) {
    case RequestId::Declare:
      if (!ApplyDeclare(r)) return;
      break;
    case RequestId::ArchiveBegin:
      if (options_.expandArchives) {
        recording_ = true;
        recordDepth_ = 0;
        recordName_ = r.S(0);
        recordLoc_ = r.loc;
        recorded_.clear();
        return;
      }
      break;
    case RequestId::ArchiveEnd:
      if (options_.expandArchives) {
        Fail(r.loc, "ArchiveEnd without ArchiveBegin");
        return;
      }
      break;
    case RequestId::ReadArchive:
      if (options_.expandArchives) {
        ReadArchive(r);
        return;
      }
      break;
    // The blocks that save and restore attributes (hence the basis steps).
    case RequestId::FrameBegin:
    case RequestId::WorldBegin:
    case RequestId::AttributeBegin:
    case RequestId::SolidBegin:
      basis_.push_back(basis_.back());
      break;
    case RequestId::WorldEnd:
      warned_.clear();  // the next render warns again
      if (basis_.size() > 1) basis_.pop_back();
      break;
    case RequestId::FrameEnd:
    case RequestId::AttributeEnd:
    case RequestId::SolidEnd:
      if (basis_.size() > 1) basis_.pop_back();
      break;
    case RequestId::Basis:
      if (!ApplyBasis(r)) return;
      break;
    case RequestId::ColorSamples: {
      size_t a = r.args[0].floats.size(), b = r.args[1].floats.size();
      if (a == 0 || a % 3 != 0 || a != b || a / 3 > 64) {
        Fail(r.loc, "ColorSamples: needs two matrices of 3*n values (got " + std::to_string(a) +
                        " and " + std::to_string(b) + ")");
        return;
      }
      colorSamples_ = static_cast<int>(a / 3);
      break;
    }
    case RequestId::Color:
    case RequestId::Opacity:
      if (r.args[0].floats.size() != static_cast<size_t>(colorSamples_)) {
        Fail(r.loc, std::string(RequestName(r.id)) + ": needs " + std::to_string(colorSamples_) +
                        " values, got " + std::to_string(r.args[0].floats.size()));
        return;
      }
      break;
    case RequestId::Option:
      ApplyOption(r);
      break;
    default:
      break;
  }
  std::string error;
  if (!CheckValueCounts(r, basis_.back().u, basis_.back().v, &error)) {
    Fail(r.loc, error);
    return;
  }
  target_.Handle(r);
}

bool Parser::TypeReplayed(Request& r) {
  for (Parameter& p : r.params) {
    if (p.declared) continue;
    Declaration decl;
    std::string name, error, note;
    bool undeclared = false;
    if (!decls_.Resolve(p.name, &decl, &name, &error, &undeclared, &note)) continue;  // still undeclared
    if (!note.empty())
      WarnOncePerRender(note, r.loc, std::string(RequestName(r.id)) + ": parameter " + Quote(p.name) + ": " + note);
    // As ReadParamValue reads them: strings for a string, numbers for the
    // rest, integral ones for an integer (an empty array fits any type).
    const bool strings = !p.strings.empty(), numbers = !p.floats.empty();
    auto mismatch = [&](const char* expects, const char* found) {
      Fail(r.loc, std::string(RequestName(r.id)) + ": parameter " + Quote(p.name) + " expects " + expects +
                      ", found " + found);
      return false;
    };
    if (decl.type == DataType::String && numbers) return mismatch("strings", "a number");
    if (decl.type != DataType::String && strings) return mismatch("numbers", "a string");
    float bad = 0.0f;
    if (decl.type == DataType::Integer && !FloatsToInts(p, &bad)) {
      Fail(r.loc, NotAnInteger(r.id, p.name, bad));
      return false;
    }
    if (decl.type == DataType::Color) decl.colorSamples = colorSamples_;
    p.decl = decl;
    p.name = name;
    p.declared = true;
  }
  return true;
}

void Parser::ReadArchive(const Request& r) {
  const std::string& name = r.S(0);
  if (depth_ >= options_.maxArchiveDepth) {
    Fail(r.loc, "ReadArchive " + Quote(name) + ": archives nested deeper than " +
                    std::to_string(options_.maxArchiveDepth));
    return;
  }
  auto inlineArchive = archives_.find(name);
  if (inlineArchive != archives_.end()) {
    for (const std::string& active : replayStack_)
      if (active == name) {
        Fail(r.loc, "ReadArchive " + Quote(name) + ": archive includes itself");
        return;
      }
    // Hold the archive: replaying may redefine it.
    std::shared_ptr<const std::vector<Request>> requests = inlineArchive->second;
    replayStack_.push_back(name);
    ++depth_;
    for (const Request& recorded : *requests) {
      if (aborted_) break;
      if (++replayed_ > options_.maxReplayedRequests) {
        if (replayed_ == options_.maxReplayedRequests + 1)
          Fail(r.loc, "ReadArchive " + Quote(name) + ": more than " +
                          std::to_string(options_.maxReplayedRequests) +
                          " requests replayed from archives; stopping");
        break;
      }
      // (Only when one of its names undeclared then is declared now: the
      // request is copied to be typed.)
      bool untyped = false;
      for (const Parameter& param : recorded.params)
        untyped = untyped || (!param.declared && decls_.Find(param.name) != nullptr);
      if (untyped) {
        // An inline archive is read again where it is replayed: a name
        // declared since it was recorded is typed now (so the request means
        // what the same text read here would mean).
        Request typed = recorded;
        if (TypeReplayed(typed)) Execute(typed);
      } else {
        Execute(recorded);
      }
      CheckStrict();
    }
    --depth_;
    replayStack_.pop_back();
    return;
  }
  std::string found;
  if (!options_.readArchiveFiles) {
    // Only inline archives may be read.
  } else if (!name.empty() && name[0] == '/') {
    if (IsFile(name)) found = name;
  } else if (!name.empty()) {
    for (const std::string& entry : archivePath_) {
      std::string candidate = entry.empty() || entry == "." ? name : entry + "/" + name;
      if (IsFile(candidate)) {
        found = candidate;
        break;
      }
    }
    if (found.empty() && !dir_.empty() && IsFile(dir_ + "/" + name)) found = dir_ + "/" + name;
  }
  if (found.empty()) {
    Fail(r.loc, "ReadArchive: cannot find archive " + Quote(name));
    return;
  }
  std::string canonical = CanonicalPath(found);
  for (const std::string& active : includeStack_)
    if (active == canonical) {
      Fail(r.loc, "ReadArchive " + Quote(name) + ": archive includes itself");
      return;
    }
  ++depth_;
  ParsePath(found, &r.loc);
  --depth_;
}

}  // namespace rib
