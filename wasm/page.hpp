#pragma once
// What the bindings hand to the page: the studio and the WebGL2 backend that draws its frames.
// The studio decides everything; the backend only uploads and draws the render data.
#include <memory>
#include <string>

#include "core/studio/studio.hpp"
#include "wasm/gl_backend.hpp"

namespace ink {

struct Page {
  Studio studio;
  std::unique_ptr<GlBackend> gl;  // null without a canvas (node tests): frames are built, not drawn
  std::unique_ptr<GlBackend> outputGl;  // the output's canvas (exports), made on first use

  /// Creates the WebGL2 context on the canvas (CSS selector); false without WebGL2.
  bool init(const std::string& canvasSelector);
  /// Builds this frame's render data and draws it.
  void frame();
  Result<> resize(double cssWidth, double cssHeight, double devicePixelRatio);
  /// Draws output frame `frame` on the output canvas (CSS selector; its context is made on the
  /// first call), sized to the output; the page reads it back or encodes it from there.
  Result<> renderOutput(const std::string& canvasSelector, double frame);
};

}  // namespace ink
