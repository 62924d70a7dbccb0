// The autosave's records (core/studio/autosave_changes.hpp): what changed since a stamp, and a
// stored record set assembled into the project text the page opens with loadProject.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::fromJs;
using js::toJs;

void bindAutosave(StudioClass& c) {
  // {stamp, replaceAll, records: [{key, text}], removed: [key]}
  c.function("autosaveChanges", +[](const Page& p, double since) {
     return toJs(p.studio.autosaveChanges(since > 0 ? std::uint64_t(since) : 0));
   })
      .function("autosaveStamp", +[](const Page& p) { return double(p.studio.autosaveStamp()); })
      // [{key, text}] -> {ok, value: project text} or {ok: false, error}
      .function("assembleAutosave", +[](const Page&, val records) {
        Result<std::vector<io::ProjectRecord>> list = fromJs<std::vector<io::ProjectRecord>>(records, "the records");
        if (!list) return toJs(Result<std::string>(list.refusal()));
        return toJs(Studio::assembleAutosave(list.value()));
      });
}

}  // namespace ink
