#include "core/deform/two_stroke.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
