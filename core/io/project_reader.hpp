#pragma once
// Reads project text of the current format version straight into a fresh Document, checking
// every value as it goes (docs/file-format.md). The first problem stops reading and is reported
// as "<path in the file>: <what is wrong>", e.g. "strokes[3].path.points: expected 3n+1 control
// points (x, y pairs), got 8 points". A file of an older version is read by the same code: the
// fields its version did not know (core/io/format_fields.hpp) are skipped like any unknown
// field, and the caller runs the migration steps on the document. The caller only ever sees a
// complete Document or an error.
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/base/result.hpp"
#include "core/doc/document.hpp"
#include "core/gas/gas_checks.hpp"
#include "core/io/file_quantities.hpp"
#include "core/io/instance_fields.hpp"
#include "core/io/json_cursor.hpp"
#include "core/io/load_limits.hpp"
#include "core/io/migrations.hpp"
#include "core/anim/key_names.hpp"
#include "core/model/channel_names.hpp"

namespace ink::io {

class ProjectReader {
 public:
  /// Files from table.oldest up to table.current() are read; those of an older version
  /// without the fields that table's later steps added.
  ProjectReader(std::string_view text, const LoadLimits& limits, const Migrations& table);

  /// The document as the file holds it (of the file's version), or the first problem found.
  Result<Document> read();
  /// The text as one "gas" object of the current format (every field optional) over `base`:
  /// the settings the Gas panel sends, refused with the field's path as a file would be.
  Result<GasSpec> readGasSettings(GasSpec base);
  /// The file's version once its header was accepted, else -1.
  int fileVersion() const { return fileVersion_; }

 private:
  struct Step {
    std::string_view key;  // empty for an array index
    std::size_t index;
  };
  // Names the part of the file being read, for as long as it is in scope (the key must live as long).
  class Scope {
   public:
    Scope(ProjectReader& r, std::string_view key) : r_(r) { r.path_.push_back({key, 0}); }
    Scope(ProjectReader& r, std::size_t index) : r_(r) { r.path_.push_back({{}, index}); }
    ~Scope() { r_.path_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    ProjectReader& r_;
  };
  struct Header;

  std::string pathText() const;
  bool fail(const std::string& what);
  bool failAt(std::size_t index, const std::string& what);
  bool check(bool cursorOk) { return cursorOk || recordTextError(); }
  bool recordTextError();
  bool expectKind(JsonKind kind, const char* expected);
  bool expectElementNumber(std::size_t index) {
    return in_.peek() == JsonKind::Number || refuseElement(index);
  }
  bool refuseElement(std::size_t index);
  bool skipUnknown(const std::string& key);
  bool duplicate(const std::string& key);
  bool missing(const char* key);

  template <std::size_t N, class F>
  bool readFields(const std::string_view (&names)[N], std::uint32_t& seen, F&& onField, std::uint32_t unknown = 0);
  /// For readFields' `unknown`: the bit of field `index` when the file's version does not know it.
  std::uint32_t unknownBit(FormatField f, int index) const { return unknown_.has(f) ? 1u << index : 0; }
  template <class T>
  static bool convert(const JsonNumber& n, Quantity q, T& out, bool& finite);
  bool refuse(const JsonNumber& n, Quantity q, bool finite, std::size_t index, const std::string& what);
  template <class T>
  bool value(const JsonNumber& n, Quantity q, T& out, std::size_t index);
  template <class T>
  bool readScalar(T& out, Quantity q);
  bool readBool(bool& out);
  bool readColor(Rgba& out);

  using IdIndex = std::unordered_map<std::string, std::size_t>;  // id -> index in its list

