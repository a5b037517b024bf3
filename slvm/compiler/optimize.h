#pragma once
// Optimisation of generated code and assembly of the final Program.

#include "slvm/compiler/codegen.h"

namespace slvm::compiler {

/// Which optimisations run (all by default; tests switch some off).
struct OptimizeOptions {
    bool fold = true;     ///< constant folding and propagation, constant conditions
    bool dce = true;      ///< dead-code elimination, empty-structure removal, copy coalescing
    bool hoist = true;    ///< move uniform computations out of varying regions
};

/// Whether op is structured control flow (an opener, a closer, else,
/// looptest, loopnext, break, continue, fnreturn) rather than data.
bool IsControl(Opcode op);

/// Whether ins computes its one destination from its sources alone (no
/// output arguments, no lights, no printf): it may move or be computed once.
bool PureComputation(const Program& prog, const Instruction& ins);

/// The one register ins writes, or -1 (none or several).
int SingleDest(const Program& prog, const Instruction& ins);

/// Optimises the segments in place. Storage classes must have been inferred.
void Optimize(ProgramBuilder& b, const OptimizeOptions& options);

/// Joins the segments into Program::code, records parameter default ranges
/// (or constant defaults), drops unused registers, computes the globals read
/// and written and whether derivatives are needed, and links the program.
Program Finalize(ProgramBuilder& b, const std::vector<std::string>& files);

} // namespace slvm::compiler
