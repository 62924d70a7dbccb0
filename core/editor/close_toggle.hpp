#pragma once
// Closing and opening strokes by command (the L key), not by drawing: a stroke whose ends the
// pen did not bring together (a C left open on purpose, a gap closed later) is closed here.
#include <optional>

#include "core/editor/editor.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// `s` closed: ends that meet within `snapDistance` (scene px) are snapped together, a wider gap
/// is bridged by a straight piece (and a raw sample at the start, so a later correction keeps
/// it); filled when the brush fills closed strokes. Nullopt when it cannot close (a dot) or
/// already is closed.
std::optional<Stroke> closedStroke(const Stroke& s, const Brush& brush, double snapDistance);

/// `s` open, without its fill; nullopt when it is open already. The path keeps its shape.
std::optional<Stroke> openedStroke(const Stroke& s);

}  // namespace ink
