// Gaseous phenomena (docs/gas.md, "In the studio"): a new phenomenon, what the Gas panel shows
// of one, the settings' ranges, the settings as the file's "gas" object (JSON text, any of its
// fields) and drawing or clearing one of its path parts.
#include "wasm/bind.hpp"

namespace ink {

using js::toJs;

void bindGas(StudioClass& c) {
  c.function("newPhenomenon", +[](Page& p) { return toJs(p.studio.newPhenomenon()); })
      .function("gasInfo", +[](const Page& p, std::string model) { return toJs(p.studio.gasInfo(model)); })
      .function("gasRules", +[](const Page& p) { return toJs(p.studio.gasRules()); })
      .function("setGasSettings", +[](Page& p, std::string model, std::string settings) {
        return toJs(p.studio.setGasSettings(model, settings));
      })
      .function("drawGasPart", +[](Page& p, std::string model, std::string role) {
        return toJs(p.studio.drawGasPart(model, role));
      })
      .function("clearGasPart", +[](Page& p, std::string model, std::string role) {
        return toJs(p.studio.clearGasPart(model, role));
      });
}

}  // namespace ink
