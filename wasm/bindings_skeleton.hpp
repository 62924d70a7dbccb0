#pragma once
// The level 2 methods of the App class for embind (wasm/bindings_skeleton.cpp), added to the
// class that wasm/bindings.cpp registers.
#include <emscripten/bind.h>

#include "wasm/app.hpp"

namespace ink {

void bindSkeleton(const emscripten::class_<App>& app);

}  // namespace ink
