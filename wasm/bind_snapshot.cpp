// The panels' snapshot: the revision, and the parts that changed after a revision the page has.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;

void bindSnapshot(StudioClass& c) {
  c.function("snapshotRevision", +[](Page& p) { return double(p.studio.snapshotRevision()); })
      // {revision, tools?, selection?, playhead?, models?, sortingOrder?, scene?, tips?, groups?,
      // atFrame?}: only the parts stamped after `since`.
      .function("snapshotSince", +[](Page& p, double since) {
        const StudioSnapshot& s = p.studio.snapshot();
        // One JSON text and one JSON.parse for every part sent: a part set on a JS object by
        // itself cost a text, a parse and a property call each (about 0.1 ms a frame in playback).
        io::TextOut out;
        out.raw("{\"revision\":");
        out.integer(std::int64_t(s.revision));
        auto part = [&](const char* name, const auto& stamped) {
          static_assert(!js::detail::holdsSpan<std::decay_t<decltype(stamped.value)>>(), "a part crosses as JSON");
          if (double(stamped.stamp) <= since) return;
          out.raw(",\"");
          out.raw(name);
          out.raw("\":");
          js::detail::writeJson(out, stamped.value);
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
        out.raw("}");
        static const val json = val::global("JSON");
        return json.call<val>("parse", out.take());
      });
}

}  // namespace ink
