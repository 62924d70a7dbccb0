#pragma once
// One frame of the animation across the levels: time → the tracks applied to the scene →
// per instance its in-between (level 1), or its rigged parts posed and ordered by depth (level
// 2), or its tree drawn from the repository's branches and foliage (chapter 8), its group
// hierarchy turned (level 3) → placed on the screen, instances back to front. Consecutive
// gaseous phenomena in that order are one block whose particles are sorted and drawn together
// (chapter 9, frame_gas.cpp); a phenomenon model's own extremes (its path) are never drawn.
// An ordinary model with approximate 3D objects and paint (chapter 5, frame_approx.cpp) draws
// each stroke of paint as one stroke right after its primitive in the in-between's order.
// For playback and scrubbing the per-model caches and the output memory (every stroke and its
// arrays) are kept from frame to frame; each in-between is written already placed, straight
// into the output.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/approx/paint_views.hpp"
#include "core/anim/timeline.hpp"
#include "core/doc/document_model.hpp"
#include "core/frame/evaluated_frame.hpp"
#include "core/group/group_turns.hpp"
#include "core/face/expression_cache.hpp"
#include "core/gas/gas_drawing.hpp"
#include "core/gas/gas_particles.hpp"
#include "core/rig/rigged_model.hpp"
#include "core/tree/tree_drawing.hpp"
#include "core/tree/tree_repository.hpp"

namespace ink {

class FrameEvaluator {
 public:
  /// Precomputes every model's in-between structure (a rigged model's per part). Call again
  /// whenever a model changes. The rigged instances' drawing orders are kept (an edit in the
  /// middle of a drag does not reset the hysteresis), except those whose model no longer has
  /// as many views. A tree model's skeleton is grown here, again only when its rules, seed,
  /// depth or open values changed; its repository is every model with a tree role, in this
  /// order, drawn from their in-between caches. A phenomenon model's components are the
  /// models its spec lists (not phenomena, not trees, not itself), drawn from their caches.
  /// An ordinary model (no skeleton, not a tree or a phenomenon) with approximate 3D objects
  /// and paint has its objects built (again only those whose source, shape or depth changed)
  /// and its paint placed in every extreme (PaintViews).
  void setModels(const std::vector<DocumentModel>& models);
  /// Evaluates `frame` of the scene: all tracks at that frame applied to the instances and the
  /// camera, each instance's channel coordinates from its orientation relative to the camera,
  /// its drawing evaluated, projected and placed. Instances whose model is missing, or whose
  /// origin is behind the camera, are left out. Valid until the next call. A rigged instance's
  /// order starts from its order at the last frame evaluated for it when that frame is within
  /// one frame of this one (playback, the same frame again); after a jump it starts from the
  /// drawn order (the nearest whole extreme's), so a frame scrubbed to is drawn as when the
  /// project is opened there.
  const EvaluatedFrame& evaluate(const Scene& scene, const Timeline& timeline, double frame);
  /// The same frame drawn on the side (onion skins): reads the orders as evaluate does but
  /// leaves them as they were, so the frame on show keeps its hysteresis.
  const EvaluatedFrame& evaluateAside(const Scene& scene, const Timeline& timeline, double frame);
  /// Forgets the drawing orders kept for the hysteresis: the next frame is drawn as when the
  /// project is opened there, whatever was evaluated before (rendering a frame range).
  void forgetOrders() {
    viewOrder_.clear();
    treeOrder_.clear();
  }
  /// How many times a tree's skeleton has been grown (each setModels that changed its growth).
  std::size_t treesGrown() const { return treesGrown_; }
  /// How many approximate 3D objects have been built (each setModels that changed one).
  std::size_t objectsBuilt() const { return objectsBuilt_; }

