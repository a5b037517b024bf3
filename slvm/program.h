#pragma once
// The compiled form of one SL shader: typed registers and a structured
// instruction stream. This is the only thing the compiler and the
// interpreter share; slo.h serialises it.

#include "slvm/program_type.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace slvm {

/// Every instruction of the virtual machine (see opcodes.def).
enum class Opcode : uint8_t {
#define OPCODE(name, operands, meaning) name##_,
#include "slvm/opcodes.def"
#undef OPCODE
    Count_
};

/// Per-opcode properties generated from opcodes.def.
struct OpcodeInfo {
    std::string_view name;     ///< mnemonic, e.g. "add"
    std::string_view operands; ///< operand letters (see opcodes.def)
    std::string_view meaning;  ///< one-line description
};

/// Properties of an opcode.
const OpcodeInfo& GetOpcodeInfo(Opcode op);
/// Opcode of a mnemonic; false when unknown.
bool OpcodeFromName(std::string_view name, Opcode& op);

/// The kind of shader a program implements.
enum class ShaderType : uint8_t { Surface, Displacement, Light, Volume, Imager };
/// SL keyword of a shader type.
std::string_view ShaderTypeName(ShaderType t);
/// Inverse of ShaderTypeName.
bool ShaderTypeFromName(std::string_view name, ShaderType& t);

/// What a register stands for.
enum class RegisterKind : uint8_t { Constant, Global, Parameter, Local, Temporary };
/// Lower-case name of a register kind ("const", "global", ...).
std::string_view RegisterKindName(RegisterKind k);

/// A compile-time value: floats for numeric types (components times array
/// length), strings for string types.
struct Value {
    std::vector<float> floats;
    std::vector<std::string> strings;
    bool operator==(const Value&) const = default;
};

/// One typed storage location; uniform registers hold one value per grid,
/// varying ones one per point.
struct Register {
    std::string name;          ///< variable name, global name, or "" for temporaries
    Type type;                 ///< element type and array length
    RegisterKind kind = RegisterKind::Temporary;
    bool varying = false;      ///< storage class after inference
    bool output = false;       ///< output parameter
    Value value;               ///< constants: the value; parameters: the constant default if any
};

/// One instruction: an opcode, operands (register numbers, immediates or
/// builtin indices, see opcodes.def) and where it came from.
struct Instruction {
    Opcode op = Opcode::nop_;
    std::vector<int32_t> args;
    int32_t file = 0;  ///< index into Program::files
    int32_t line = 0;  ///< source line
    int32_t col = 0;   ///< source column (not serialised meaning-critical)
    int32_t match = -1; ///< computed by Link: matching else/endif/endloop/... (-1 none)
};

/// A shader parameter: its register and the code that computes its default.
struct Parameter {
    int32_t reg = -1;
    int32_t initBegin = 0; ///< default-value code is [initBegin, initEnd) of Program::code
    int32_t initEnd = 0;
    std::string source; ///< the default as written (SL text), for descriptions; may be empty
};

/// A built-in function used by the program, named by its builtins.def entry.
struct BuiltinRef {
    std::string name;   ///< e.g. "mix"
    std::string ret;    ///< return type token, e.g. "c"
    std::string args;   ///< argument tokens, e.g. "c c f"
    std::string flags;  ///< flags letters, e.g. "D"
    bool operator==(const BuiltinRef&) const = default;
};

/// Kinds of speed-up hint the shader profile gives (see hints.def).
enum class HintKind : uint8_t {
#define HINT(name, source, title, change) name,
#include "slvm/hints.def"
#undef HINT
};

/// Properties of a hint kind generated from hints.def.
struct HintKindInfo {
    std::string_view name;   ///< e.g. "loop_invariant"
    bool compileTime;        ///< sites come from the compiler's analysis (Program::hints)
    std::string_view title;  ///< short label, e.g. "loop-invariant"
    std::string_view change; ///< the change to make, in words
};

/// Properties of a hint kind.
const HintKindInfo& GetHintKindInfo(HintKind kind);
/// Hint kind of a name; false when unknown.
bool HintKindFromName(std::string_view name, HintKind& kind);

/// A place where the compiler's analysis sees a speed-up that only the
/// run-time counts can size: the profile measures the instructions the
/// change affects and gives the hint when they cost something.
struct CodeHint {
    HintKind kind = HintKind::uniform_variable;
    int32_t file = 0, line = 0, col = 0; ///< where to make the change (a declaration, an expression)
    std::string subject;                 ///< the variable or the expression as written
    std::vector<int32_t> pcs;            ///< instructions the change would make uniform or move out
    int32_t anchor = -1;                 ///< loop_invariant: the loop or illuminance instruction
    bool operator==(const CodeHint&) const = default;
};

/// A compiled shader.
struct Program {
    static constexpr int kFormatVersion = 1; ///< bumped on incompatible changes

    ShaderType type = ShaderType::Surface;
    std::string name;
    std::vector<std::string> files;      ///< source file names, indexed by Instruction::file
    std::vector<Register> registers;
    std::vector<Parameter> parameters;   ///< in declaration order
    std::vector<BuiltinRef> builtins;
    std::vector<Instruction> code;       ///< parameter defaults first, then the body
    int32_t bodyBegin = 0;               ///< first instruction of the body
    std::vector<std::string> globalsRead;    ///< sorted global names the program reads
    std::vector<std::string> globalsWritten; ///< sorted global names the program writes
    bool needsDerivatives = false;       ///< some instruction differentiates (Du, area, filtered lookups...)
    std::vector<CodeHint> hints;         ///< sites of possible speed-ups, for the profile (never affect execution)

    /// Computes Instruction::match for every structured instruction; returns
    /// false (and an explanation) when the nesting is broken.
    bool Link(std::string* error = nullptr);
    /// Checks every operand against registers, builtins and signatures
    /// (used on untrusted .slo input); includes Link.
    bool Verify(std::string* error = nullptr);
    /// Whether the operand types of an instruction fit its opcode (see opcodes.def).
    bool CheckTypes(const Instruction& ins) const;
    /// Index of the parameter named name, or -1.
    int FindParameter(std::string_view paramName) const;
    /// Human-readable listing of the whole program.
    std::string Disassemble() const;
};

/// For each register operand of an instruction, calls f(reg, written).
/// Output call arguments are reported as written; "u" operands both ways.
template <typename F>
void ForEachRegister(const Program& prog, const Instruction& ins, F&& f);

/// True when a call of this built-in yields a varying result even from
/// uniform arguments (lights, random numbers, implicit s/t lookups...).
bool BuiltinImpliesVarying(const BuiltinRef& b);

/// True when builtin argument number i (0-based) of b is an output argument.
bool BuiltinArgIsOutput(const BuiltinRef& b, size_t i);

} // namespace slvm

#include "slvm/program_inl.h"
