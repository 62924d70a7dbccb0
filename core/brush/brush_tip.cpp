#include "core/brush/brush_tip.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
