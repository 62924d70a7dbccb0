#include "core/brush/dab.hpp"
// Placeholder until the brush owner's implementation lands: no dabs.
namespace ink {
void appendDabs(const Stroke&, std::vector<Dab>&) {}
std::vector<float> flowFromSamples(const Stroke&) { return {}; }
}  // namespace ink
