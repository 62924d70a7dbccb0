# The repository's package.json says "type": "module" (web/ is ES modules); Emscripten's glue
# is CommonJS, so the build dir declares itself CommonJS for node.
file(WRITE ${CMAKE_BINARY_DIR}/package.json "{ \"type\": \"commonjs\" }\n")

# Emscripten build of the app module: a CommonJS MODULARIZE build that loads both in the
# browser (<script> + locateFile) and in Node (createRequire + wasmBinary).
file(GLOB INK_WASM_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/*.cpp)
if(INK_WASM_SOURCES)
add_executable(inkbetween ${INK_WASM_SOURCES})
target_link_libraries(inkbetween PRIVATE ink_core)
target_include_directories(inkbetween PRIVATE ${INK_HARNESS_INCLUDE})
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
# Cold code (run once per call from the page, per open or save, never per frame, pointer batch
# or pen-up) is compiled for size; everything a frame, a pointer batch or a pen-up runs is
# compiled for speed (docs/performance.md has the figures and the size per module). Cold code is
# also compiled without SIMD: LLVM 14 in Emscripten 3.1.6 miscompiles some -Os/-Oz code with
# -msimd128 (a product of two doubles read the wrong lane: the editor's view fit panned to
# -202100 px instead of 3750; native_tests/editor/editor_test.cpp catches it in wasm). Set per
# source file, so these flags come after the -msimd128 every target gets from ink_third_party.
set(INK_COLD_OPTIONS -Os -mno-simd128)
function(ink_compile_cold)
  set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS "${INK_COLD_OPTIONS}")
endfunction()
# Reading and writing project files, but for the loops that run per number: the JSON cursor's
# number arrays, a stroke's arrays read and the stroke written, the text buffer (issue 19: a
# 10,000-stroke file is 14 million numbers; at -Os these loops ran 2.5x native).
get_target_property(INK_IO_SOURCES ink_io SOURCES)
list(FILTER INK_IO_SOURCES EXCLUDE REGEX "core/io/(json_cursor|stroke_arrays|stroke_writer|text_out)\\.cpp$")
ink_compile_cold(${INK_IO_SOURCES})
# The document's edits and the commands that plan them: once per user action (a pen-up, a key,
# a button), never per frame or pointer batch; one edit of a 10,000-stroke document stays far
# under its 1 ms budget at -Os (issue 19).
get_target_property(INK_DOC_SOURCES ink_doc SOURCES)
get_target_property(INK_COMMANDS_SOURCES ink_commands SOURCES)
ink_compile_cold(${INK_DOC_SOURCES} ${INK_COMMANDS_SOURCES})
# Vector export (SVG, Lottie): once per exported frame, never per animation frame of the studio.
get_target_property(INK_EXPORT_SOURCES ink_export SOURCES)
ink_compile_cold(${INK_EXPORT_SOURCES})
# The bindings called once per user action; not those of every frame (pointer batches, the frame,
# the stats, the snapshot), nor the GL backend and the page. The studio is compiled for speed
# whole: a pointer batch touches its snapshot, whose parts read every area (a drag previewed on
# the document builds the document part each frame).
file(GLOB INK_BIND_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/bind_*.cpp)
list(FILTER INK_BIND_SOURCES EXCLUDE REGEX "bind_(frames|snapshot)\\.cpp$")
ink_compile_cold(${INK_BIND_SOURCES})
# Growing a tree (chapter 8: reading its rules, deriving, the turtle, the presets, the
# assignment): once per edit of a tree's rules or growth, never per frame; the per-frame pass
# (seeing, ordering, drawing branches and foliage, wind) stays compiled for speed.
get_target_property(INK_TREE_SOURCES ink_tree SOURCES)
list(FILTER INK_TREE_SOURCES EXCLUDE REGEX
     "core/tree/(branch_anatomy|branch_drawing|branch_placement|branch_sides|branch_widths|foliage_detail|tree_draw_order|tree_drawing|tree_look|tree_repository|tree_view|tree_wind)\\.cpp$")
ink_compile_cold(${INK_TREE_SOURCES})
# The studio's areas called once per user action (a button, a field, a menu): models, skeletons,
# groups, brushes, trees, motion paths, approximate 3D objects (a gizmo drag's work is the
# silhouettes, in core/approx, compiled for speed), vector export and output settings. Not the
# studio's frame, pointer batches, snapshot or playhead (studio.cpp, snapshot.cpp, the *_info parts).
ink_compile_cold(
  ${CMAKE_SOURCE_DIR}/core/studio/studio_approx.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_models.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_skeleton.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_groups.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_brushes.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_trees.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_motion_paths.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_faces_blend.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_gas.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_export_vector.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_output.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/brush_settings.cpp ${CMAKE_SOURCE_DIR}/core/studio/colour_pick.cpp)
# The editor's commands that plan and commit one edit (models, skeletons, brush tips, point
# groups and the numeric transform of picked points): the plans and the document's edits they
# call are compiled for size already. (A drag of picked points is point_transform.cpp and
# group_pose_drag.cpp, compiled for speed.)
ink_compile_cold(
  ${CMAKE_SOURCE_DIR}/core/editor/editor_model.cpp ${CMAKE_SOURCE_DIR}/core/editor/editor_skeleton.cpp
  ${CMAKE_SOURCE_DIR}/core/editor/editor_brush_tips.cpp ${CMAKE_SOURCE_DIR}/core/editor/editor_groups.cpp)
# The cold files of the other modules: the skeleton's checks (once per edit or open), building a
# model's caches (once per edit of the models, before the next in-between or camera frame: the
# per-part caches of a rig, the triangulation of the extremes, the common segments of a curve's
# versions), key and channel names and key edits, a brush tip's PNG decoding (once per tip added
# or opened).
ink_compile_cold(
  ${CMAKE_SOURCE_DIR}/core/rig/skeleton_checks.cpp ${CMAKE_SOURCE_DIR}/core/rig/binding_checks.cpp
  ${CMAKE_SOURCE_DIR}/core/rig/part_caches.cpp ${CMAKE_SOURCE_DIR}/core/model/delaunay.cpp
  ${CMAKE_SOURCE_DIR}/core/model/inbetween_cache_build.cpp ${CMAKE_SOURCE_DIR}/core/model/surrounding_build.cpp
  ${CMAKE_SOURCE_DIR}/core/model/common_segments.cpp ${CMAKE_SOURCE_DIR}/core/anim/track_edit.cpp
  ${CMAKE_SOURCE_DIR}/core/model/channel_names.cpp ${CMAKE_SOURCE_DIR}/core/anim/key_names.cpp
  ${CMAKE_SOURCE_DIR}/core/brush/brush_tip.cpp ${CMAKE_SOURCE_DIR}/core/brush/png_chunks.cpp
  ${CMAKE_SOURCE_DIR}/core/brush/png_decode.cpp ${CMAKE_SOURCE_DIR}/core/brush/png_pixels.cpp
  ${CMAKE_SOURCE_DIR}/core/brush/inflate.cpp ${CMAKE_SOURCE_DIR}/core/brush/huffman.cpp)
# Faces (chapter 6): checking emotion channels, groups and marks (once per edit or open), finding
# a generation's sources and fingerprinting a version (once per press of Generate or per model
# info), and their studio and editor calls. The blend (expression_cache, emotion_mix) runs per
# frame and the generation's per-point maps per version: compiled for speed (at -Os the
# 20-version generation ran 2.8x native against its 1.5x budget).
# A phenomenon's rule set: once per open or edit of its settings (chapter 9); its particles,
# path, sort and drawing run per frame and stay compiled for speed.
ink_compile_cold(${CMAKE_SOURCE_DIR}/core/gas/gas_checks.cpp ${CMAKE_SOURCE_DIR}/core/gas/gas_spec.cpp)
# Approximate 3D objects (chapter 5): building an object from its outline (the outline traced,
# the ellipse fit, the triangulation, the inflation's sparse solve, the ray tree), the rule set,
# and laying a paint stroke's particles onto the surfaces: once per stroke or edit of an object,
# never per frame. Silhouettes, rays, poses and the paint's per-frame blend stay compiled for
# speed (a gizmo drag recomputes silhouettes every frame).
foreach(f approx_checks approx_mesh approx_spec delaunay ellipse_fit ellipsoid_mesh inflation outline
          triangle_tree paint_particles surface_sheets)
  ink_compile_cold(${CMAKE_SOURCE_DIR}/core/approx/${f}.cpp)
endforeach()
ink_compile_cold(
  ${CMAKE_SOURCE_DIR}/core/face/emotion_checks.cpp ${CMAKE_SOURCE_DIR}/core/face/emotion_groups.cpp
  ${CMAKE_SOURCE_DIR}/core/face/expression_sources.cpp ${CMAKE_SOURCE_DIR}/core/face/expression_fingerprint.cpp
  ${CMAKE_SOURCE_DIR}/core/face/emotion_channels.cpp
  ${CMAKE_SOURCE_DIR}/core/studio/studio_faces_generate.cpp ${CMAKE_SOURCE_DIR}/core/studio/studio_faces_groups.cpp
  ${CMAKE_SOURCE_DIR}/core/editor/editor_faces.cpp)
# The built module goes next to the page so public/ serves it as is (not committed).
add_custom_command(TARGET inkbetween POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_SOURCE_DIR}/public/build
  COMMAND ${CMAKE_COMMAND} -E copy
    ${CMAKE_BINARY_DIR}/inkbetween.js ${CMAKE_BINARY_DIR}/inkbetween.wasm
    ${CMAKE_SOURCE_DIR}/public/build/)
endif()

# The same benchmark kernels as a node program (scripts/bench compares it with native).
ink_add_bench(EXCLUDE_FROM_ALL)
target_link_options(ink_bench PRIVATE -fno-exceptions -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1
  -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sSINGLE_FILE=1)

# The fitting and outline kernels as a node module, timed beside the JavaScript peers in one
# process by bench/peers_bench.mjs (scripts/bench peers).
add_executable(ink_peer_kernels EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/bench/peers/kernels.cpp)
target_link_libraries(ink_peer_kernels PRIVATE ink_test_support)
target_link_options(ink_peer_kernels PRIVATE -fno-exceptions --bind -sMODULARIZE=1
  -sEXPORT_NAME=createPeerKernels -sENVIRONMENT=node -sALLOW_MEMORY_GROWTH=1 -sNODERAWFS=1
  -sSINGLE_FILE=1)

# The native GoogleTest suites compiled to wasm and run under node (ctest in build/wasm): the
# same assertions on 32-bit size_t and the wasm float path. Built by the target wasm_tests.
enable_testing()
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(gtest_disable_pthreads ON CACHE BOOL "" FORCE)
add_subdirectory(/usr/src/googletest/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
target_compile_options(gtest PRIVATE -fno-exceptions)
target_compile_options(gtest_main PRIVATE -fno-exceptions)
add_custom_target(wasm_tests)
foreach(module ${INK_TEST_MODULES})
  # The schema check uses valijson, which throws; it tests the file format, not the platform.
  list(FILTER INK_TEST_SOURCES_${module} EXCLUDE REGEX "schema_test\\.cpp$")
  ink_add_test_suite(${module} EXCLUDE_FROM_ALL)
  target_link_libraries(test_${module} PRIVATE gtest gtest_main)
  # Linked at -O1 (the code is compiled at -O3 all the same): wasm-opt's -O3 pass over a test
  # binary took ~35 s of each ~45 s link and made the suite run ~25% faster, a second or so each.
  target_link_options(test_${module} PRIVATE -fno-exceptions -sENVIRONMENT=node
    -sALLOW_MEMORY_GROWTH=1 -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sTOTAL_STACK=5MB -sSINGLE_FILE=1 -O1)
  add_dependencies(wasm_tests test_${module})
  add_test(NAME wasm.${module} COMMAND /usr/bin/node ${CMAKE_BINARY_DIR}/test_${module}.js)
endforeach()

# The app does not carry nlohmann (core/io reads project files with its own streaming reader):
# a core source that includes it fails to build here. This compiles a probe that includes it,
# with what every core module sees, and passes only if the header is not found.
add_library(ink_probe_core_json OBJECT EXCLUDE_FROM_ALL ${CMAKE_SOURCE_DIR}/cmake/probes/core_includes_nlohmann.cpp)
target_link_libraries(ink_probe_core_json PRIVATE ink_base ink_third_party)
add_test(NAME wasm.core_cannot_include_nlohmann
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ink_probe_core_json)
set_tests_properties(wasm.core_cannot_include_nlohmann PROPERTIES
  PASS_REGULAR_EXPRESSION "'nlohmann/json.hpp' file not found")
