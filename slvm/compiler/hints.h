#pragma once
// The compiler's part of the shader profile's hints (slvm/hints.def): the
// sites in the optimised body where a change could make code uniform or
// move it out of a loop. The profile sizes each site with the counts of
// the instructions it lists and gives the hint only when they cost time.

#include "slvm/compiler/codegen.h"

namespace slvm::compiler {

/// Records the hint sites of the body in out.hints. b is the builder that
/// Finalize turned into out (its body segment is out's body, instruction for
/// instruction); storage classes must be final.
void FindHintSites(const ProgramBuilder& b, Program& out);

} // namespace slvm::compiler
