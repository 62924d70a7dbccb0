#pragma once
// What the paper shows: the sketch layer, the extreme being edited, the in-between at the
// channel sliders' values (drawn on, it becomes an extreme there: Editor::targetInbetween), or
// the animation frame through the camera (view only).
#include "core/base/name_table.hpp"

namespace ink {

enum class Shown { Sketch, Extreme, Inbetween, Camera };

inline constexpr NameTable<Shown, 4> kShownNames{
    "what the paper shows",
    {{{Shown::Sketch, "sketch"}, {Shown::Extreme, "extreme"}, {Shown::Inbetween, "inbetween"}, {Shown::Camera, "camera"}}}};

inline std::string_view toName(Shown s) { return kShownNames.name(s); }

/// Whether the pen, eraser and select tools may work on what is shown (an in-between only while
/// the studio has it ready to become an extreme: Studio::canDraw).
inline bool drawable(Shown s) { return s != Shown::Camera; }

}  // namespace ink
