#include "core/group/point_selection.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
