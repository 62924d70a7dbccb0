#pragma once
// A tool as a small state machine: the editor hands it one decoded pointer event at a time.
#include "core/editor/edit_context.hpp"
#include "core/editor/pointer_event.hpp"
#include "core/render/overlay.hpp"

namespace ink {

class ToolState {
 public:
  virtual ~ToolState() = default;
  /// A gesture begins (pointer down with a usable position).
  virtual void down(EditContext& ctx, const PointerEvent& e) = 0;
  virtual void move(EditContext& ctx, const PointerEvent& e) = 0;
  /// The gesture ends and commits its edit.
  virtual void up(EditContext& ctx, const PointerEvent& e) = 0;
  /// The gesture is abandoned; the document is as before it.
  virtual void cancel(EditContext& ctx) = 0;
  /// Pointer moving with no button down.
  virtual void hover(EditContext&, const PointerEvent&) {}
  /// Provisional samples, valid until the next batch.
  virtual void predicted(EditContext&, const PointerEvent&) {}
  /// Called once at the start of every batch and once at its end.
  virtual void beginBatch(EditContext&) {}
  virtual void endBatch(EditContext&) {}
  virtual bool active() const = 0;
  virtual const Stroke* liveStroke() const { return nullptr; }
  /// Adds what the tool wants shown (scene px).
  virtual void drawOverlay(const EditContext&, Overlay&) const {}
};

}  // namespace ink
