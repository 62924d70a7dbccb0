# Header-only third-party libraries (Eigen, GLM, nlohmann-json) as one interface target.
add_library(ink_third_party INTERFACE)
# Errors are values everywhere: nlohmann must never throw (it would abort in the wasm build).
target_compile_definitions(ink_third_party INTERFACE JSON_NOEXCEPTION=1 GLM_FORCE_XYZW_ONLY=1)
if(EMSCRIPTEN)
  # The toolchain confines find_package to its sysroot, and adding /usr/include would pull glibc
  # headers into wasm compiles, so only the libraries' own header trees are exposed, through
  # symbolic links in the build dir.
  set(INK_WASM_INCLUDE ${CMAKE_BINARY_DIR}/header_libs)
  file(MAKE_DIRECTORY ${INK_WASM_INCLUDE})
  foreach(pair "Eigen=/usr/include/eigen3/Eigen" "glm=/usr/include/glm" "nlohmann=/usr/include/nlohmann")
    string(REPLACE "=" ";" parts ${pair})
    list(GET parts 0 name)
    list(GET parts 1 target)
    if(NOT EXISTS ${INK_WASM_INCLUDE}/${name})
      file(CREATE_LINK ${target} ${INK_WASM_INCLUDE}/${name} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(ink_third_party SYSTEM INTERFACE ${INK_WASM_INCLUDE})
  # Wasm SIMD (Chrome 91+, Firefox 89+, Safari 16.4+): lets clang vectorise the fitting and
  # tessellation loops; measured about 10% faster on the fitter (docs/performance.md).
  target_compile_options(ink_third_party INTERFACE -fno-exceptions -msimd128)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  target_link_libraries(ink_third_party INTERFACE Eigen3::Eigen glm::glm nlohmann_json::nlohmann_json)
endif()
