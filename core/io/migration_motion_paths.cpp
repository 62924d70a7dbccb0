#include "core/io/migration_motion_paths.hpp"

namespace ink::io {

Result<> sixToSevenMotionPaths(Document& doc) {
  doc.timeline.motionPaths.clear();
  return {};
}

}  // namespace ink::io
