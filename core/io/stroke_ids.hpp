#pragma once
// Fresh ids are "<letter><nextId>" (Document::newStrokeId "s12", Document::newId 'm', 'p', 'e',
// 'c', 'i', 'g', 't', 'b', 'o'). A file whose nextId would hand out an id already in use is not refused: nextId is
// raised past every such id, on save and load.
#include <cstdint>
#include <vector>

#include "core/doc/document.hpp"

namespace ink::io {

/// Largest nextId a file holds: 2^53, exact as a JavaScript number.
inline constexpr std::uint64_t kMaxNextId = std::uint64_t(1) << 53;

/// The smallest next id >= claimed (and >= 1) that no "<letter><N>" id among strokes could
/// collide with, capped at kMaxNextId (ids numbered beyond it are left out).
std::uint64_t safeNextId(const std::vector<Stroke>& strokes, std::uint64_t claimed);
/// The same over every id of the document: sketch strokes, models, their channels, parts,
/// extremes, curves, groups, bones and order overrides, the scene's instances, the sketch layer's groups and the tips.
std::uint64_t safeNextId(const Document& doc, std::uint64_t claimed);

}  // namespace ink::io
