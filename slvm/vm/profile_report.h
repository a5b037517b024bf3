#pragma once
// The shader profile for the people who write the shaders: a self-contained
// HTML page (each shader's source annotated line by line with its counts,
// the hottest lines of the render, the hints, plots as inline SVG) and a
// short summary for the terminal.

#include "slvm/vm/profile.h"
#include "slvm/vm/profile_hints.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace slvm::vm {

/// The report page as one HTML document that opens as a plain file: no
/// script, no network, no external style sheet or font. Source files are
/// read by the names the compiler recorded (relative to the current
/// directory); a file that cannot be read is reported as such in its block.
std::string ProfileReportHtml(const Profile& profile);

/// Finds the hints of one shader for the report (FindHints by default).
using HintFinder = std::function<std::vector<ProfileHint>(const ShaderProfile&)>;
/// The report page with the hints another finder gives (tests use this).
std::string ProfileReportHtml(const Profile& profile, const HintFinder& findHints);

/// Writes ProfileReportHtml to dir/index.html, creating dir; through a
/// temporary file, so a failed write leaves no half page. False, with the
/// reason in *error (when given), on failure.
bool WriteProfileReport(const Profile& profile, const std::string& dir, std::string* error);

/// The terminal summary: each shader by time, with its share of the
/// render's shading time, then its linesPerShader hottest lines with time,
/// share, uniform share and SIMD efficiency, and as many of its hints
/// (the largest savings).
std::string ProfileSummary(const Profile& profile, size_t linesPerShader = 3);

} // namespace slvm::vm
