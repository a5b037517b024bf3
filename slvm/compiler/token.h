#pragma once
// Tokens of the Shading Language.

#include "slvm/compiler/diagnostics.h"

#include <string>
#include <string_view>

namespace slvm::compiler {

/// Token kinds. Keywords are listed between KwFirst_ and KwLast_.
enum class Tok {
    End, Identifier, Number, String,
    // punctuation and operators
    LParen, RParen, LBrace, RBrace, LBracket, RBracket, Semicolon, Comma,
    Plus, Minus, Star, Slash, Caret, Dot, Question, Colon, Not,
    Assign, PlusAssign, MinusAssign, StarAssign, SlashAssign,
    Eq, Ne, Lt, Le, Gt, Ge, AndAnd, OrOr,
    // not SL, recognised to report them clearly
    Percent, Amp, Pipe, Tilde, PlusPlus, MinusMinus, BadAssignOp, Shift,
    // keywords
    KwFirst_,
    KwSurface = KwFirst_, KwDisplacement, KwLight, KwVolume, KwImager,
    KwFloat, KwColor, KwPoint, KwVector, KwNormal, KwMatrix, KwString, KwVoid,
    KwUniform, KwVarying, KwOutput, KwExtern,
    KwIf, KwElse, KwWhile, KwFor, KwBreak, KwContinue, KwReturn,
    KwIlluminance, KwIlluminate, KwSolar,
    KwLast_ = KwSolar,
    Error
};

/// One token with its source location.
struct Token {
    Tok kind = Tok::End;
    std::string text;   ///< spelling (string literals: the unescaped value)
    double number = 0;  ///< value of a Number
    SourceLoc loc;
    SourceLoc end; ///< just after the token's last character
};

/// How a token kind is written, for messages ("'+'", "identifier").
std::string TokName(Tok t);

/// Precedence level of an SL binary operator, 0 (||) to kBinaryLevels-1
/// (the dot product); -1 for other tokens.
int BinaryLevel(Tok t);
/// Number of binary precedence levels.
inline constexpr int kBinaryLevels = 8;

} // namespace slvm::compiler
