#include "core/group/group_pose.hpp"
// Placeholder: replaced by the owner's implementation.
namespace ink {}
