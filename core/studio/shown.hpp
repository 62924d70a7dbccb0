#pragma once
// What the paper shows: the sketch layer, the extreme being edited, the in-between at the
// channel sliders' values (view only), or the animation frame through the camera (view only).
#include "core/base/name_table.hpp"

namespace ink {

enum class Shown { Sketch, Extreme, Inbetween, Camera };

inline constexpr NameTable<Shown, 4> kShownNames{
    "what the paper shows",
    {{{Shown::Sketch, "sketch"}, {Shown::Extreme, "extreme"}, {Shown::Inbetween, "inbetween"}, {Shown::Camera, "camera"}}}};

inline std::string_view toName(Shown s) { return kShownNames.name(s); }

/// Whether the pen, eraser and select tools have a drawing to work on.
inline bool drawable(Shown s) { return s == Shown::Sketch || s == Shown::Extreme; }

}  // namespace ink
