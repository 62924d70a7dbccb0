#include "core/commands/expression_edits.hpp"

#include "core/commands/skeleton_edits.hpp"  // findModel

namespace ink {

namespace {

std::vector<std::string> namesOf(const std::vector<GeneratedVersion>& versions) {
  std::vector<std::string> out;
  for (const GeneratedVersion& v : versions) out.push_back(v.name);
  return out;
}

std::string count(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string messageOf(const ExpressionReport& r, std::size_t changed) {
  std::string m;
  if (!r.made.empty()) m = "Generated " + count(r.made.size(), "expression", "expressions");
  if (!r.replaced.empty()) {
    m += (m.empty() ? "Regenerated " : ", regenerated ") + std::to_string(r.replaced.size());
    if (changed < r.replaced.size()) m += " (" + std::to_string(r.replaced.size() - changed) + " unchanged)";
  }
  if (m.empty()) m = "Nothing generated";
  for (const std::string& n : r.keptEdited) m += "; " + n + ": edited, kept";
  for (const std::string& n : r.keptDrawn) m += "; " + n + ": drawn, kept";
  for (const std::string& p : r.problems) m += "; " + p;
  return m + ".";
}

}  // namespace

Result<PlannedExpressions> planGenerateExpressions(const Document& doc, const std::string& modelId,
                                                   ExpressionMethod method) {
  const DocumentModel* m = findModel(doc, modelId);
  if (!m) return refuse("no model " + modelId);
  bool emotions = false;
  for (const Channel& c : m->channels) emotions = emotions || c.emotion();
  if (!emotions) return refuse("the model has no emotion channels: add one with the parts it changes first");
  ExpressionGeneration g = generateExpressions(*m, method);

  PlannedExpressions out;
  ExpressionReport& r = out.report;
  r.made = namesOf(g.made), r.replaced = namesOf(g.replaced);
  r.keptEdited = g.keptEdited, r.keptDrawn = g.keptDrawn, r.problems = g.problems;
  if (g.made.empty() && g.replaced.empty() && !g.problems.empty()) return refuse(messageOf(r, 0));

  ModelSteps steps;
  std::size_t changed = 0;
  for (GeneratedVersion& v : g.replaced) {
    if (v.unchanged) continue;
    ++changed;
    steps.push_back(step::RemoveExtreme{m->id, *v.replaces, m->extremes[*v.replaces]});
    steps.push_back(step::InsertExtreme{m->id, *v.replaces, std::move(v.extreme)});
  }
  Document ids;
  ids.nextId = doc.nextId;
  std::size_t index = m->extremes.size();
  for (GeneratedVersion& v : g.made) {
    v.extreme.id = ids.newId('e');
    steps.push_back(step::InsertExtreme{m->id, index++, std::move(v.extreme)});
  }
  r.message = messageOf(r, changed);
  if (!steps.empty()) {
    out.edit.edit = modelEdit(doc, std::move(steps), "Generate expressions");
    out.edit.edit.nextIdAfter = ids.nextId;
  }
  return out;
}

}  // namespace ink
