#include "core/brush/dab.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
