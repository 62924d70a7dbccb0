#pragma once
// The pieces of the writer (project_writer.cpp: top level and strokes; model_writer.cpp: format
// 2's models, scene and timeline; brush_writer.cpp, group_writer.cpp: format 3's brushes, tips,
// groups and deformation settings; skeleton_writer.cpp: format 4's skeletons and poses), each appending compact JSON on the file grids.
#include <optional>
#include <string>
#include <vector>

#include "core/doc/document.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

/// The top-level fields before the strokes: format, version, name, paper, nextId, sampleLayout.
void writeHead(TextOut& out, const Document& doc);
void writeStroke(TextOut& out, const Stroke& s);  // stroke_writer.cpp
/// A stroke's style object `{"color":...,"fill":...,"pressure":{...},"brush":...}` (stroke_writer.cpp).
void writeStyle(TextOut& out, const StrokeStyle& style);
/// `[r,g,b,a]` on the fraction grid.
void writeColor(TextOut& out, const Rgba& c);
void writeModel(TextOut& out, const DocumentModel& m);
void writeModels(TextOut& out, const std::vector<DocumentModel>& models);
void writeScene(TextOut& out, const Scene& scene);
void writeTimeline(TextOut& out, const Timeline& timeline);
/// `,"motionPaths":[...]` (format 7; motion_path_io.cpp).
void writeMotionPaths(TextOut& out, const std::vector<MotionPath>& paths);
/// `,"brush":{...}` when the brush differs from the solid line's default on the file grid.
void writeBrush(TextOut& out, const BrushStyle& brush);
/// `,"flow":[...]` when there is any.
void writeFlow(TextOut& out, const std::vector<float>& flow);
/// Format 6: a stroke's lean track (nothing when it has none).
void writeLean(TextOut& out, const std::vector<float>& lean);
void writeTips(TextOut& out, const std::vector<BrushTip>& tips);
/// A drawing's groups, leaving out the spans on curves the drawing no longer has.
void writeGroups(TextOut& out, const std::vector<PointGroup>& groups, const std::vector<Stroke>& curves);
/// Format 7: `,"limits":{...}` of one group (group_limits_io.cpp).
void writeGroupLimits(TextOut& out, const GroupLimits& limits);
void writeDeform(TextOut& out, const DeformSettings& deform);
/// Format 4 (skeleton_writer.cpp): `,"skeleton":{...}` when it has bones; `,"partCoords":[...]`
/// and `,"bonePoses":[...]` when there are any.
void writeSkeleton(TextOut& out, const Skeleton& skeleton, const std::vector<Channel>& channels);
void writePartCoords(TextOut& out, const std::vector<PartCoords>& parts);
void writeBonePoses(TextOut& out, const std::vector<BonePose>& poses);
/// Format 8 (tree_writer.cpp): `,"tree":{...}` of a tree model, `,"treeRole":"..."` of a
/// repository element; nothing for any other model.
void writeTree(TextOut& out, const DocumentModel& m);
/// Format 9 (face_writer.cpp): `,"parts":[...]` of an emotion channel, `,"generated":{...}` of a
/// generated extreme, `,"emotionGroups":[...]` of a model with groups; nothing when empty.
void writeChannelParts(TextOut& out, const std::vector<std::string>& partIds);
void writeGenerated(TextOut& out, const std::optional<GeneratedExpression>& generated);
void writeEmotionGroups(TextOut& out, const std::vector<EmotionGroup>& groups);
/// Format 10 (gas_writer.cpp): `,"gas":{...}` of a phenomenon model; nothing for any other.
void writeGas(TextOut& out, const DocumentModel& m);
/// Format 11 (approx_writer.cpp): `,"approx":{...}` of a model with approximate 3D objects;
/// nothing for any other.
void writeApprox(TextOut& out, const DocumentModel& m);

/// Keys as the file holds them: in frame order on the frame grid, one per frame (of keys that
/// land on the same frame, the later in the list wins). Also used by onFileGrid.
std::vector<Key> keysInFileOrder(const std::vector<Key>& keys);
bool keysInFileOrderAlready(const std::vector<Key>& keys);

}  // namespace ink::io
