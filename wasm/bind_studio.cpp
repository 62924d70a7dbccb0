// The module's one class: the studio and its canvas (wasm/page.hpp), bound area by area.
#include "wasm/bind.hpp"

using namespace ink;

EMSCRIPTEN_BINDINGS(inkbetween) {
  StudioClass c("Studio");
  c.constructor<>();
  bindFrames(c);
  bindSnapshot(c);
  bindModels(c);
  bindTimeline(c);
  bindBrushes(c);
  bindGroups(c);
  bindSkeleton(c);
  bindExport(c);
  bindAutosave(c);
  bindTrees(c);
  bindFacesBlend(c);
  bindFacesGenerate(c);
  bindFacesGroups(c);
  bindGas(c);
  bindApprox(c);
  bindExtremeTiles(c);
}
