// The panels' snapshot: the revision, and the parts that changed after a revision the page has.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindSnapshot(StudioClass& c) {
  c.function("snapshotRevision", +[](Page& p) { return double(p.studio.snapshotRevision()); })
      // {revision, tools?, selection?, playhead?, models?, sortingOrder?, scene?, tips?, groups?,
      // atFrame?}: only the parts stamped after `since`.
      .function("snapshotSince", +[](Page& p, double since) {
        const StudioSnapshot& s = p.studio.snapshot();
        val o = val::object();
        o.set("revision", double(s.revision));
        auto part = [&](const char* name, const auto& stamped) {
          if (double(stamped.stamp) > since) o.set(name, toJs(stamped.value));
        };
        part("tools", s.tools);
        part("selection", s.selection);
        part("playhead", s.playhead);
        part("models", s.document.models);
        part("sortingOrder", s.document.sortingOrder);
        part("scene", s.document.scene);
        part("tips", s.document.tips);
        part("groups", s.document.groups);
        part("atFrame", s.atFrame);
        return o;
      });
}

}  // namespace ink
