#pragma once
// A planned document edit: the Edit to commit, or why it was refused.
#include "core/doc/edit.hpp"
#include "core/commands/op_plan.hpp"

namespace ink {

struct EditPlan {
  bool ok = false;
  std::string error;
  Edit edit;
  std::string id;  // what it created, if anything
  static EditPlan refuse(std::string why) {
    EditPlan p;
    p.error = std::move(why);
    return p;
  }
};

/// An OpPlan (model steps) as an edit of `doc`.
EditPlan fromOpPlan(const Document& doc, OpPlan plan, std::string label);

}  // namespace ink
