#pragma once
// How a planned model, scene, timeline or skeleton edit is committed, by the Editor's commands
// and by tools alike: refused as planned or when it would leave a model unsaveable
// (model_soundness.hpp), else one undo step, with the edit target and selection kept valid.
#include "core/commands/approx_edits.hpp"
#include "core/commands/edit_plan.hpp"
#include "core/editor/edit_context.hpp"
#include "core/commands/model_soundness.hpp"

namespace ink {

/// The id of what the plan created ("" when it created nothing), or why not.
inline Result<std::string> commitPlanned(EditContext& ctx, EditPlan plan) {
  if (!plan) return plan.refusal();
  PlannedEdit& p = plan.value();
  keepApproxReferences(ctx.doc, p.edit);  // a curve or extreme gone: the 3D objects' references follow
  if (auto why = modelsStaySound(ctx.doc, p.edit)) return refuse(std::move(*why));
  ctx.commitPlain(std::move(p.edit));
  ctx.validateTarget();
  ctx.setSelection(ctx.selection);
  return std::move(p.id);
}

}  // namespace ink
