#pragma once
// The app module: one Editor, its FrameBuilder, the WebGL2 backend and the project file, behind
// the small surface the embind bindings expose to the page (wasm/bindings.cpp). Composition
// only: every algorithm lives in core/.
#include <cstdint>
#include <memory>
#include <string>

#include "core/edit/editor.hpp"
#include "core/render/frame_builder.hpp"

namespace ink {

class GlBackend;

struct AppLoadResult {
  bool ok = false;
  std::string error;  // empty when ok
};

struct AppStats {
  int strokes = 0;
  int drawCalls = 0;       // draw commands of the last frame
  double coreFrameMs = 0;  // core work of the last frame: pointer batches since the frame
                           // before, plus building its render data (not the GL calls)
};

class App {
 public:
  App();
  ~App();

  /// Creates the WebGL2 context on the canvas (CSS selector). Without it (node tests) frames
  /// are still built, just not drawn.
  bool init(const std::string& canvasSelector);
  /// `records` points at `count` pointer records of pointer_record::kSize doubles in wasm memory.
  void pointer(std::uintptr_t records, int count);
  /// Builds this frame's render data and draws it.
  void frame();
  void resize(double cssWidth, double cssHeight, double devicePixelRatio);

  void setView(double panX, double panY, double zoom);
  const View& view() const;
  void fitToDrawing();

  void setTool(Tool tool);
  Tool tool() const;
  Brush& brush();
  void setEraser(EraserMode mode, double radiusCssPx);
  void setShowCurveStructure(bool on);

  bool undo();
  bool redo();
  bool canUndo() const;
  bool canRedo() const;

  int selectionCount() const;
  void selectAll();
  void clearSelection();
  void deleteSelection();
  void duplicateSelection();
  void setSelectionColor(Rgba color);
  void scaleSelectionWidth(double factor);

  std::string saveProject() const;
  /// On failure nothing changes.
  AppLoadResult loadProject(const std::string& text);
  void newProject();
  std::uint64_t documentRevision() const;
  const Document& document() const;

  AppStats stats() const;

 private:
  Editor editor_;
  FrameBuilder frames_;
  std::unique_ptr<GlBackend> gl_;
  double pendingCoreMs_ = 0;
  AppStats last_;
};

}  // namespace ink
