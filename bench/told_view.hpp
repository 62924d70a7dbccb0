#pragma once
// The editor's sketch layer as a drawing view that says how its strokes changed since the last
// view, from the history's journal: what the studio's ShownDrawing hands the render caches, for
// kernels that drive the editor and a FrameBuilder without the studio.
#include <cstdint>

#include "core/doc/history.hpp"
#include "core/editor/editor.hpp"
#include "core/render/drawing_view.hpp"

namespace ink::bench {

class ToldView {
 public:
  const DrawingView& of(const Editor& ed) {
    const std::uint64_t revision = ed.documentRevision();
    if (made_ && revision == documentRevision_) return view_;
    auto steps = made_ ? ed.history().drawingSteps(DrawingRef{}, documentRevision_, revision) : std::nullopt;
    view_ = DrawingView{};
    view_.strokes = StrokeRuns(ed.document().strokes);
    view_.paper = ed.document().paper;
    view_.revision = ++viewRevision_;
    view_.tipsRevision = revision;
    if (steps) changes_.add(view_.revision, *steps);
    else changes_.reset(view_.revision);
    view_.changes = &changes_;
    documentRevision_ = revision;
    made_ = true;
    return view_;
  }

 private:
  DrawingView view_;
  DrawingChanges changes_;
  std::uint64_t documentRevision_ = 0, viewRevision_ = 0;
  bool made_ = false;
};

}  // namespace ink::bench
