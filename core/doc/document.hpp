#pragma once
// The open project: the sketch layer (loose strokes in drawing order, back to front), the 2.5D
// models with their extreme frames, the scene and its timeline, and the paper.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/anim/timeline.hpp"
#include "core/brush/brush_tip.hpp"
#include "core/deform/deform_settings.hpp"
#include "core/doc/document_model.hpp"
#include "core/group/point_group.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

struct Document {
  std::string name = "untitled";
  Rgba paper{1, 1, 1, 1};
  std::vector<Stroke> strokes;  // drawing order: later strokes cover earlier ones
  std::vector<DocumentModel> models;  // models with their extremes, skeletons and groups
  Scene scene;                  // instances of models and the camera
  Timeline timeline;            // keys for channels, instances and the camera
  std::vector<PointGroup> groups;  // named control-point groups of the sketch layer (level 3)
  DeformSettings deform;           // two-stroke deformation settings
  std::vector<BrushTip> tips;      // textured brush tips, embedded
  std::uint64_t nextId = 1;     // source of fresh ids: "s<N>" strokes, "m<N>" models, ...

  std::string newStrokeId() { return "s" + std::to_string(nextId++); }
  /// A fresh id with a prefix: 'm' model, 'p' part, 'e' extreme, 'c' channel, 'i' instance,
  /// 'g' group, 't' brush tip.
  std::string newId(char prefix) { return prefix + std::to_string(nextId++); }
  /// Index of the stroke with this id, if any.
  std::optional<std::size_t> indexOf(const std::string& id) const;
  bool operator==(const Document&) const = default;
};

/// Whether `d` holds nothing a new document lacks, its id counter aside: replacing it (New,
/// Open, an example) loses no work, so the studio need not ask first.
bool isBlank(const Document& d);

}  // namespace ink
