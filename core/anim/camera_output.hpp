#pragma once
// What the camera hands in: a picture of width x height px over a background, framing a field
// of the picture plane. The field is kFieldHeight picture px tall around kFieldCentre, as wide
// as the output's aspect makes it, so 1280x720, 1920x1080 and 3840x2160 frame the same shot
// at three resolutions, and a square output crops the sides of it (docs/rendering.md).
#include <array>
#include <cstdint>
#include <string_view>

#include "core/geom/vec2.hpp"

namespace ink {

enum class OutputBackground : std::uint8_t { Paper, Transparent };

struct CameraOutput {
  int width = 1280, height = 720;  // output px
  OutputBackground background = OutputBackground::Paper;
  bool safeArea = true;  // the title- and action-safe frames shown in camera view (never rendered)
  bool operator==(const CameraOutput&) const = default;
};

/// Output sides, px: below the minimum a frame is not a picture; above the maximum a frame is
/// more than a GPU texture holds everywhere.
inline constexpr int kMinOutputSide = 16;
inline constexpr int kMaxOutputSide = 8192;

/// The field: picture px (scene px at the instances' depth of rest, zoom 1, no camera move),
/// the picture's origin at the top-left of a 1280x720 field, as the paper's is on a canvas.
inline constexpr double kFieldHeight = 720;
inline constexpr Vec2 kFieldCentre{640, 360};

/// Safe areas, as fractions of the frame (centred): action-safe 90 %, title-safe 80 %.
inline constexpr double kActionSafe = 0.9;
inline constexpr double kTitleSafe = 0.8;

struct OutputPreset {
  std::string_view name;
  int width, height;
};
inline constexpr std::array<OutputPreset, 4> kOutputPresets{{
    {"HD 1080p", 1920, 1080}, {"HD 720p", 1280, 720}, {"Square", 1080, 1080}, {"UHD 4K", 3840, 2160}}};

/// A rectangle of the picture plane, picture px.
struct PictureRect {
  Vec2 lo{0, 0}, hi{0, 0};
  double width() const { return hi.x - lo.x; }
  double height() const { return hi.y - lo.y; }
  bool operator==(const PictureRect&) const = default;
};

/// "paper" or "transparent", as the file spells it.
std::string_view toName(OutputBackground b);

/// The part of the picture the output shows.
PictureRect outputField(const CameraOutput& output);
/// `field` shrunk about its centre to `fraction` of its sides (the safe areas).
PictureRect insetField(const PictureRect& field, double fraction);
/// Output px per picture px.
double outputScale(const CameraOutput& output);

}  // namespace ink
