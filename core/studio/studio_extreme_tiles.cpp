// The studio's mode "All extremes" (dissertation 5.3.3; docs/approximate-3d.md, "All extremes
// side by side"): every extreme of the selected model in a tile of the paper, each drawn from
// the document, and a pen stroke in tile k working on extreme k (its points mapped from the tile
// back to the extreme's model px, then handed to the editor as any stroke is). Layout and maps:
// core/studio/extreme_tiles.hpp.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/editor/editor.hpp"
#include "core/render/view_transform.hpp"
#include "core/studio/studio.hpp"

namespace ink {

namespace {

constexpr double kTileGapCss = 12;  // between tiles and round the edge, CSS px on the screen

/// The canvas as a box of scene px (the bounds of its corners when the view is turned).
Box canvasInScene(const View& v) {
  Box b;
  for (Vec2 c : {Vec2{0, 0}, Vec2{v.widthCss, 0}, Vec2{v.widthCss, v.heightCss}, Vec2{0, v.heightCss}})
    b.add(screenToScene(c, v));
  return b;
}

}  // namespace

bool Studio::tilesActive() const {
  if (!tiles_.on || playhead_.cameraView()) return false;
  const DocumentModel* m = model(selected_);
  return m && !m->extremes.empty();
}

Result<> Studio::setExtremeTiles(bool on) {
  if (on) {
    const DocumentModel* m = model(selected_);
    if (!m) return refuse("All extremes shows a model's extremes: select a model first");
    if (m->extremes.empty()) return refuse("this model has no extremes yet: Create extreme here to start drawing it");
    playhead_.setCameraView(false);
  }
  tiles_.on = on;
  tiles_.key.clear();
  tiles_.strokeTile.reset();
  touch();
  return {};
}

const ExtremeTiles& Studio::extremeTiles() {
  static const ExtremeTiles none;
  return tilesShown() ? tiles_.tiles : none;
}

std::vector<ExtremeTileInfo> Studio::extremeTileInfo() {
  std::vector<ExtremeTileInfo> out;
  const View& v = editor_.view();
  for (const ExtremeTile& t : extremeTiles().tiles) {
    ExtremeTileInfo i;
    i.extremeId = t.extremeId;
    const Vec2 a = sceneToScreen(t.frame.min, v), b = sceneToScreen(t.frame.max, v), o = sceneToScreen(t.offset, v);
    i.left = std::min(a.x, b.x), i.right = std::max(a.x, b.x), i.top = std::min(a.y, b.y), i.bottom = std::max(a.y, b.y);
    i.scale = t.scale * v.zoom;
    i.originX = o.x, i.originY = o.y;
    out.push_back(std::move(i));
  }
  return out;
}

const DrawingView* Studio::tilesShown() {
  if (!tilesActive()) return nullptr;
  const DocumentModel& m = *model(selected_);
  const View& v = editor_.view();
  std::string key = m.id + "|" + std::to_string(documentRevision());
  for (double x : {v.panX, v.panY, v.zoom, v.rotation, v.widthCss, v.heightCss}) key += "|" + std::to_string(x);
  if (key == tiles_.key) return &tiles_.view;
  tiles_.key = std::move(key);

  std::vector<std::string> ids;
  std::vector<std::vector<Stroke>> drawings;
  Box content;
  for (const Extreme& e : m.extremes) {
    if (!e.partCoords.empty()) continue;  // a part's own extreme is not a pose of the model
    ids.push_back(e.id);
    tileDrawingOf(m, e, drawings.emplace_back());
    content.add(drawingBounds(drawings.back()));
  }
  const double gap = kTileGapCss / std::max(1e-6, v.zoom);
  tiles_.tiles = layoutExtremeTiles(ids, content.grown(4), canvasInScene(v), gap);
  tiles_.drawing.clear();
  for (std::size_t k = 0; k < tiles_.tiles.tiles.size(); ++k) {
    tiles_.drawing.push_back(tileFrame(tiles_.tiles.tiles[k]));
    placeInTile(drawings[k], tiles_.tiles.tiles[k], tiles_.drawing);
  }
  tiles_.view = DrawingView{};
  tiles_.view.strokes = StrokeRuns(tiles_.drawing);
  tiles_.view.paper = document().paper;
  tiles_.view.tips = document().tips;
  tiles_.view.revision = ++tiles_.revision;
  tiles_.view.tipsRevision = documentRevision();
  return &tiles_.view;
}

void Studio::tileDrawingOf(const DocumentModel& m, const Extreme& e, std::vector<Stroke>& out) {
  if (m.approx.empty()) {
    out = e.curves;
    return;
  }
  // As the extreme is shown when edited: its paint after the primitives, the guides on top.
  tiles_.approx.update(m, e.id, documentRevision(), showSilhouettes_);
  tiles_.approx.compose(e.curves, out);
}

const Stroke* Studio::tilesLive(const Stroke* live) {
  if (!live || !tiles_.strokeTile || *tiles_.strokeTile >= tiles_.tiles.tiles.size()) return nullptr;
  std::vector<Stroke> placed;
  placeInTile(std::span<const Stroke>(live, 1), tiles_.tiles.tiles[*tiles_.strokeTile], placed);
  tiles_.live = std::move(placed.front());
  return &tiles_.live;
}

Result<> Studio::pointerInTiles(const double* records, std::size_t count) {
  using namespace pointer_record;
  if (!tilesShown()) return refuse("All extremes is not shown");
  if (approxMode() == "transform")
    return refuse("the gizmo turns the objects of one extreme: turn All extremes off to use it");
  const View v = editor_.view();
  std::string refusal;
  Result<> made;
  auto flush = [&] {
    if (tiles_.records.empty()) return;
    editor_.pointer(tiles_.records.data(), tiles_.records.size() / kSize);
    tiles_.records.clear();
    // The object or paint mode's stroke makes its 3D edit, as on one extreme (chapter 5).
    if (std::optional<Stroke> s = editor_.takeCapturedStroke()) {
      if (Result<> r = finishApproxStroke(std::move(*s)); !r) made = r;
    }
  };
  for (std::size_t i = 0; i < count; ++i) {
    const double* r = records + i * kSize;
    const int phase = std::isfinite(r[Phase]) ? int(r[Phase]) : -1;
    if (phase == Down) {
      flush();
      tiles_.strokeTile.reset();
      const std::optional<TileHit> hit = tileAt(tiles_.tiles, screenToScene({r[X], r[Y]}, v));
      if (!hit) {
        refusal = "start the stroke inside an extreme's tile";
        continue;
      }
      const std::string extremeId = tiles_.tiles.tiles[hit->tile].extremeId;
      if (editor_.target().extremeId != extremeId || editor_.target().modelId != selected_) {
        if (Result<> edited = editExtreme(extremeId); !edited) return edited;
      }
      tiles_.strokeTile = hit->tile;
    }
    // Records of a stroke that started outside every tile are dropped to its end.
    if (!tiles_.strokeTile || *tiles_.strokeTile >= tiles_.tiles.tiles.size()) continue;
    const ExtremeTile& tile = tiles_.tiles.tiles[*tiles_.strokeTile];
    const std::size_t at = tiles_.records.size();
    tiles_.records.insert(tiles_.records.end(), r, r + kSize);
    const Vec2 css = sceneToScreen(tile.toModel(screenToScene({r[X], r[Y]}, v)), v);
    tiles_.records[at + X] = css.x;
    tiles_.records[at + Y] = css.y;
    if (phase == Up || phase == Cancel) {
      flush();
      tiles_.strokeTile.reset();
    }
  }
  flush();
  touch();
  if (!refusal.empty()) return refuse(refusal);
  return made;
}

}  // namespace ink
