#pragma once
// The RIB parser: reads requests with the lexer, types their positional
// arguments from the signatures of requests.def and their parameters from
// declarations, checks value counts, and hands each well-formed request to
// a Target. It handles Declare, inline archives (ArchiveBegin/ArchiveEnd),
// ReadArchive and Option "searchpath" "archive" itself. Declare and Option
// still reach the target; ArchiveBegin/ArchiveEnd/ReadArchive do not (their
// requests do, when replayed) unless ParseOptions::expandArchives is false.
//
// Typing: an integer token is accepted for a float; a float for an integer
// only when it is integral; an array may stand for consecutive scalars
// (Translate [1 2 3]) and a run of bare numbers for an array (Color 1 0 0).
// Parameter values are ints, strings or floats after their declaration. An
// undeclared parameter of a shader request, Option, Attribute or Hider is
// kept untyped (Parameter::declared false) for the target to type from the
// shader or to ignore; on any other request it is an error. A declared
// parameter of Option, Attribute or Hider given strings for numbers or
// numbers for a string (older and newer files type some names otherwise) is
// converted where legacy_values.def documents the older spelling
// (Attribute "visibility" "transmission" "opaque" is 1), else dropped with a
// warning; the request goes through. The types of later releases in a
// declaration ("mpoint", "bool", "shader", "reference color") are read as the
// type holding the same values, with a warning. These warnings are given once
// per kind until the next WorldEnd.
// Value counts are checked per storage class against what the primitive
// needs, with the Basis steps of the current attribute block.
//
// Errors are reported to the sink as "file:line: error: message"; the bad
// request is skipped and parsing resumes at the next request name (an
// undeclared parameter only drops that parameter), unless the parse is
// strict, in which case it stops after the first error. A ## comment met in
// the middle of a request is delivered right after that request.

#include <cstddef>
#include <map>
#include <set>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rib/declarations.h"
#include "rib/request.h"

namespace rib {

class Lexer;
class ByteSource;
struct Token;

/// How the parser behaves.
struct ParseOptions {
  bool strict = false;                           ///< stop at the first error
  std::vector<std::string> archivePath = {"."};  ///< where ReadArchive looks ("@" of searchpath)
  int maxArchiveDepth = 32;                      ///< nesting limit of ReadArchive
  bool expandArchives = true;  ///< false: pass ArchiveBegin/End and ReadArchive to the target
  bool keepStructureComments = false;   ///< turn "##text" into ArchiveRecord "structure" "text"
  size_t bufferSize = size_t(1) << 20;  ///< bytes read per block
  bool readArchiveFiles = true;         ///< false: ReadArchive only replays inline archives
  /// Bound on the requests replayed from inline archives in one parse, so that
  /// archives reading each other many times over cannot run (nearly) forever.
  size_t maxReplayedRequests = size_t(1) << 28;
};

/// Parses RIB files or strings into requests for a target. ParseFile and
/// ParseString may be called again from inside Target::Handle (to expand a
/// procedural, say); the nested parse shares the declarations and archives.
class Parser {
 public:
  /// Sends requests to `target` and diagnostics to `diag`.
  Parser(Target& target, DiagnosticSink& diag, ParseOptions options = {});
  ~Parser();
  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;

  /// Parses a file ("-" is stdin; gzip is read transparently). False if any
  /// error was reported meanwhile (also by the target).
  bool ParseFile(const std::string& path);
  /// Parses RIB text; `name` labels its diagnostics. False as for ParseFile.
  bool ParseString(std::string_view text, const std::string& name);

  /// The declarations in force (predeclared plus Declare'd).
  const Declarations& Dictionary() const { return decls_; }
  /// The current archive search path.
  const std::vector<std::string>& ArchivePath() const { return archivePath_; }

 private:
  struct ScalarValue;
  struct BasisSteps {
    int u = 3;
    int v = 3;
  };

  void BeginTop();
  bool EndTop();
  void ParseSource(ByteSource& source, std::shared_ptr<const std::string> file, std::string dir);
  void ParsePath(const std::string& path, const Location* from);
  void Run();
  const Token& Tok() const;
  void Advance();
  void SkipToNextRequest();
  bool ParseRequest(RequestId id, int line);
  void Recycle();
  Arg& NewArg(Arg::Kind kind);
  Parameter& NewParam();
  bool ParseArgs(std::string_view signature);
  bool ParseScalar(char letter, int argNumber);
  bool FinishScalars();
  bool ParseArrayArg(char letter, int count, int argNumber);
  bool ParseParams();
  bool ReadParamValue(Parameter& p);
  bool ReadUndeclaredValue(Parameter& p);
  bool ReadWrittenValue(Parameter& p, int line);
  void WarnOncePerRender(const std::string& key, const Location& loc, const std::string& message);
  bool ReadFloats(std::vector<float>* out);
  bool ReadInts(std::vector<int>* out, int argNumber, const std::string* paramName);
  bool ReadStrings(std::vector<std::string>* out);
  bool SkipValue();
  bool ExpectEndOfRequest();
  bool Unexpected(const std::string& expected);
  bool ArrayFailure(int openLine, const char* expected);
  void Fail(int line, const std::string& message);
  void Fail(const Location& loc, const std::string& message);
  void CheckStrict();

  void Execute(const Request& request);
  void Dispatch(const Request& request);
  bool ApplyDeclare(const Request& request);
  bool ApplyBasis(const Request& request);
  void ApplyOption(const Request& request);
  void ReadArchive(const Request& request);
  /// A replayed request's parameters that had no declaration when it was
  /// recorded, typed by the declarations now in force as reading them
  /// here would type them; false (with an error) when one's values do not
  /// fit its declaration now, and the request is dropped.
  bool TypeReplayed(Request& request);
  void EmitStructure(std::string_view text, int line);
  void FlushStructure();

  Target& target_;
  DiagnosticSink& diag_;
  ParseOptions options_;
  Declarations decls_;
  std::vector<std::string> archivePath_;
  std::vector<BasisSteps> basis_;
  int colorSamples_ = 3;

  // The file being read and the directory of the including file.
  Lexer* lex_ = nullptr;
  std::string dir_;
  int depth_ = 0;
  int topLevel_ = 0;
  std::vector<std::string> includeStack_;
  std::vector<std::string> replayStack_;
  int errorsAtStart_ = 0;
  size_t replayed_ = 0;
  bool aborted_ = false;

  // The request being parsed and its scratch state.
  Request req_;
  bool inRequest_ = false;
  std::vector<Arg> argPool_;
  std::vector<Parameter> paramPool_;
  std::vector<ScalarValue> pending_;
  size_t pendingPos_ = 0;
  std::string nameScratch_;
  std::vector<std::pair<std::string, int>> structure_;
  std::set<std::string> warned_;  ///< warnings given since the last WorldEnd

  // Inline archives: the ones defined and the one being recorded.
  std::map<std::string, std::shared_ptr<const std::vector<Request>>, std::less<>> archives_;
  bool recording_ = false;
  int recordDepth_ = 0;
  std::string recordName_;
  Location recordLoc_;
  std::vector<Request> recorded_;
};

}  // namespace rib
