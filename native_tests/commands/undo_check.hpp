#pragma once
// What every command's test asks of its edit: committed on the document, undo gives back the
// document before it and redo the one after.
#include <gtest/gtest.h>

#include "core/commands/edit_plan.hpp"
#include "core/doc/history.hpp"

namespace ink::test {

inline void commitAndCheckUndo(Document& doc, History& h, const EditPlan& plan) {
  ASSERT_TRUE(plan.ok()) << plan.error();
  const Document before = doc;
  h.commit(doc, plan.value().edit);
  const Document after = doc;
  ASSERT_TRUE(h.undo(doc));
  EXPECT_EQ(doc, before);
  ASSERT_TRUE(h.redo(doc));
  EXPECT_EQ(doc, after);
}

}  // namespace ink::test
