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
  if (count <= 0 || !(canDraw() || posing())) return;
  double start = nowMs();
  syncPoseContext();
  editor_.pointer(reinterpret_cast<const double*>(records), std::size_t(count));
  pendingCoreMs_ += nowMs() - start;
}

void App::frame() {
  double start = nowMs();
  sync();
  syncPoseContext();
  std::uint64_t revision = 0;
  evaluateMs_ = 0;
  const Document& shown = shownDocument(revision);
  shownDoc_ = &shown;
  const Stroke* live = canDraw() ? editor_.liveStroke() : nullptr;
  static const Overlay kNoOverlay;
  // The Pose tool's bones show over the camera's picture.
  const Overlay& overlay = canDraw() || posing() ? editor_.overlay() : kNoOverlay;
  frames_.useTips(&editor_.document().tips, editor_.documentRevision());  // also for copied drawings
  const RenderFrame& f = frames_.build(shown, revision, live, overlay, editor_.view());
  last_.coreFrameMs = pendingCoreMs_ + (nowMs() - start);
  last_.evaluateMs = evaluateMs_;
  pendingCoreMs_ = 0;
  last_.drawCalls = int(f.commands.size());
  last_.strokes = int(editor_.document().strokes.size());
  last_.shownStrokes = int(shown.strokes.size());
  last_.dabs = int(f.dabs.dabs.size());
  last_.brushStrokes = int(f.brushes.size());
  if (gl_) gl_->draw(f);
  last_.gpuDrawCalls = gl_ ? gl_->lastDrawCalls() : 0;
}

bool App::posing() const { return cameraView_ && editor_.tool() == Tool::Pose; }

bool App::canDraw() const {
  if (cameraView_) return false;
  if (selected_.empty()) return true;
  return editor_.target().modelId == selected_;
}

const Stroke* App::shownStroke(int i) const {
  if (!shownDoc_ || i < 0 || std::size_t(i) >= shownDoc_->strokes.size()) return nullptr;
  return &shownDoc_->strokes[std::size_t(i)];
}

const Document& App::shownDocument(std::uint64_t& revision) {
  const Document& doc = editor_.document();
  Shown now;
  now.revision = editor_.documentRevision();
  now.target = editor_.target();
  const DocumentModel* m = model(selected_);
  if (cameraView_) {
    now.mode = 3;
    now.frame = frame_;
    now.onionBefore = onionBefore_;
    now.onionAfter = onionAfter_;
    now.onionOpacity = onionOpacity_;
  } else if (!m) {
    now.mode = 0;
  } else {
    now.model = selected_;
    now.mode = now.target.modelId == selected_ ? 1 : 2;
    if (now.mode == 2) now.coords = coords_[selected_];
  }
  if (!(now == shown_)) {
    shown_ = now;
    ++renderRevision_;
    double start = nowMs();
    if (now.mode == 1) {
      // The extreme being edited: its visible curves, hidden ones faint so they can be found.
      scratch_.strokes.clear();
      for (const Stroke& c : editor_.targetCurves()) {
        scratch_.strokes.push_back(c);
        if (!c.visible) {
          Stroke& faint = scratch_.strokes.back();
          faint.visible = true;
          faint.style.color.a *= 0.15f;
          if (faint.style.fill) faint.style.fill->a *= 0.15f;
        }
      }
    } else if (now.mode == 2) {
      showInbetween(*m);
    } else if (now.mode == 3) {
      showAnimation();
    }
    evaluateMs_ = nowMs() - start;
  }
  revision = renderRevision_;
  if (now.mode == 0) return doc;
  scratch_.paper = doc.paper;
  return scratch_;
}

void App::showInbetween(const Model& m) {
  if (cachedModel_ != m.id || cachedRevision_ != editor_.documentRevision()) {
    inbetweens_.build(m);
    cachedModel_ = m.id;
    cachedRevision_ = editor_.documentRevision();
  }
  inbetweens_.evaluate(coords_[m.id], scratch_.strokes);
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
void App::transformSelection(double dx, double dy, double rotateDeg, double scaleX, double scaleY) {
  if (!canDraw()) return;
  editor_.transformSelection(dx, dy, rotateDeg, scaleX, scaleY);
}

std::string App::saveProject() const { return ink::saveProject(editor_.document()); }

AppLoadResult App::loadProject(const std::string& text) {
  LoadResult r = ink::loadProject(text);
  if (!r.ok) return {false, r.error.empty() ? "the file could not be read" : r.error};
  editor_.replaceDocument(std::move(r.document));
  resetView();
  return {true, {}};
}

void App::newProject() {
  editor_.replaceDocument(Document{});
  resetView();
}

void App::resetView() {
  selected_.clear();
  coords_.clear();
  cameraView_ = false;
  frame_ = 0;
  cachedModel_.clear();
  evaluatorReady_ = false;
  shown_ = Shown{};
  poseInstance_.clear();
  poseContext_ = "-";
  rigModel_.clear();
}
std::uint64_t App::documentRevision() const { return editor_.documentRevision(); }
const Document& App::document() const { return editor_.document(); }

AppStats App::stats() const { return last_; }

}  // namespace ink
