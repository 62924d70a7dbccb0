#pragma once
// "Generate expressions" (dissertation 6.3.2, docs/faces.md): every missing emotional version
// of a model at every hint's viewpoint, planned as one undo step, and what it did in words.
#include <string>
#include <vector>

#include "core/base/fields.hpp"
#include "core/commands/edit_plan.hpp"
#include "core/face/expression_generation.hpp"

namespace ink {

/// What a generation did, by version name ("mouth smile 100 % at Y 90°, X 0°").
struct ExpressionReport {
  std::vector<std::string> made;        // new versions
  std::vector<std::string> replaced;    // the generator's own, made again (unchanged ones too)
  std::vector<std::string> keptEdited;  // generated, then edited by the animator: left as they are
  std::vector<std::string> keptDrawn;   // drawn where a version would go: never touched
  std::vector<std::string> problems;    // emotion channels it could not generate for, and why
  std::string message;                  // all of it in one line, for the status line
  static constexpr auto fields() {
    return std::tuple{field("made", &ExpressionReport::made),           field("replaced", &ExpressionReport::replaced),
                      field("keptEdited", &ExpressionReport::keptEdited), field("keptDrawn", &ExpressionReport::keptDrawn),
                      field("problems", &ExpressionReport::problems),   field("message", &ExpressionReport::message)};
  }
  bool operator==(const ExpressionReport&) const = default;
};

struct PlannedExpressions {
  PlannedEdit edit;  // empty when nothing changes (every version up to date)
  ExpressionReport report;
};

/// New versions get ids from the document's id source; a replaced version keeps its id and its
/// place in the model's extremes. Refused, changing nothing, for an unknown model, a model
/// without emotion channels, and when no channel had anything to generate from (the message
/// says why, channel by channel).
Result<PlannedExpressions> planGenerateExpressions(const Document& doc, const std::string& modelId,
                                                   ExpressionMethod method);

}  // namespace ink