  bool checkHeader(const Header& h);
  bool readTopField(int field, Document& doc);
  bool readNextId(std::uint64_t& out);
  bool readSampleLayout();
  bool readText(std::string& out, std::size_t maxBytes);
  bool readIdText(std::string& out);
  template <class F>
  bool readList(std::size_t limit, const char* what, const char* expected, F&& onElement);
  bool readStrokes(std::vector<Stroke>& out);
  // `ids` holds the ids met so far in the same list, named `list` in messages.
  bool readStroke(Stroke& s, std::size_t index, IdIndex& ids, const char* list);
  bool readStrokeId(std::string& out, std::size_t index, IdIndex& ids, const char* list);
  bool countStroke();
  bool readDevice(Device& out);
  // The arrays of a stroke, read whole by JsonCursor::numberArray (stroke_arrays.cpp); an
  // array that path cannot take, or a value out of range, is read again carefully, which
  // refuses it with the reason (stroke_reader.cpp).
  bool readSamples(std::vector<Sample>& out);
  bool readPoints(std::vector<Vec2>& out);
  bool readPerPoint(std::vector<float>& out, Quantity q);
  bool readSamplesCarefully(std::vector<Sample>& out);
  bool readPointsCarefully(std::vector<Vec2>& out);
  bool readPerPointCarefully(std::vector<float>& out, Quantity q);
  bool readFit(FitSettings& out);
  bool readPath(StrokePath& out);
  bool checkPathCounts(const StrokePath& p);
  bool readStyle(StrokeStyle& out);
  bool readPressure(PressureCurve& out);

