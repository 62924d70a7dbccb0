#pragma once
// What the expression generator remembers of a version it made (Extreme::generated): a
// fingerprint of the emotion channel's parts' curves as generated. Regenerating compares it
// with the curves as they are now: equal, the version is still the generator's own (it may be
// replaced); different, the animator edited it (it is kept).
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace ink {

/// A 64-bit FNV-1a fingerprint over the curves of the parts `partIds` in the extreme's drawing order: id,
/// visibility, closed, line and fill colour, control points, widths and opacities. Numbers are
/// hashed on the project file's grid (1/1000 px, 1/10000 of an opacity or colour channel), so
/// a saved and reopened project gives the same fingerprint.
std::uint64_t expressionFingerprint(const Model& m, const Extreme& e, const std::vector<std::string>& partIds);

/// "16 hex digits", as the file writes it.
std::string fingerprintText(std::uint64_t fingerprint);

}  // namespace ink
