// Reconciliation and model steps on bare models: every curve stays in every extreme, and the
// returned steps revert to the models as they were.
#include <gtest/gtest.h>

#include "core/commands/reconcile.hpp"
#include "core/commands/sorting_order.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {

using namespace ink::test;

namespace {
Stroke curveNamed(const std::string& id, double y) { return strokeThrough(id, {{0, y}, {50, y}, {100, y}}); }

/// DocumentModel "m": extremes A and B (yaw 0 and 90), curves a, b, c in both; part "p" holds a and b.
std::vector<DocumentModel> threeCurves() {
  DocumentModel m = makeDocumentModel("m", "test");
  std::vector<Stroke> curves{curveNamed("a", 0), curveNamed("b", 10), curveNamed("c", 20)};
  m.extremes.push_back(extremeAt("A", {0, 0}, curves));
  m.extremes.push_back(extremeAt("B", {90, 0}, curves));
  m.parts.push_back({"p", "part", {"a", "b"}});
  return {m};
}

std::vector<std::string> ids(const Extreme& e) {
  std::vector<std::string> out;
  for (const Stroke& s : e.curves) out.push_back(s.id + (s.visible ? "" : "~"));
  return out;
}

/// Applies a drawing change to extreme `x` and reconciles; checks the steps revert exactly.
std::vector<ModelStep> change(std::vector<DocumentModel>& models, std::size_t x, std::vector<std::size_t> removeAt,
                              std::vector<std::pair<std::size_t, Stroke>> insert,
                              std::unordered_map<std::string, std::string> pieceOf, std::string part) {
  std::vector<Stroke>& curves = models[0].extremes[x].curves;
  DrawingDelta d;
  for (const Stroke& s : curves) d.beforeOrder.push_back(s.id);
  std::vector<Stroke> gone;
  for (auto it = removeAt.rbegin(); it != removeAt.rend(); ++it) {
    gone.insert(gone.begin(), curves[*it]);
    curves.erase(curves.begin() + std::ptrdiff_t(*it));
  }
  for (auto& [i, s] : insert) {
    d.added.push_back(s.id);
    curves.insert(curves.begin() + std::ptrdiff_t(i), s);
  }
  for (const Stroke& s : gone) d.removed.push_back(&s);
  d.pieceOf = std::move(pieceOf);
  std::vector<DocumentModel> changed = models;
  std::vector<ModelStep> steps = reconcile(models, "m", models[0].extremes[x].id, d, part);
  std::vector<DocumentModel> reverted = models;
  revertSteps(reverted, steps);
  EXPECT_EQ(reverted, changed);
  std::vector<DocumentModel> again = changed;
  EXPECT_TRUE(applySteps(again, steps));
  EXPECT_EQ(again, models);
  return steps;
}
}  // namespace

TEST(Reconcile, a_new_curve_in_a_part_goes_to_the_end_of_the_part_everywhere_hidden_elsewhere) {
  auto models = threeCurves();
  change(models, 1, {}, {{3, curveNamed("n", 30)}}, {}, "p");
  EXPECT_EQ(ids(models[0].extremes[1]), (std::vector<std::string>{"a", "b", "n", "c"}));
  EXPECT_EQ(ids(models[0].extremes[0]), (std::vector<std::string>{"a", "b", "n~", "c"}));
  EXPECT_EQ(models[0].parts[0].curveIds, (std::vector<std::string>{"a", "b", "n"}));
}

TEST(Reconcile, a_new_curve_with_no_part_goes_on_top) {
  auto models = threeCurves();
  auto steps = change(models, 0, {}, {{3, curveNamed("n", 30)}}, {}, "");
  EXPECT_EQ(ids(models[0].extremes[1]), (std::vector<std::string>{"a", "b", "c", "n~"}));
  // One hidden-copy record, no second copy of the stroke in the journal.
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<step::InsertHiddenCopy>(steps[0]));
}

TEST(Reconcile, an_erased_curve_comes_back_hidden_in_its_place) {
  auto models = threeCurves();
  change(models, 0, {1}, {}, {}, "");
  EXPECT_EQ(ids(models[0].extremes[0]), (std::vector<std::string>{"a", "b~", "c"}));
  EXPECT_EQ(ids(models[0].extremes[1]), (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Reconcile, a_curve_erased_where_it_was_the_last_visible_leaves_the_model_and_its_part) {
  auto models = threeCurves();
  models[0].extremes[1].curves[0].visible = false;  // a hidden in B
  change(models, 0, {0}, {}, {}, "");
  EXPECT_EQ(ids(models[0].extremes[0]), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(ids(models[0].extremes[1]), (std::vector<std::string>{"b", "c"}));
  EXPECT_EQ(models[0].parts[0].curveIds, std::vector<std::string>{"b"});
}

TEST(Reconcile, pieces_follow_the_curve_they_were_cut_from_and_join_its_part) {
  auto models = threeCurves();
  change(models, 1, {0}, {{0, curveNamed("a1", 0)}, {1, curveNamed("a2", 0)}},
         {{"a1", "a"}, {"a2", "a"}}, "");
  EXPECT_EQ(ids(models[0].extremes[1]), (std::vector<std::string>{"a~", "a1", "a2", "b", "c"}));
  EXPECT_EQ(ids(models[0].extremes[0]), (std::vector<std::string>{"a", "a1~", "a2~", "b", "c"}));
  EXPECT_EQ(models[0].parts[0].curveIds, (std::vector<std::string>{"a", "b", "a1", "a2"}));
}

TEST(SortingOrder, reorder_steps_reach_any_permutation_and_revert) {
  auto models = threeCurves();
  std::vector<DocumentModel> before = models;
  std::vector<std::string> want{"c", "a", "b"};
  auto steps = reorderSteps(models[0], models[0].extremes[0], want);
  ASSERT_TRUE(applySteps(models, steps));
  EXPECT_EQ(ids(models[0].extremes[0]), want);
  EXPECT_EQ(models[0].extremes[1], before[0].extremes[1]);
  revertSteps(models, steps);
  EXPECT_EQ(models, before);
}

TEST(SortingOrder, hiding_a_hidden_curve_is_no_change) {
  auto models = threeCurves();
  models[0].extremes[0].curves[2].visible = false;
  StepsPlan p = planSetVisible(models[0], "A", "c", false);
  EXPECT_TRUE(p.ok());
  EXPECT_TRUE(p.value().empty());
}

TEST(ModelSteps, a_step_naming_something_missing_is_refused_and_a_failing_journal_rolls_back) {
  auto models = threeCurves();
  std::vector<DocumentModel> before = models;
  std::vector<ModelStep> steps{step::SetVisible{"m", "A", 0, true, false},
                               step::MoveCurve{"m", "nope", 0, 1}};
  EXPECT_FALSE(applySteps(models, steps));
  EXPECT_EQ(models, before);
  EXPECT_FALSE(applyStep(models, step::RemoveCurve{"m", "A", 0, curveNamed("b", 10)}));  // wrong id there
}

}  // namespace ink
