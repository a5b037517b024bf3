#pragma once
// Conditional RIB (RenderMan 16's IfBegin/ElseIf/Else/IfEnd): the subset of
// its expression language this renderer evaluates. An expression compares
// variables and literals:
//   $user:NAME or $NAME   Attribute "user" NAME of the current attributes when
//                         it is set, else Option "user" NAME (a string or the
//                         first number); $Attribute:user:NAME and
//                         $Option:user:NAME name one of the two; $Frame is the
//                         frame number
//   'text', "text", 1.5   literals
//   == != < > <= >=       comparisons (strings compare as text, numbers as
//                         numbers; a string and a number are unequal)
//   =~ 'pattern'          a POSIX extended regular expression that matches
//                         part of the string (a number matches nothing)
//   defined(NAME)         whether the variable has a value
//   ! && || ( )           logic; a bare value is true when non-zero/non-empty
// Anything else (functions other than defined(), arithmetic) is an error
// the caller reports.

#include <functional>
#include <string>
#include <string_view>

namespace reyes {

/// The value of a variable of a condition, or undefined.
struct ConditionValue {
  bool defined = false;
  bool isString = false;
  std::string text;    ///< when isString
  double number = 0;   ///< otherwise
};

/// Looks a variable up by its name without the '$' ("user:pass", "Frame").
using ConditionLookup = std::function<ConditionValue(std::string_view name)>;

/// Evaluates `expression`; false with `error` set when it is malformed or
/// uses what this subset does not have (then `result` is untouched).
bool EvaluateCondition(std::string_view expression, const ConditionLookup& lookup, bool* result,
                       std::string* error);

}  // namespace reyes