 private:
  struct ApproxEntry;
  struct ModelEntry {
    std::vector<Channel> channels;
    std::vector<PointGroup> groups;  // the hierarchy every instance of the model turns
    ExpressionCache cache;  // level 1 with the facial emotion channels (core/face)
    RiggedModel rig;  // used when the model has bones
    bool rigged = false;
    bool tree = false;  // a tree model: drawn by its TreeEntry
    bool gas = false;   // a phenomenon model: its particles drawn by its GasEntry
    ApproxEntry* approx = nullptr;  // its paint on approximate 3D objects, if it has some
  };
  // An ordinary model's paint on its approximate 3D objects (frame_approx.cpp): the meshes,
  // kept across setModels while their objects are the same, the paint's places per extreme,
  // and where each stroke of paint goes in the drawing order.
  struct ApproxEntry {
    std::vector<ApproxObject> objects;  // as the meshes were built from
    std::vector<ApproxMesh> meshes;     // one per object (empty: could not be built)
    PaintViews paint;
    std::unordered_map<std::string, std::uint32_t> curveNumber;  // the model's curves, numbered
    std::vector<std::vector<std::uint32_t>> order;   // per extreme: curve numbers, back to front
    std::vector<std::vector<std::uint32_t>> placeIn; // per extreme, per curve number: its place in `order`
    std::vector<std::int32_t> primitive;  // per paint stroke: its primitive's number, -1 on top
    bool smooth = false;                  // blended with the Smooth mode's weights
    // Scratch for a frame.
    std::vector<std::int32_t> drawnAt;    // per curve number: its place in the instance's strokes, or -1
    std::vector<std::uint32_t> slot, byslot;  // per paint stroke: strokes of the in-between before it
    std::vector<std::uint32_t> rank;          // per paint stroke: its primitive's place in the nearest extreme
  };
  std::unordered_map<std::string, std::unique_ptr<ApproxEntry>> approx_;
  std::size_t objectsBuilt_ = 0;
  void setApprox(const std::vector<DocumentModel>& models);  // frame_approx.cpp
  /// Inserts the model's paint among its in-between's `n` strokes at frame_.drawing[at ..];
  /// returns how many strokes it added.
  std::size_t drawPaint(ApproxEntry& approx, const ModelEntry& model, const EvaluatedInstance& one, std::size_t at,
                        std::size_t n);
  // A phenomenon model: its spec, where its path's channels are, its component lists as
  // repository indices (-1: the id names no model that can be one).
  struct GasEntry {
    GasSpec spec;
    int yaw = -1, pitch = -1;
    // The curves of its parts holding the boundaries and the acceleration curve, in part order.
    std::vector<std::string> boundaryA, boundaryB, acceleration;
    std::vector<std::int32_t> components, speedlines, afterPhysics;
    std::size_t lastStrokes = 0;  // the most strokes a block it began drew, for the frame's reserve
  };
  std::unordered_map<std::string, std::unique_ptr<GasEntry>> gas_;
  GasRepository gasRepository_;
  GasDrawing gasDrawing_;  // the in-betweens of components, memoised across frames
  std::vector<Stroke> gasPath_;  // scratch: a phenomenon's in-between (its path)
  std::vector<std::vector<GasParticle>> gasParticles_;  // per instance of a block
  std::vector<GasInstanceToDraw> gasBlock_;
  void setGas(const std::vector<DocumentModel>& models);  // frame_gas.cpp
  /// Draws the block of phenomenon instances order_[first .. last) into the drawing at `at`.
  std::size_t drawGasBlock(std::size_t first, std::size_t last, const Scene& animated, double seconds,
                           std::size_t at);
  // A tree model's skeleton, kept across setModels while its growth is the same.
  struct TreeEntry {
    TreeSpec spec;
    bool tried = false;  // grown from `spec` at least once
    bool grown = false;  // the rules grew a skeleton (else nothing is drawn)
    TreeSkeleton skeleton;
    TreeAssignment assignment;
    std::size_t lastStrokes = 0;  // the most strokes an instance of it drew, for the frame's reserve
  };
  std::unordered_map<std::string, std::unique_ptr<TreeEntry>> trees_;
  TreeRepository repository_;
  TreeDrawing treeDrawing_;  // scratch shared by the trees drawn in a frame
  std::size_t treesGrown_ = 0;
  std::vector<std::unique_ptr<ModelEntry>> models_;
  std::unordered_map<std::string, std::size_t> modelIndex_;
  // Kept between frames so that a frame allocates nothing once the first has been drawn.
  std::vector<EvaluatedInstance> seen_;  // in scene order, before sorting by depth
  std::vector<std::size_t> seenModel_, seenInstance_, order_;
  Scene animated_;  // the scene at the frame: its value names are strings, kept to be reused
  GroupAngles angles_;  // the instance's group angles, from its values
  // Per rigged instance id: its views' order at the last frame evaluated for it, for the hysteresis.
  struct LastOrder {
    std::string modelId;
    double frame = 0;
    std::vector<std::size_t> views;
  };
  std::unordered_map<std::string, LastOrder> viewOrder_;
  // Per tree instance id: its branches' order at the last frame evaluated for it (the same rules).
  std::unordered_map<std::string, LastOrder> treeOrder_;
  std::vector<std::size_t> asideTreeOrder_;
  void setTrees(const std::vector<DocumentModel>& models);  // frame_trees.cpp
  std::size_t drawTree(const Instance& instance, const Camera& camera, const Timeline& timeline, double frame,
                       bool remember, std::size_t at);
  std::vector<std::size_t> asideOrder_;
  const EvaluatedFrame& run(const Scene& scene, const Timeline& timeline, double frame, bool remember);
  std::vector<Stroke> spare_;  // strokes beyond the last frame's drawing, memory kept
  EvaluatedFrame frame_;
};

/// One frame on its own (see FrameEvaluator::evaluate), building every cache for it: keep a
/// FrameEvaluator when evaluating many frames.
EvaluatedFrame evaluateFrame(const std::vector<DocumentModel>& models, const Scene& scene, const Timeline& timeline,
                             double frame);

}  // namespace ink
