# Levels only depend downwards, and the build checks it: each probe is one generated source
# compiled as a file of a module (with that module's include dirs) that includes one header.
# ctest builds it; a probe across levels must fail on exactly that header being missing, and a
# control probe (a header of a module below) must build. Native build only.
function(ink_level_probe name module header expect)
  set(source ${CMAKE_BINARY_DIR}/level_probes/${name}.cpp)
  file(CONFIGURE OUTPUT ${source} CONTENT "// A file of core/${module} including ${header}: ${expect}.\n#include \"${header}\"\n")
  add_library(probe_${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(probe_${name} PRIVATE ink_${module})
  add_test(NAME levels.${name}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=probe_${name} -DHEADER=${header}
                   -DEXPECT=${expect} -P ${CMAKE_SOURCE_DIR}/cmake/level_probe_check.cmake)
  # One build of the probes at a time in the shared build dir.
  set_tests_properties(levels.${name} PROPERTIES RESOURCE_LOCK ink_level_probes)
endfunction()

# The include of the issue (the editor reading the file format's ranges), and one per level.
ink_level_probe(editor_cannot_include_io editor core/io/file_quantities.hpp fails)
ink_level_probe(model_cannot_include_doc model core/doc/document.hpp fails)
ink_level_probe(stroke_cannot_include_model stroke core/model/model.hpp fails)
# Level 1 knows nothing of bones (level 2) or groups (level 3).
ink_level_probe(model_cannot_include_rig model core/rig/bone.hpp fails)
ink_level_probe(model_cannot_include_group model core/group/point_group.hpp fails)
ink_level_probe(anim_cannot_include_rig anim core/rig/bone.hpp fails)
ink_level_probe(anim_cannot_include_group anim core/group/point_group.hpp fails)
# Level 2 reaches level 3 only through anim's DrawingReshape.
ink_level_probe(rig_cannot_include_group rig core/group/group_turns.hpp fails)
# Rendering reads a drawing view, never the document; the studio sits above everything.
ink_level_probe(render_cannot_include_doc render core/doc/document.hpp fails)
ink_level_probe(editor_cannot_include_studio editor core/studio/studio.hpp fails)
# Export reads a drawing view and the camera's output, as rendering does: never the document.
ink_level_probe(export_cannot_include_doc export core/doc/document.hpp fails)
ink_level_probe(export_cannot_include_frame export core/frame/frame_evaluator.hpp fails)
# Trees (level 2 for plants) sit on levels 2 and below, and nothing below them knows of them.
ink_level_probe(tree_cannot_include_doc tree core/doc/document.hpp fails)
ink_level_probe(tree_cannot_include_frame tree core/frame/frame_evaluator.hpp fails)
ink_level_probe(model_cannot_include_tree model core/tree/lsystem.hpp fails)
ink_level_probe(anim_cannot_include_tree anim core/tree/branch.hpp fails)
# Gaseous phenomena (level 3) sit on anim and model: the document and the frame read them,
# never the reverse, and the levels below know nothing of them.
ink_level_probe(gas_cannot_include_doc gas core/doc/document.hpp fails)
ink_level_probe(gas_cannot_include_frame gas core/frame/frame_evaluator.hpp fails)
ink_level_probe(model_cannot_include_gas model core/gas/gas_spec.hpp fails)
ink_level_probe(anim_cannot_include_gas anim core/gas/gas_particles.hpp fails)
ink_level_probe(gas_may_include_anim gas core/anim/projection.hpp builds)
# Approximate 3D models (level 3) sit on anim and model as gas does: the document, the frame and
# the studio read them, never the reverse, and the levels below know nothing of them.
ink_level_probe(approx_cannot_include_doc approx core/doc/document.hpp fails)
ink_level_probe(approx_cannot_include_frame approx core/frame/frame_evaluator.hpp fails)
ink_level_probe(model_cannot_include_approx model core/approx/approx_spec.hpp fails)
ink_level_probe(anim_cannot_include_approx anim core/approx/approx_mesh.hpp fails)
ink_level_probe(approx_may_include_anim approx core/anim/rotation.hpp builds)
# Controls: the same mechanism builds a legal include, so the failures above are the levels'.
ink_level_probe(render_may_include_brush render core/brush/brush_tip.hpp builds)
ink_level_probe(studio_may_include_frame studio core/frame/frame_evaluator.hpp builds)
ink_level_probe(export_may_include_camera_output export core/anim/camera_output.hpp builds)
ink_level_probe(studio_may_include_export studio core/export/svg_writer.hpp builds)
ink_level_probe(rig_may_include_anim rig core/anim/scene.hpp builds)
ink_level_probe(frame_may_include_group frame core/group/group_turns.hpp builds)
ink_level_probe(editor_may_include_base editor core/base/result.hpp builds)
ink_level_probe(tree_may_include_anim tree core/anim/projection.hpp builds)
ink_level_probe(tree_may_include_rig tree core/rig/depth_order.hpp builds)
