// The studio's expression generation (dissertation 6.3.2, docs/faces.md "Expressions for new
// viewpoints"): planned in core/commands/expression_edits, committed as one undo step.
#include "core/studio/studio.hpp"

namespace ink {

namespace {

Result<ExpressionMethod> methodNamed(std::string_view name) {
  if (name == "robust" || name.empty()) return ExpressionMethod::Robust;
  if (name == "ratio") return ExpressionMethod::Ratio;
  return refuse("no generation method " + std::string(name) + " (robust or ratio)");
}

}  // namespace

Result<ExpressionReport> Studio::generateExpressions(const std::string& modelId, std::string_view method) {
  Result<ExpressionMethod> how = methodNamed(method);
  if (!how) return how.refusal();
  Result<PlannedExpressions> plan = planGenerateExpressions(document(), modelId, how.value());
  if (!plan) return plan.refusal();
  PlannedExpressions& p = plan.value();
  if (p.edit.edit.empty()) return done(Result<ExpressionReport>(std::move(p.report)));
  Result<std::string> committed = editor_.commitEdit(std::move(p.edit));
  if (!committed) return done(Result<ExpressionReport>(committed.refusal()));
  return done(Result<ExpressionReport>(std::move(p.report)));
}

}  // namespace ink
