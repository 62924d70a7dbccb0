#pragma once
// Expressions generated for new viewpoints (dissertation 6.3.2-6.3.3, docs/faces.md): from an
// emotion channel's versions drawn at one viewpoint vp0 and the animator's neutral hint at each
// other viewpoint vpk, every missing version at (vpk, degree): a copy of the hint whose
// channel's parts are the emotional version carried over to vpk, control point by control
// point. A pure function of the model: what to add, what to replace, what it left alone.
#include <optional>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace ink {

enum class ExpressionMethod {
  Robust,  // the emotion's displacement carried by the local linear map neutral vp0 -> vpk (default)
  Ratio,   // eq. 6.6: per control point, the diagonal ratio matrices in the part-local frame
};

struct GeneratedVersion {
  std::string name;  // "mouth smile 100 % at Y 90°, X 0°"
  /// The version, marked generated. Its id is the replaced extreme's, or empty for a new one
  /// (the command gives it one from the document's id source).
  Extreme extreme;
  std::optional<std::size_t> replaces;  // index in Model::extremes of the generated one it replaces
  bool unchanged = false;               // it replaces one exactly like it (nothing to do)
};

struct ExpressionGeneration {
  std::vector<GeneratedVersion> made;      // where no extreme sat
  std::vector<GeneratedVersion> replaced;  // the generator's own, untouched since: made again
  std::vector<std::string> keptEdited;     // "mouth smile 100 % at Y 90°, X 0°": the animator edited it
  std::vector<std::string> keptDrawn;      // a drawn extreme sits there: never touched
  std::vector<std::string> problems;       // per emotion channel or version, why nothing was generated
};

/// Every version of every emotion channel of `m` at every hint's viewpoint, for each degree
/// drawn at vp0. Each curve of a channel's parts is first refined to one common segment
/// structure across every extreme the generation reads (its neutral at vp0, the drawn versions,
/// the hints; core/model/common_segments.hpp), so that control point i of curve l corresponds
/// in all of them; generated versions have that structure.
ExpressionGeneration generateExpressions(const Model& m, ExpressionMethod method = ExpressionMethod::Robust);

}  // namespace ink
