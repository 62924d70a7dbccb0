#pragma once
// The embind class the page uses ("Studio", wasm/page.hpp), bound one area per file. Each
// function converts its arguments, calls one studio function and converts the result with the
// generic converter (wasm/marshal.hpp). web/src/core_names.js lists every name; a node test
// checks the module exports exactly those.
#include <emscripten/bind.h>

#include "core/studio/studio_names.hpp"
#include "wasm/marshal.hpp"
#include "wasm/page.hpp"

namespace ink {

using StudioClass = emscripten::class_<Page>;

void bindFrames(StudioClass& c);    // bind_frames.cpp: input, frames, view, tools, pen, history, selection, files
void bindSnapshot(StudioClass& c);  // bind_snapshot.cpp
void bindModels(StudioClass& c);    // bind_models.cpp
void bindTimeline(StudioClass& c);  // bind_timeline.cpp
void bindBrushes(StudioClass& c);   // bind_brushes.cpp
void bindGroups(StudioClass& c);    // bind_groups.cpp
void bindSkeleton(StudioClass& c);  // bind_skeleton.cpp
void bindExport(StudioClass& c);    // bind_export.cpp
void bindAutosave(StudioClass& c);  // bind_autosave.cpp
void bindTrees(StudioClass& c);     // bind_trees.cpp
void bindFacesBlend(StudioClass& c);  // bind_faces_blend.cpp
void bindFacesGenerate(StudioClass& c);  // bind_faces_generate.cpp
void bindFacesGroups(StudioClass& c);  // bind_faces_groups.cpp
void bindGas(StudioClass& c);       // bind_gas.cpp
void bindApprox(StudioClass& c);    // bind_approx.cpp
void bindExtremeTiles(StudioClass& c);  // bind_extreme_tiles.cpp

}  // namespace ink
