#include "core/anim/camera_output.hpp"

namespace ink {

std::string_view toName(OutputBackground b) { return b == OutputBackground::Paper ? "paper" : "transparent"; }

double outputScale(const CameraOutput& output) { return double(output.height) / kFieldHeight; }

PictureRect outputField(const CameraOutput& output) {
  const double halfH = kFieldHeight / 2;
  const double halfW = halfH * double(output.width) / double(output.height);
  return {{kFieldCentre.x - halfW, kFieldCentre.y - halfH}, {kFieldCentre.x + halfW, kFieldCentre.y + halfH}};
}

PictureRect insetField(const PictureRect& field, double fraction) {
  const Vec2 c = (field.lo + field.hi) * 0.5;
  const Vec2 half = (field.hi - field.lo) * (0.5 * fraction);
  return {c - half, c + half};
}

}  // namespace ink
