#pragma once
// The names the page uses for the studio's enums, one table each (core/base/name_table.hpp), and
// parsing by the names a level already spells (key interpolations, blend modes), so a refusal
// always lists exactly what is accepted.
#include <initializer_list>
#include <string>
#include <string_view>

#include "core/anim/key.hpp"
#include "core/anim/key_names.hpp"
#include "core/base/name_table.hpp"
#include "core/editor/editor.hpp"
#include "core/model/channel_names.hpp"
#include "core/rig/bone.hpp"

namespace ink {

inline constexpr NameTable<Tool, 8> kToolNames{
    "the tool",
    {{{Tool::Pen, "pen"}, {Tool::Eraser, "eraser"}, {Tool::Select, "select"}, {Tool::Group, "group"},
      {Tool::Deform, "deform"}, {Tool::Bone, "bone"}, {Tool::Pose, "pose"}, {Tool::Path, "path"}}}};
inline constexpr NameTable<PickShape, 2> kPickShapeNames{
    "the pick shape", {{{PickShape::Lasso, "lasso"}, {PickShape::Box, "box"}}}};
inline constexpr NameTable<OrderOverrideKind, 2> kOrderOverrideNames{
    "the override", {{{OrderOverrideKind::ExtremeOrder, "extremeOrder"}, {OrderOverrideKind::InFront, "inFront"}}}};

inline std::string_view toName(Tool t) { return kToolNames.name(t); }
inline std::string_view toName(PickShape p) { return kPickShapeNames.name(p); }
inline std::string_view toName(OrderOverrideKind k) { return kOrderOverrideNames.name(k); }

/// `name` as one of `values`, compared with each value's own toName(); refused with "`what` is
/// 'a', 'b' or 'c', not 'name'".
template <class E>
Result<E> parseNamed(std::string_view name, std::initializer_list<E> values, std::string_view what) {
  std::string choices;
  std::size_t i = 0;
  for (E v : values) {
    if (toName(v) == name) return v;
    if (i > 0) choices += i + 1 == values.size() ? " or " : ", ";
    choices += "'" + std::string(toName(v)) + "'";
    ++i;
  }
  return refuse(std::string(what) + " is " + choices + ", not '" + std::string(name) + "'");
}

inline Result<KeyInterpolation> keyInterpolationNamed(std::string_view name) {
  return parseNamed(name,
                    {KeyInterpolation::Hold, KeyInterpolation::Linear, KeyInterpolation::EaseInOut,
                     KeyInterpolation::KochanekBartels},
                    "the interpolation");
}

inline Result<BlendMode> blendModeNamed(std::string_view name) {
  return parseNamed(name, {BlendMode::Linear, BlendMode::Smooth}, "the blend");
}

}  // namespace ink
