#pragma once
// The outcome of planning a model operation: the steps that do it, or why it was refused.
#include <string>
#include <vector>

#include "core/doc/model_step.hpp"

namespace ink {

struct OpPlan {
  bool ok = false;
  std::string error;             // why it was refused (nothing to apply)
  std::vector<ModelStep> steps;  // what to apply, in order
  std::string id;                // what it created, if anything
  static OpPlan refuse(std::string why) { return {false, std::move(why), {}, {}}; }
  static OpPlan done(std::vector<ModelStep> steps, std::string id = {}) {
    return {true, {}, std::move(steps), std::move(id)};
  }
};

}  // namespace ink
