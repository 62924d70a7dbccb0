# Emscripten build of the app module: a CommonJS MODULARIZE build that loads both in the
# browser (<script> + locateFile) and in Node (createRequire + wasmBinary).
file(GLOB INK_WASM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/*.cpp)
add_executable(inkbetween ${INK_WASM_SOURCES})
target_link_libraries(inkbetween PRIVATE ink_core)
target_link_options(inkbetween PRIVATE
  -fno-exceptions
  --bind
  -sMODULARIZE=1
  -sEXPORT_NAME=createInkbetween
  -sENVIRONMENT=web,node
  -sALLOW_MEMORY_GROWTH=1
  -sMIN_WEBGL_VERSION=2
  -sMAX_WEBGL_VERSION=2
  -sEXPORTED_FUNCTIONS=_malloc,_free
  -sEXPORTED_RUNTIME_METHODS=HEAPF64,HEAPU8
  -sFILESYSTEM=0)
# The built module goes next to the page so public/ serves it as is (not committed).
add_custom_command(TARGET inkbetween POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_SOURCE_DIR}/public/build
  COMMAND ${CMAKE_COMMAND} -E copy
    ${CMAKE_BINARY_DIR}/inkbetween.js ${CMAKE_BINARY_DIR}/inkbetween.wasm
    ${CMAKE_SOURCE_DIR}/public/build/)
