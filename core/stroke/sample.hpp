#pragma once
// One digitiser sample as the pen reported it, kept verbatim with every stroke.
namespace ink {

enum class Device : int { Mouse = 0, Pen = 1, Touch = 2 };

struct Sample {
  double x = 0, y = 0;      // scene px
  float pressure = 0.5f;    // 0..1 (mouse and touch report no real pressure)
  float tiltX = 0, tiltY = 0;  // degrees, -90..90, Pointer Events' plane angles in the scene's frame
  double time = 0;          // ms since the stroke began
  bool operator==(const Sample&) const = default;
};

}  // namespace ink
