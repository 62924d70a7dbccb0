#pragma once
// How the skeleton checks name things in their messages: by id, with the animator's name when
// there is one, and numbers as short as they can be.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/rig/bone.hpp"

namespace ink::wording {

/// "'b3' (elbow)", or "'b3'" for a bone without a name.
inline std::string bone(const Bone& b) { return "'" + b.id + "'" + (b.name.empty() ? "" : " (" + b.name + ")"); }

/// 0.8, 1e-07, 12.5: at most 6 significant digits.
inline std::string number(double v) {
  if (std::isnan(v)) return "not a number";
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

/// "part 'p2'" or "curve 'c5'", whichever the binding names.
inline std::string bound(const BoneBinding& b) {
  return b.partId.empty() ? "curve '" + b.curveId + "'" : "part '" + b.partId + "'";
}

}  // namespace ink::wording
