#pragma once
// How a planned model, scene, timeline or skeleton edit is committed, by the Editor's commands
// and by tools alike: refused as planned or when it would leave a model unsaveable
// (model_soundness.hpp), else one undo step, with the edit target and selection kept valid.
#include "core/commands/edit_plan.hpp"
#include "core/editor/edit_context.hpp"
#include "core/commands/model_soundness.hpp"

namespace ink {

inline EditResult commitPlanned(EditContext& ctx, EditPlan plan) {
  if (!plan.ok) return {false, std::move(plan.error), {}};
  if (auto why = modelsStaySound(ctx.doc, plan.edit)) return {false, std::move(*why), {}};
  ctx.history.commit(ctx.doc, std::move(plan.edit));
  ctx.validateTarget();
  ctx.setSelection(ctx.selection);
  return {true, {}, std::move(plan.id)};
}

}  // namespace ink
