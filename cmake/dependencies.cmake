# Header-only third-party libraries of the core (Eigen, GLM) as one interface target.
add_library(ink_third_party INTERFACE)
target_compile_definitions(ink_third_party INTERFACE GLM_FORCE_XYZW_ONLY=1)
# nlohmann-json is for the native tests and tools only (fixtures edited as trees, golden files,
# corpora): the core reads and writes project files with its own streaming reader, so the app
# does not carry it. Errors are values everywhere: it must never throw (it would abort in wasm).
add_library(ink_json_tools INTERFACE)
target_compile_definitions(ink_json_tools INTERFACE JSON_NOEXCEPTION=1)
if(EMSCRIPTEN)
  # The toolchain confines find_package to its sysroot, and adding /usr/include would pull glibc
  # headers into wasm compiles, so only the libraries' own header trees are exposed, through
  # symbolic links in the build dir: the core's in header_libs, nlohmann in tool_header_libs,
  # which only the tests and tools see, so a core source that includes it fails to build here.
  set(INK_WASM_INCLUDE ${CMAKE_BINARY_DIR}/header_libs)
  set(INK_WASM_TOOL_INCLUDE ${CMAKE_BINARY_DIR}/tool_header_libs)
  file(MAKE_DIRECTORY ${INK_WASM_INCLUDE} ${INK_WASM_TOOL_INCLUDE})
  if(IS_SYMLINK ${INK_WASM_INCLUDE}/nlohmann)  # left by a build dir configured before
    file(REMOVE ${INK_WASM_INCLUDE}/nlohmann)
  endif()
  foreach(pair "Eigen=/usr/include/eigen3/Eigen" "glm=/usr/include/glm" "nlohmann=/usr/include/nlohmann")
    string(REPLACE "=" ";" parts ${pair})
    list(GET parts 0 name)
    list(GET parts 1 target)
    set(dir ${INK_WASM_INCLUDE})
    if(name STREQUAL "nlohmann")
      set(dir ${INK_WASM_TOOL_INCLUDE})
    endif()
    if(NOT EXISTS ${dir}/${name})
      file(CREATE_LINK ${target} ${dir}/${name} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(ink_third_party SYSTEM INTERFACE ${INK_WASM_INCLUDE})
  target_include_directories(ink_json_tools SYSTEM INTERFACE ${INK_WASM_TOOL_INCLUDE})
  # Wasm SIMD (Chrome 91+, Firefox 89+, Safari 16.4+): lets clang vectorise the fitting and
  # tessellation loops; measured about 10% faster on the fitter (docs/performance.md).
  target_compile_options(ink_third_party INTERFACE -fno-exceptions -msimd128)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  target_link_libraries(ink_third_party INTERFACE Eigen3::Eigen glm::glm)
  target_link_libraries(ink_json_tools INTERFACE nlohmann_json::nlohmann_json)
endif()
