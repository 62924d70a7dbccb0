cmake_minimum_required(VERSION 3.20)
project(inkbetween LANGUAGES CXX)

# One project, two targets: configured natively it builds the core, the GoogleTest suites and
# the benchmarks; configured with the Emscripten toolchain it builds the app module (wasm/).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

include(cmake/dependencies.cmake)

# Each module sees only its own headers and those of the modules it links, so an include of a
# module it does not depend on fails to build (native_tests/levels checks it). The spelling stays
# "core/<module>/file.hpp": every module gets a tree in the build dir holding one symbolic link,
# core/<module> -> its source folder, as its PUBLIC include dir; dependents see exactly the trees
# of what they link, transitively.
set(INK_INCLUDE_TREES ${CMAKE_BINARY_DIR}/include_trees)
function(ink_include_tree tree)  # ARGN: folders of the source tree, linked into the tree
  foreach(folder ${ARGN})
    get_filename_component(parent ${INK_INCLUDE_TREES}/${tree}/${folder} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${INK_INCLUDE_TREES}/${tree}/${folder})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${folder} ${INK_INCLUDE_TREES}/${tree}/${folder} SYMBOLIC)
    endif()
  endforeach()
endfunction()

# Level-neutral vocabulary every module may use (results as values).
add_library(ink_base INTERFACE)
ink_include_tree(base core/base)
target_include_directories(ink_base INTERFACE ${INK_INCLUDE_TREES}/base)

# Each folder of core/ is one module library; a module links only the modules below it.
function(ink_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/${name}/*.cpp)
  add_library(ink_${name} STATIC ${sources})
  ink_include_tree(${name} core/${name})
  target_include_directories(ink_${name} PUBLIC ${INK_INCLUDE_TREES}/${name})
  target_compile_options(ink_${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(ink_${name} PUBLIC ink_base ink_third_party ${M_DEPS})
endfunction()

ink_module(geom)
ink_module(stroke DEPS ink_geom)
# Level 1: 2.5D models, and their animation (keys, tracks, scene, camera, projection).
ink_module(model DEPS ink_stroke)
ink_module(anim DEPS ink_model)
# Level 2: skeletons, kinematics, drawing order by depth, and the rigged model's evaluation.
ink_module(rig DEPS ink_anim ink_model)
# Level 2 for plants (dissertation 8): L-systems and the 3D turtle grow a tree's skeleton; its
# branches seen by the camera and ordered by depth as level 2 orders bones.
ink_module(tree DEPS ink_rig ink_anim ink_model)
# Levels 1 and 3 for faces (dissertation 6): facial emotion channels of single parts, mixed
# emotions, emotion groups, and expressions generated for new viewpoints.
ink_module(face DEPS ink_model)
# Level 3 for gaseous phenomena (dissertation 9): particles along a path inflated from two
# drawn boundaries, timed by a drawn acceleration curve, sorted in depth buckets, each drawn as
# the in-between of one of the animator's components.
ink_module(gas DEPS ink_anim ink_model)
# Level 3 for approximate 3D models (dissertation 5): rounded objects built from sketched closed
# forms, their silhouettes fitted as curves, and paint on their surfaces in-betweened in 2D.
ink_module(approx DEPS ink_anim ink_model)
# Level 3: point groups and their hierarchy, free-form deformation, brushes.
ink_module(group DEPS ink_stroke)
ink_module(deform DEPS ink_geom)
ink_module(brush DEPS ink_stroke)
# Render data reads a drawing view of strokes, paper and tips: no document.
ink_module(render DEPS ink_brush ink_stroke ink_geom)
# Vector export (SVG of a frame, Lottie of the animation) reads a drawing view as rendering does,
# framed by the camera's output: no document, no evaluation.
ink_module(export DEPS ink_render ink_anim)
# Across the levels: the document (models with what levels 2 and 3 attach to them), one frame
# evaluated across levels 1-3, the planning of undoable commands, the file format, the editor,
# and the studio the page talks to.
ink_module(doc DEPS ink_anim ink_model ink_face ink_gas ink_approx ink_rig ink_tree ink_group ink_deform ink_brush ink_stroke)
ink_module(frame DEPS ink_doc ink_face ink_gas ink_approx ink_rig ink_group ink_anim)
ink_module(commands DEPS ink_doc ink_face ink_gas ink_approx ink_rig ink_group ink_anim)
ink_module(io DEPS ink_doc)
ink_module(editor DEPS ink_commands ink_render)
ink_module(studio DEPS ink_editor ink_io ink_frame ink_commands ink_export ink_render ink_doc)

add_library(ink_core INTERFACE)
target_link_libraries(ink_core INTERFACE ink_studio ink_editor ink_commands ink_io ink_export ink_render ink_frame ink_doc ink_brush
  ink_deform ink_group ink_tree ink_face ink_gas ink_approx ink_rig ink_anim ink_model ink_stroke ink_geom)

# Test suites (native_tests/<module>/ for each core module that has one, plus the shared
# support/) and benchmark kernels (bench/): compiled by both builds below.
file(GLOB INK_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native_tests/support/*.cpp)
file(GLOB INK_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
set(INK_TEST_MODULES)
file(GLOB ink_test_dirs LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/native_tests/*)
foreach(dir ${ink_test_dirs})
  get_filename_component(module ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND TARGET ink_${module})
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      list(APPEND INK_TEST_MODULES ${module})
      set(INK_TEST_SOURCES_${module} ${sources})
    endif()
  endif()
endforeach()

# Test suites, benchmarks and tools see the modules they link (all of them, through ink_core)
# and their own shared files: native_tests/, bench/ and wasm/ by the same "folder/file.hpp".
ink_include_tree(harness native_tests bench wasm)
set(INK_HARNESS_INCLUDE ${INK_INCLUDE_TREES}/harness)

# The shared test support (corpora, corner strokes), compiled once for every suite and the
# benchmarks rather than once per executable.
add_library(ink_test_support STATIC EXCLUDE_FROM_ALL ${INK_SUPPORT_SOURCES})
target_link_libraries(ink_test_support PUBLIC ink_core ink_json_tools)  # it reads corpora as JSON
target_include_directories(ink_test_support PUBLIC ${INK_HARNESS_INCLUDE})
target_compile_definitions(ink_test_support PUBLIC INK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Adds the test executable test_<module> (the caller links GoogleTest and registers it). Its
# files are compiled a few to one translation unit (a unity build): each test file parses
# GoogleTest and the core's headers, which cost more than the tests' own code, and the test
# layers' build time is most of the suite's time on CI's 2 cores.
function(ink_add_test_suite module)
  add_executable(test_${module} ${ARGN} ${INK_TEST_SOURCES_${module}})
  target_link_libraries(test_${module} PRIVATE ink_test_support)
  set_target_properties(test_${module} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  # The tests' own code at -O1 (the core they test stays at -O3): a third less compile time.
  target_compile_options(test_${module} PRIVATE -O1)
endfunction()

function(ink_add_bench)
  add_executable(ink_bench ${ARGN} ${INK_BENCH_SOURCES})
  target_link_libraries(ink_bench PRIVATE ink_test_support)
  target_include_directories(ink_bench PRIVATE ${INK_HARNESS_INCLUDE})
  target_compile_definitions(ink_bench PRIVATE INK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

if(EMSCRIPTEN)
  include(cmake/wasm.cmake)
else()
  include(cmake/native.cmake)
endif()
