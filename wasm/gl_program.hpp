#pragma once
// Compiling and linking the backend's GLSL programs, with the reason when one fails.
#include <string>

namespace ink {

/// Links a program from `vertex` and `fragment` sources. A source without a "#version" line
/// gets the GLSL ES 3.0 header, highp floats and the colour-space functions prepended. 0 on
/// failure, with `error` saying why.
unsigned makeProgram(const char* vertex, const char* fragment, std::string& error);

}  // namespace ink
