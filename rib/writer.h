#pragma once
// The RIB writer (catrib): a Target that prints every request on one line in
// a canonical form, so that parsing its output and writing it again gives
// identical text.
//
// Canonical form:
//  - the request name, then the positional arguments: scalars bare, arrays
//    always bracketed, strings quoted with \" \\ \n \t \r and \ooo escapes;
//  - then each parameter as its full inline declaration and a bracketed
//    array: "uniform float Kd" [0.5], "vertex point P" [0 0 0 ...]; a
//    parameter the parser kept undeclared (Parameter::declared false) has
//    no type to declare and is written under its bare name ("amount" [0.2]),
//    which reads back the same way;
//  - floats in the shortest form that reads back to the same float.
//  - Declare is written as it came ("Declare "Kd" "uniform float""), even
//    though every parameter carries its declaration inline, so that a reader
//    of the output sees the same dictionary.
//  - ArchiveRecord "structure" "text" (what the parser makes of a "##text"
//    line when keepStructureComments is set) is written back as "##text";
//    other ArchiveRecords are written as requests.

#include <cstdio>
#include <string>

#include "rib/request.h"

namespace rib {

/// Appends the canonical text of a float (shortest round-trip form).
void AppendFloat(std::string* out, float value);
/// Appends a quoted, escaped RIB string.
void AppendQuoted(std::string* out, std::string_view text);
/// Appends the canonical one-line form of a request (without the newline).
void AppendRequest(std::string* out, const Request& request);

/// Writes requests as canonical RIB lines to a FILE* or appends them to a string.
class Writer : public Target {
 public:
  /// Writes to `file` (not closed by the writer).
  explicit Writer(std::FILE* file) : file_(file) {}
  /// Appends to `text`.
  explicit Writer(std::string* text) : text_(text) {}
  ~Writer() override;

  /// Writes one request as a line.
  void Handle(const Request& request) override;
  /// Flushes buffered output to the file.
  void Flush();

 private:
  std::FILE* file_ = nullptr;
  std::string* text_ = nullptr;
  std::string buffer_;
};

}  // namespace rib
