#pragma once
// What the Bone and Pose tools share with the Editor's skeleton commands: the selected bone,
// the weights display, the pose context and the IK chain length.
#include <cstddef>
#include <string>

#include "core/editor/edit_context.hpp"

namespace ink {

/// A press this close to a joint (a bone's head or tail) starts from it, CSS px.
inline constexpr double kJointReachCss = 10.0;
/// A click this close to a bone's segment selects it, CSS px.
inline constexpr double kBoneReachCss = 6.0;

struct SkeletonState {
  mutable std::string selectedBone;  // cleared on the first look after its model lost it
  /// A drag of the selected bone's tail turns it only once the bone was chosen (a click or
  /// selectBone); right after a bone is dragged out, a drag from its tail adds the next bone.
  bool tailTurns = false;
  bool showWeights = false;
  std::string poseInstance;  // "" = no pose context
  double poseFrame = 0;
  std::size_t ikChainLength = 1;
  /// How many groups a Pose-tool drag on a group's point turns: 0 the group and every ancestor
  /// up to the root, 1 the group alone (about its anchor), more a chain of that many.
  std::size_t groupChainLength = 0;
};

}  // namespace ink
