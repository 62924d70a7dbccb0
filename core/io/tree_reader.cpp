// Format 8: a tree model's "tree" and a repository element's "treeRole". Each value is checked
// as it is read; the rules must read (the rule reader's "line L, column C: ..." goes into the
// message), the open values must be the rules' own, and the saved assignment must fit the
// repository sizes it claims. A tree model that has extremes keeps them, undrawn (a tree is
// grown from its rules); a tree cannot have a tree role (checked with the model).
#include <algorithm>

#include "core/doc/tree_in_project.hpp"
#include "core/io/project_reader.hpp"
#include "core/tree/lsystem_reader.hpp"

namespace ink::io {

bool ProjectReader::readTreeRole(TreeRole& out) {
  static constexpr TreeRole kRoles[] = {TreeRole::Branch, TreeRole::Foliage};
  return readName(out, kRoles);
}

bool ProjectReader::readTree(TreeSpec& out) {
  static constexpr std::string_view kNames[] = {"preset", "rules", "seed", "depth", "open", "foliageOrder",
                                                "widths", "foliageScale", "detail", "wind", "assignment"};
  if (!expectKind(JsonKind::Object, "a tree object {rules, seed, ...}")) return false;
  out = TreeSpec{};
  out.isTree = true;
  std::uint32_t seen = 0;
  std::int64_t n = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readText(out.preset, kMaxIdBytes);
      case 1: return readText(out.rules, kRuleTextLimit);
      case 2: {
        std::string text;
        if (!readText(text, 40)) return false;
        Result<std::uint64_t> seed = seedOfText(text);
        if (!seed) return fail(seed.error());
        out.seed = seed.value();
        return true;
      }
      case 3: return readInteger(n, -1, 100) && (out.depth = int(n), true);
      case 4: return readIdValues(out.open, 1000, "open value", kOpenValue);
      case 5: return readInteger(n, 0, 1000) && (out.foliageOrder = int(n), true);
      case 6: return readTreeWidths(out.widths);
      case 7: return readScalar(out.foliageScale, kFoliageScale);
      case 8: {
        static constexpr FoliageDetail kDetails[] = {FoliageDetail::GlobalOutline, FoliageDetail::BranchOutlines,
                                                     FoliageDetail::EveryElement};
        return readName(out.detail, kDetails);
      }
      case 9: return readTreeWind(out.wind);
      default: return readAssignment(out);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (!(seen & 2u)) return missing("rules");
  return checkTree(out);
}

bool ProjectReader::readTreeWidths(AgeWidths& out) {
  static constexpr std::string_view kNames[] = {"tip", "trunk", "exponent"};
  if (!expectKind(JsonKind::Object, "an object {tip, trunk, exponent}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readScalar(out.tip, kTreeWidth);
      case 1: return readScalar(out.trunk, kTreeWidth);
      default: return readScalar(out.exponent, kWidthExponent);
    }
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::readTreeWind(TreeWind& out) {
  static constexpr std::string_view kNames[] = {"strength", "direction", "gusts"};
  if (!expectKind(JsonKind::Object, "an object {strength, direction, gusts}")) return false;
  std::uint32_t seen = 0;
  auto onField = [&](int field) {
    switch (field) {
      case 0: return readScalar(out.strength, kWindStrength);
      case 1: return readScalar(out.direction, kDegrees);
      default: return readScalar(out.gusts, kWindGusts);
    }
  };
  return readFields(kNames, seen, onField);
}

bool ProjectReader::readAssignment(TreeSpec& out) {
  static constexpr std::string_view kNames[] = {"branches", "foliage", "forBranches", "forFoliage"};
  if (!expectKind(JsonKind::Object, "an assignment {branches, foliage, forBranches, forFoliage}")) return false;
  std::uint32_t seen = 0;
  std::int64_t n = 0;
  TreeAssignment& a = out.assignment;
  auto onField = [&](int field) {
    switch (field) {
      case 0:
        return readList(kMaxAssignedBranches, "assigned branches", "an array of branch element indices", [&](std::size_t) {
          return readInteger(n, 0, kMaxRepositoryElements - 1) && (a.branchElement.push_back(std::uint32_t(n)), true);
        });
      case 1:
        return readList(kMaxAssignedBranches, "assigned branches", "an array of foliage element indices (-1: none)",
                        [&](std::size_t) {
                          return readInteger(n, -1, kMaxRepositoryElements - 1) &&
                                 (a.foliageElement.push_back(std::int32_t(n)), true);
                        });
      case 2: return readInteger(n, 0, kMaxRepositoryElements) && (out.assignedBranches = std::uint32_t(n), true);
      default: return readInteger(n, 0, kMaxRepositoryElements) && (out.assignedFoliage = std::uint32_t(n), true);
    }
  };
  if (!readFields(kNames, seen, onField)) return false;
  if (a.foliageElement.size() != a.branchElement.size()) {
    Scope s(*this, "foliage");
    return fail("expected one entry per branch (" + std::to_string(a.branchElement.size()) + "), got " +
                std::to_string(a.foliageElement.size()));
  }
  for (std::size_t i = 0; i < a.branchElement.size(); ++i) {
    if (a.branchElement[i] < out.assignedBranches) continue;
    Scope s(*this, "branches"), at(*this, i);
    return fail("branch element " + std::to_string(a.branchElement[i]) + " is not below forBranches (" +
                std::to_string(out.assignedBranches) + ")");
  }
  for (std::size_t i = 0; i < a.foliageElement.size(); ++i) {
    if (a.foliageElement[i] < std::int64_t(out.assignedFoliage)) continue;
    Scope s(*this, "foliage"), at(*this, i);
    return fail("foliage element " + std::to_string(a.foliageElement[i]) + " is not below forFoliage (" +
                std::to_string(out.assignedFoliage) + ")");
  }
  return true;
}

bool ProjectReader::checkTree(const TreeSpec& t) {
  LSystemReading read = readLSystem(t.rules);
  if (!read.system) {
    Scope s(*this, "rules");
    return fail("the rules do not read: " + read.system.error());
  }
  const std::vector<OpenValue>& open = read.system.value().open;
  for (const auto& value : t.open) {
    const std::string& name = value.first;
    if (std::any_of(open.begin(), open.end(), [&](const OpenValue& o) { return o.name == name; })) continue;
    Scope s(*this, "open"), at(*this, name);
    std::string names;
    for (const OpenValue& o : open) names += (names.empty() ? "" : ", ") + o.name;
    return fail("the rules have no open value " + name + (names.empty() ? " (they have none)" : " (they have " + names + ")"));
  }
  return true;
}

}  // namespace ink::io
