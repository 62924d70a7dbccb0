// The panels' snapshot: the revision, and the parts that changed after a revision the page has.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindSnapshot(StudioClass& c) {
  c.function("revision", +[](Page& p) { return double(p.studio.revision()); })
      // {revision, session?, document?, atFrame?}: only the parts stamped after `since`.
      .function("snapshotSince", +[](Page& p, double since) {
        const StudioSnapshot& s = p.studio.snapshot();
        val o = val::object();
        o.set("revision", double(s.revision));
        if (double(s.sessionStamp) > since) o.set("session", toJs(s.session));
        if (double(s.documentStamp) > since) o.set("document", toJs(s.document));
        if (double(s.frameStamp) > since) o.set("atFrame", toJs(s.atFrame));
        return o;
      });
}

}  // namespace ink
