#include "wasm/page.hpp"

#include <cmath>

namespace ink {
namespace {

int devicePx(double css, double dpr) { return int(std::lround(css * dpr)); }

}  // namespace

bool Page::init(const std::string& canvasSelector) {
  auto backend = std::make_unique<GlBackend>();
  if (!backend->init(canvasSelector.c_str())) return false;
  gl = std::move(backend);
  const View& v = studio.view();
  gl->resize(devicePx(v.widthCss, v.devicePixelRatio), devicePx(v.heightCss, v.devicePixelRatio));
  return true;
}

void Page::frame() {
  const RenderFrame& f = studio.frame();
  if (gl) gl->draw(f);
}

Result<> Page::renderOutput(const std::string& canvasSelector, double frame) {
  Result<const RenderFrame*> f = studio.outputFrame(frame);
  if (!f) return f.refusal();
  if (!outputGl) {
    auto backend = std::make_unique<GlBackend>();
    if (!backend->init(canvasSelector.c_str(), true)) return refuse("no WebGL2 for the output: " + backend->lastError());
    outputGl = std::move(backend);
  }
  const CameraOutput& o = studio.output();
  outputGl->resize(o.width, o.height);
  outputGl->draw(*f.value());
  return {};
}

Result<> Page::resize(double cssWidth, double cssHeight, double devicePixelRatio) {
  Result<> r = studio.resize(cssWidth, cssHeight, devicePixelRatio);
  if (r && gl) gl->resize(devicePx(cssWidth, devicePixelRatio), devicePx(cssHeight, devicePixelRatio));
  return r;
}

}  // namespace ink
