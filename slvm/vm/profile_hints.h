#pragma once
// What to change in a shader: the hints of slvm/hints.def, decided from a
// profile's counts and value checks and the compiler's hint sites, each
// with the time it would save.

#include "slvm/vm/profile.h"

#include <string>
#include <vector>

namespace slvm::vm {

/// A change the profile suggests for one shader.
struct ProfileHint {
    HintKind kind = HintKind::uniform_variable;
    ShaderProfile::Line where;      ///< the line to change
    std::string subject;            ///< the variable, expression or built-in concerned
    std::string text;               ///< the hint in words: what was measured, the change, its saving
    uint64_t savedNanoseconds = 0;  ///< estimated time the change would save over the profiled render
    double share = 0;               ///< kind's measured share (for uniform_variable: of the line's varying executions that become uniform; sparse_if: active points), 0..1
};

/// The least share of its shader's time a hint must save to be given.
inline constexpr double kHintMinShare = 0.005;

/// The hints for one shader that save at least minShare of its time (0:
/// every site its counts size, whatever time was measured), the
/// largest saving first.
std::vector<ProfileHint> FindHints(const ShaderProfile& shader, double minShare = kHintMinShare);

} // namespace slvm::vm
