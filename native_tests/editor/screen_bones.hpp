#pragma once
// The bones of a document's first model as its first instance shows them at a frame through
// the scene's camera (the frame evaluation's own screen bones), for the posing tests.
#include <string>
#include <vector>

#include "core/rig/rigged_model.hpp"
#include "core/doc/document.hpp"

namespace ink::test {

std::vector<ScreenBone> screenBonesAt(const Document& doc, double frame);
/// The one with `boneId` (a test failure and an empty bone when there is none).
ScreenBone screenBoneAt(const Document& doc, const std::string& boneId, double frame);

}  // namespace ink::test
