#include "core/brush/brush_tip.hpp"
// Placeholder until the PNG decoder lands: every tip is refused.
namespace ink {
TipResult makeTip(std::string, std::string, std::string) { return {false, "brush tips are not supported yet", {}}; }
}  // namespace ink
