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

void Page::resize(double cssWidth, double cssHeight, double devicePixelRatio) {
  studio.resize(cssWidth, cssHeight, devicePixelRatio);
  const View& v = studio.view();
  if (gl && v.widthCss == cssWidth && v.heightCss == cssHeight)
    gl->resize(devicePx(cssWidth, devicePixelRatio), devicePx(cssHeight, devicePixelRatio));
}

}  // namespace ink
