#pragma once
// The Bone tool: builds the target model's rest skeleton on the canvas (model px = scene px
// while an extreme is the target). A drag from empty paper adds a root bone; a drag from a
// joint adds a bone there (from a bone's tail: its child; from a root's head: another root at
// that point); a click on a bone selects it; a drag of the clicked (selected) bone's tail turns
// it in the drawing plane and sets its length (a bone just dragged out is selected too, but a
// drag from its tail adds the next bone of the chain). Each is one undo step, committed on release.
#include <optional>
#include <string>

#include "core/editor/skeleton_state.hpp"
#include "core/editor/tool_state.hpp"

namespace ink {

class BoneTool : public ToolState {
 public:
  explicit BoneTool(SkeletonState& skeleton) : skel_(skeleton) {}
  void down(EditContext& ctx, const PointerEvent& e) override;
  void move(EditContext& ctx, const PointerEvent& e) override;
  void up(EditContext& ctx, const PointerEvent& e) override;
  void cancel(EditContext& ctx) override;
  bool active() const override { return mode_ != Mode::Idle; }
  void drawOverlay(const EditContext& ctx, Overlay& out) const override;

 private:
  enum class Mode { Idle, Pressing, NewBone, Turning };
  struct Hit {
    std::string boneId;  // "" = empty paper
    bool joint = false;  // on a joint (else on the bone's segment)
    bool tail = false;   // the joint is the bone's tail (else its head)
  };
  Hit hitAt(const EditContext& ctx, Vec2 scene) const;
  void startDrag(EditContext& ctx);

  SkeletonState& skel_;
  Mode mode_ = Mode::Idle;
  Vec2 downCss_{0, 0}, start_{0, 0}, now_{0, 0};
  Hit hit_;
  std::string parent_;  // of the bone being dragged out
  std::optional<Skeleton> preview_;  // the skeleton while a tail is turned
};

}  // namespace ink
