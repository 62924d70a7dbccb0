// Compiled with what every core module sees, in the wasm build, by the ctest
// wasm.core_cannot_include_nlohmann, which expects it to fail: the app's core reads its files
// with core/io's own reader and must not pull nlohmann into the module (cmake/dependencies.cmake).
#include <nlohmann/json.hpp>
