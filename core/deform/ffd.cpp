#include "core/deform/ffd.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
