// App: the brush tips of the page's tip picker (load a PNG, rename, remove). The checks and the
// undoable edits are the Editor's; this only adapts them. Choosing the tip the brush paints with
// is setBrushStyle's (app_brush.cpp).
#include "wasm/app.hpp"

namespace ink {

std::string App::addBrushTip(const std::string& name, const std::string& png) {
  auto r = editor_.addBrushTip(name, png);
  return done(r) ? r.value() : std::string();
}

bool App::renameBrushTip(const std::string& tipId, const std::string& name) {
  return done(editor_.renameBrushTip(tipId, name));
}

bool App::removeBrushTip(const std::string& tipId) {
  return done(editor_.removeBrushTip(tipId));  // the Editor puts the brush back to the round tip
}

const BrushTip* App::brushTip(const std::string& tipId) const {
  for (const BrushTip& t : editor_.document().tips) {
    if (t.id == tipId) return &t;
  }
  return nullptr;
}

}  // namespace ink
