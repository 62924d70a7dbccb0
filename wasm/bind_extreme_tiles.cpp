// All extremes side by side (docs/approximate-3d.md): the mode on or off, and its tiles in
// canvas CSS px.
#include "wasm/bind.hpp"

namespace ink {

using js::toJs;

void bindExtremeTiles(StudioClass& c) {
  c.function("setExtremeTiles", +[](Page& p, bool on) { return toJs(p.studio.setExtremeTiles(on)); })
      .function("extremeTilesOn", +[](const Page& p) { return p.studio.extremeTilesOn(); })
      .function("extremeTileInfo", +[](Page& p) { return toJs(p.studio.extremeTileInfo()); });
}

}  // namespace ink