  // Format 2 (model_reader.cpp, scene_reader.cpp, timeline_reader.cpp, document_checks.cpp).
  bool readModels(std::vector<DocumentModel>& out);
  bool readModel(DocumentModel& m);
  bool readChannel(Channel& c);
  bool readPart(Part& p);
  bool readExtreme(Extreme& e);
  bool readNumbers(std::vector<double>& out, Quantity q, std::size_t limit, const char* what);
  bool checkModel(const DocumentModel& m);
  bool checkChannels(const DocumentModel& m);
  bool checkCurveCorrespondence(const DocumentModel& m);
  bool checkParts(const DocumentModel& m);
  bool checkCoords(const DocumentModel& m);
  bool readScene(Scene& out);
  bool readInstance(Instance& out, InstanceFields& fields);
  bool readVec3(glm::dvec3& out, Quantity q);
  bool readOrientation(Orientation& out);
  /// An object {id: value} of at most `limit` entries: an instance's channels or group angles.
  bool readIdValues(std::vector<std::pair<std::string, double>>& out, std::size_t limit, const char* kind, Quantity q);
  bool readCamera(Camera& out);
  bool readOutput(CameraOutput& out);
  bool readTimeline(Timeline& out);
  bool readTrack(Track& out);
  bool readKey(Key& out);
  bool readMotionPath(MotionPath& out);  // motion_path_io.cpp
  bool readChoice(int& out, const std::string_view* names, std::size_t count);
  /// One of `values`, spelled as toName spells it (the names of core/model, core/anim).
  template <class E, std::size_t N>
  bool readName(E& out, const E (&values)[N]) {
    std::string_view names[N];
    for (std::size_t k = 0; k < N; ++k) names[k] = toName(values[k]);
    int i = 0;
    if (!readChoice(i, names, N)) return false;
    out = values[i];
    return true;
  }
  bool readInteger(std::int64_t& out, std::int64_t lo, std::int64_t hi);
  // Format 3 (brush_reader.cpp, group_reader.cpp, group_checks.cpp).
  bool readBrush(BrushStyle& out);
  bool readFlow(std::vector<float>& out);
  bool readLean(std::vector<float>& out);
  bool readTips(std::vector<BrushTip>& out);
  bool readTip(BrushTip& out, std::size_t index, IdIndex& ids);
  bool readGroups(std::vector<PointGroup>& out);
  bool readGroup(PointGroup& out);
  bool readGroupLimits(GroupLimits& out);  // format 7: group_limits_io.cpp
  bool readSpan(GroupSpan& out);
  bool readVec2(Vec2& out, Quantity q);
  bool readDeform(DeformSettings& out);
  /// Ids unique in the list, spans naming `curves` (missingCurve: "no curve %s in ..."), parents
  /// naming groups of the same list without loops. Opens the "groups" scope itself.
  bool checkGroups(const std::vector<PointGroup>& groups, const IdIndex& curves, const char* missingCurve);
  bool checkModelGroups(const DocumentModel& m);
  bool checkTipReferences(const Document& doc);
  // Format 4 (skeleton_reader.cpp, skeleton_file_checks.cpp, part_coords_checks.cpp).
  bool readSkeleton(Skeleton& out);
  bool readBone(Bone& out);
  bool readRest(glm::dquat& out);
  bool readLimits(JointLimits& out);
  bool readLimitPair(double& lo, double& hi);
  bool readBinding(BoneBinding& out);
  bool readWeightKnot(WeightKnot& out);
  bool readOverride(OrderOverride& out);
  bool readOverrideRange(OrderOverride& out);
  bool readPartCoords(std::vector<PartCoords>& out);
  bool readBonePoses(std::vector<BonePose>& out);
  /// The skeleton's rules (the file's own order, so messages name the file's paths), then
  /// rig's checkSkeleton; opens the "skeleton" scope itself.
  bool checkModelSkeleton(const DocumentModel& m);
  bool checkBones(const std::vector<Bone>& bones);
  bool checkBindings(const DocumentModel& m);
  bool checkOverrides(const DocumentModel& m);
  /// Extremes drawn for bound parts: parts bound, one value per channel within range, no part
  /// with two extremes at the same coords.
  bool checkPartCoords(const DocumentModel& m);
  /// An instance's pose names bones of its model's skeleton, each once.
  bool checkBonePoses(const std::vector<BonePose>& poses, const DocumentModel& m);
  // Format 10 (gas_reader.cpp): a phenomenon's spec, over the defaults `out` holds.
  bool readGas(GasSpec& out);
  bool readGasPhysics(GasPhysics& out);
  /// A problem of core/gas/gas_checks at its path within the scopes open.
  bool failGas(const GasProblem& problem);
  /// Every phenomenon's part and component ids (opens the "models" scope itself).
  bool checkPhenomena(const Document& doc);
  // Format 11 (approx_reader.cpp): a model's approximate 3D objects, its references checked
  // once the model is read (checkModelApprox opens the "approx" scope itself).
  bool readApprox(ApproxSpec& out);
  bool readApproxObject(ApproxObject& out);
  bool readTransform3(Transform3& out);
  bool readApproxPose(ApproxPose& out);
  bool readPaintStroke(PaintStroke& out);
  bool readParticles(std::vector<SurfaceParticle>& out);
  bool readSilhouetteCurve(SilhouetteCurve& out);
  bool checkModelApprox(const DocumentModel& m);
  // Format 8 (tree_reader.cpp).
  bool readTree(TreeSpec& out);
  bool readTreeRole(TreeRole& out);
  bool readTreeWidths(AgeWidths& out);
  bool readTreeWind(TreeWind& out);
  bool readAssignment(TreeSpec& out);
  /// The rules read, the open values are theirs (the scopes opened as the tree's fields).
  bool checkTree(const TreeSpec& tree);
  // Format 9 (face_reader.cpp).
  bool readChannelParts(std::vector<std::string>& out);
  bool readGenerated(std::optional<GeneratedExpression>& out);
  bool readEmotionGroups(std::vector<EmotionGroup>& out);
  bool readEmotionGroup(EmotionGroup& g);
  bool readEmotionDegree(EmotionDegree& d);
  /// core/face's emotion rules (emotion_checks.hpp) with the path in the file.
  bool checkEmotions(const DocumentModel& m);
  bool checkDocument(const Document& doc);
  bool checkIdsAcrossModels(const Document& doc);
  bool checkInstances(const Document& doc);
  bool checkTracks(const Document& doc);
  bool checkMotionPaths(const Document& doc);  // motion_path_io.cpp
  /// "<value> is outside lo..hi" for a value already read (the text is gone).
  bool failRange(double v, double lo, double hi, const std::string& what = {});

