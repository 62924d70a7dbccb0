#pragma once
// A document with a drawn arc of motion (format 7): the format-6 fixture with a path on its
// first instance, keyed at two frames.
#include "core/doc/document.hpp"

namespace ink::test {

Document motionPathDocument();
/// Everything format 7 added: groups with joint limits and a drawn path (the v7 example).
Document formatSevenDocument();

}  // namespace ink::test
