#include "wasm/app.hpp"

#include <chrono>
#include <cmath>

#include "core/io/project_json.hpp"
#include "wasm/gl_backend.hpp"

namespace ink {
namespace {

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

App::App() = default;
App::~App() = default;

bool App::init(const std::string& canvasSelector) {
  auto gl = std::make_unique<GlBackend>();
  if (!gl->init(canvasSelector.c_str())) return false;
  gl_ = std::move(gl);
  const View& v = editor_.view();
  gl_->resize(int(std::lround(v.widthCss * v.devicePixelRatio)),
              int(std::lround(v.heightCss * v.devicePixelRatio)));
  return true;
}

void App::pointer(std::uintptr_t records, int count) {
  if (count <= 0) return;
  double start = nowMs();
  editor_.pointer(reinterpret_cast<const double*>(records), std::size_t(count));
  pendingCoreMs_ += nowMs() - start;
}

void App::frame() {
  double start = nowMs();
  const RenderFrame& f = frames_.build(editor_.document(), editor_.documentRevision(),
                                       editor_.liveStroke(), editor_.overlay(), editor_.view());
  last_.coreFrameMs = pendingCoreMs_ + (nowMs() - start);
  pendingCoreMs_ = 0;
  last_.drawCalls = int(f.commands.size());
  last_.strokes = int(editor_.document().strokes.size());
  if (gl_) gl_->draw(f);
}

void App::resize(double cssWidth, double cssHeight, double devicePixelRatio) {
  if (!(cssWidth > 0 && cssHeight > 0 && devicePixelRatio > 0)) return;
  View v = editor_.view();
  v.widthCss = cssWidth;
  v.heightCss = cssHeight;
  v.devicePixelRatio = devicePixelRatio;
  editor_.setView(v);
  if (gl_) gl_->resize(int(std::lround(cssWidth * devicePixelRatio)),
                       int(std::lround(cssHeight * devicePixelRatio)));
}

void App::setView(double panX, double panY, double zoom) {
  if (!std::isfinite(panX) || !std::isfinite(panY) || !(zoom > 0) || !std::isfinite(zoom)) return;
  View v = editor_.view();
  v.panX = panX;
  v.panY = panY;
  v.zoom = zoom;
  editor_.setView(v);
}

const View& App::view() const { return editor_.view(); }
void App::fitToDrawing() { editor_.fitToDrawing(); }

void App::setTool(Tool tool) { editor_.setTool(tool); }
Tool App::tool() const { return editor_.tool(); }
Brush& App::brush() { return editor_.brush(); }
void App::setEraser(EraserMode mode, double radiusCssPx) { editor_.setEraser(mode, radiusCssPx); }
void App::setShowCurveStructure(bool on) { editor_.setShowCurveStructure(on); }

bool App::undo() { return editor_.undo(); }
bool App::redo() { return editor_.redo(); }
bool App::canUndo() const { return editor_.canUndo(); }
bool App::canRedo() const { return editor_.canRedo(); }

int App::selectionCount() const { return int(editor_.selection().size()); }
void App::selectAll() { editor_.selectAll(); }
void App::clearSelection() { editor_.select({}); }
void App::deleteSelection() { editor_.deleteSelection(); }
void App::duplicateSelection() { editor_.duplicateSelection(); }
void App::setSelectionColor(Rgba color) { editor_.setSelectionColor(color); }
void App::scaleSelectionWidth(double factor) { editor_.scaleSelectionWidth(factor); }

std::string App::saveProject() const { return ink::saveProject(editor_.document()); }

AppLoadResult App::loadProject(const std::string& text) {
  LoadResult r = ink::loadProject(text);
  if (!r.ok) return {false, r.error.empty() ? "the file could not be read" : r.error};
  editor_.replaceDocument(std::move(r.document));
  return {true, {}};
}

void App::newProject() { editor_.replaceDocument(Document{}); }
std::uint64_t App::documentRevision() const { return editor_.documentRevision(); }
const Document& App::document() const { return editor_.document(); }

AppStats App::stats() const { return last_; }

}  // namespace ink