  JsonCursor in_;
  LoadLimits limits_;
  const Migrations& table_;
  int fileVersion_ = -1;
  FieldSet unknown_;  // fields the file's version does not know
  std::vector<Step> path_;
  std::string error_;
  IdIndex ids_;            // sketch-layer stroke id -> index in "strokes"
  IdIndex extremeIds_;     // curve id -> index in the extreme being read
  std::size_t strokesRead_ = 0;  // sketch layer and extremes, against limits_.maxStrokes
  std::size_t keysRead_ = 0;     // every track's keys, against limits_.maxKeys
  std::vector<InstanceFields> instanceFields_;  // per instance as read, for the checks
  std::vector<JsonNumber> numbers_;  // the array being read (its capacity kept from array to array)
};

/// Puts bones in parents-first order, a bone right after its parent is placed (a parents-first
/// list stays as it is). False, bones untouched, on a missing parent or a loop.
bool sortBonesParentsFirst(std::vector<Bone>& bones);

/// "0..1", "-1000000000..1000000000": the range of a quantity for messages.
std::string rangeText(Quantity q);
/// The number as written, shortened for messages.
std::string shown(std::string_view text);
/// A value already read, for messages ("12.5", "1e+06").
std::string shownNumber(double v);

/// Reads an array of at most `limit` elements (refused as "more than N <what> (the limit)");
/// onElement(index) reads one, with the path naming it.
template <class F>
bool ProjectReader::readList(std::size_t limit, const char* what, const char* expected, F&& onElement) {
  if (!expectKind(JsonKind::Array, expected)) return false;
  return check(in_.elements([&](std::size_t i) {
    if (i >= limit) return fail("more than " + std::to_string(limit) + " " + what + " (the limit)");
    Scope s(*this, i);
    return onElement(i);
  }));
}

/// Reads an object whose fields are `names`: onField(field) reads one, with the path naming
/// it. Unknown fields (and those of `names` whose bit is set in `unknown`: the file's version did
/// not know them) are skipped, a repeated one is refused, `seen` gets a bit per field met.
template <std::size_t N, class F>
bool ProjectReader::readFields(const std::string_view (&names)[N], std::uint32_t& seen, F&& onField,
                               std::uint32_t unknown) {
  static_assert(N <= 32);
  return check(in_.members([&](const std::string& key) {
    std::size_t field = 0;
    while (field < N && key != names[field]) ++field;
    if (field == N || (unknown & (1u << field))) return skipUnknown(key);
    if (seen & (1u << field)) return duplicate(key);
    seen |= 1u << field;
    Scope s(*this, names[field]);
    return onField(int(field));
  }));
}

template <class T>
bool ProjectReader::convert(const JsonNumber& n, Quantity q, T& out, bool& finite) {
  if constexpr (sizeof(T) == sizeof(float)) {
    // A float field is compared with the float nearest each bound: 0.005 written for a spacing
    // clamped to kSpacing.lo reads back as 0.005f, which is not the double 0.005.
    finite = toFloat(n, out);
    return finite && out >= float(q.lo) && out <= float(q.hi);
  } else {
    finite = toDouble(n, out);
    return finite && out >= q.lo && out <= q.hi;
  }
}

template <class T>
bool ProjectReader::value(const JsonNumber& n, Quantity q, T& out, std::size_t index) {
  bool finite;
  if (convert(n, q, out, finite)) [[likely]]
    return true;
  return refuse(n, q, finite, index, {});
}

template <class T>
bool ProjectReader::readScalar(T& out, Quantity q) {
  if (!expectKind(JsonKind::Number, "a number")) return false;
  JsonNumber n;
  return check(in_.readNumber(n)) && value(n, q, out, std::size_t(-1));
}

}  // namespace ink::io
