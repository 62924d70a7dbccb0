#pragma once
// How far a drawing reaches: every point and width of a stroke lies in these ranges. They are
// what the project file holds (core/io/file_quantities.hpp) and what edits keep to, so a
// drawing saves as it is shown rather than clamped.
namespace ink {

inline constexpr double kPositionLimit = 1e9;  // |x| and |y| of any point, scene px
inline constexpr double kMaxStrokeWidth = 1e4;  // a stroke's full width, scene px

}  // namespace ink
