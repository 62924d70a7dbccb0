#pragma once
// Compiling and linking the backend's GLSL programs, with the reason when one fails.
#include <string>

#include "core/render/device_transform.hpp"

namespace ink {

/// Links a program from `vertex` and `fragment` sources. A source without a "#version" line
/// gets the GLSL ES 3.0 header, highp floats and the colour-space functions prepended. 0 on
/// failure, with `error` saying why.
unsigned makeProgram(const char* vertex, const char* fragment, std::string& error);

/// Sets a `mat3x2 uSceneToClip` uniform of the program in use: the matrix's columns, then the
/// offset.
void setSceneToClip(int location, const ClipTransform& clip);

}  // namespace ink
