#pragma once
// Execution counters of the interpreter, per instruction and per source
// line. Counting is off unless a Profile is attached to the grid; the
// interpreter then runs a separately instantiated dispatch loop.

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "slvm/program.h"

namespace slvm::vm {

/// Counters of one instruction (or one source line when aggregated).
struct InstructionCounters {
    uint64_t executions = 0;        ///< times the instruction ran (once per grid for uniform ones)
    uint64_t uniformExecutions = 0; ///< runs that computed one value for the grid
    uint64_t varyingExecutions = 0; ///< runs that computed one value per active point
    uint64_t activePoints = 0;      ///< sum of active points over the runs
    uint64_t gridPoints = 0;        ///< sum of grid sizes over the runs
    uint64_t nanoseconds = 0;       ///< time spent in the instruction
    /// Value checks of the profiled loop (not counts: they do not depend on
    /// how many grids ran, only on whether some grid did, so merges in any
    /// order agree): a varying run read a varying source register, and on
    /// some grid such a source held different values at the active points.
    bool varyingInput = false;
    bool inputsDiffer = false;
    /// Adds another counter set.
    void Add(const InstructionCounters& o);
};

/// Counters of one shader program.
struct ShaderProfile {
    std::string name;                           ///< shader name
    std::string file;                           ///< its main source file ("" when unknown)
    const Program* program = nullptr;           ///< the program counted (may be gone after a merge)
    std::vector<InstructionCounters> instructions; ///< indexed like Program::code
    std::vector<int> lines;                     ///< source line of each instruction
    std::vector<std::string_view> ops;          ///< mnemonic of each instruction (static strings)
    std::vector<std::string> files;             ///< Program::files: the source and its headers
    std::vector<int> fileOf;                    ///< file index of each instruction
    std::vector<int> match;                     ///< Instruction::match of each instruction
    std::vector<std::string> callee;            ///< built-in of each call instruction ("" otherwise)
    std::vector<CodeHint> hints;                ///< Program::hints
    /// Instructions whose inputs the profiled loop checks for one value at
    /// every point: those of the hint sites that need it (not every varying
    /// instruction, which would cost a pass over each operand per grid).
    std::vector<char> checkInputs;
    uint64_t runs = 0;                          ///< grids the shader ran on
    uint64_t points = 0;                        ///< points of those grids
    /// A source line of one of the files.
    struct Line {
        int file = 0; ///< index into files
        int line = 0;
        auto operator<=>(const Line&) const = default;
    };
    /// Counters summed per source line, by (file, line).
    std::vector<std::pair<Line, InstructionCounters>> ByLine() const;
    /// Counters of all instructions together.
    InstructionCounters Total() const;
};

/// Counters of every shader run with this profile attached.
struct Profile {
    std::deque<ShaderProfile> shaders; ///< stable addresses: runs nest (lights inside surfaces)
    /// The entry of a program, created on first use.
    ShaderProfile& For(const Program& prog);
    /// Human-readable table per shader: per line and per instruction.
    std::string ToText() const;
    /// JSON document {"shaders":[{"name":..,"instructions":[..],"lines":[..]}]}.
    std::string ToJson() const;
    /// Adds the counters of other (one thread's profile) into this one. A
    /// shader is matched by name, file and code, never by address, so
    /// profiles outlive their programs; the result is kept sorted by
    /// (name, file), which makes it independent of the order of merges.
    void Merge(const Profile& other);
    /// The n source lines with the most time, all shaders together, one line
    /// of text each ("shader file:line  time  executions  active%").
    std::string TopLines(size_t n) const;
};

} // namespace slvm::vm
