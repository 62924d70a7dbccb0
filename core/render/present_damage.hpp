#pragma once
// What part of the canvas a frame can have changed, so the present pass (a full-screen pass,
// costly on software renderers) encodes only that. The canvas keeps its pixels between frames
// (preserveDrawingBuffer), so outside the union of what was inked in the previous frame and
// what is inked in this one both show bare paper. Conservative by design: mesh bounds only grow
// while a mesh is uploaded in parts, and are measured afresh on a full upload.
#include <cstddef>

#include "core/render/render_data.hpp"

namespace ink {

/// Bounds of a mesh's vertices: positions (scene px) and the largest extrusion (device px).
struct MeshBounds {
  float lo[2] = {1e30f, 1e30f}, hi[2] = {-1e30f, -1e30f};
  float extrude = 0;
  void reset() { *this = MeshBounds{}; }
  void add(const InkVertex* v, std::size_t n);
  bool empty() const { return lo[0] > hi[0]; }
};

/// A box of device px, GL orientation (rows from the bottom).
struct DeviceBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

class PresentDamage {
 public:
  /// Starts a frame of w x h device px showing `view` on `paper`.
  void begin(const View& view, const float paper[4], int w, int h);
  /// Something inked inside these scene px bounds, reaching `marginDevicePx` further.
  void add(const float lo[2], const float hi[2], float marginDevicePx);
  /// The box to present: everything after a change of view, paper or size; else the union of
  /// this frame's and the previous frame's ink. Ends the frame.
  DeviceBox finish();

 private:
  View view_;
  float paper_[4] = {-1, -1, -1, -1};
  int w_ = 0, h_ = 0;
  bool everything_ = true;
  DeviceBox now_, before_;
};

}  // namespace ink
