#pragma once
// Storage-class inference (uniform/varying) on the generated code, and the
// SL rules that depend on it.

#include "slvm/compiler/codegen.h"
#include "slvm/compiler/symbols.h"

namespace slvm::compiler {

/// Infers which registers are varying: a value computed from anything
/// varying is varying, and a variable assigned under a varying condition
/// is varying. Locals declared without a storage class are inferred;
/// declared ones, parameters and globals keep theirs. With diags non-null
/// reports varying values stored into uniform variables and uniform
/// variables assigned under varying conditions. Sets Register::varying.
void InferStorage(ProgramBuilder& b, Diagnostics* diags);

/// Reports globals the shader type does not have, and assignments to
/// globals it may only read.
void CheckGlobalWrites(const ProgramBuilder& b, Diagnostics& diags);

} // namespace slvm::compiler
