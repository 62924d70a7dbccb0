#pragma once
// Whether a rule applies to a module of a bracketed string, and the parameters it binds (left
// context, predecessor, right context, in that order). Contexts are matched as in ABOP 1.8: a
// left context skips whole branches back to the axis the module grows from; a right context
// skips branches its pattern does not enter, and "]" in it means "the end of this branch".
// Ignored symbols (the rules' `ignore:` list) are skipped on both sides.
#include <array>
#include <span>
#include <vector>

#include "core/tree/lsystem.hpp"
#include "core/tree/module_string.hpp"

namespace ink {

class ContextMatcher {
 public:
  /// Pairs the brackets of `s` (needed before contexts are matched in it).
  void index(const ModuleString& s);
  /// True if `rule`'s predecessor and contexts match module i of `s`; then bound() holds the
  /// parameters. The condition is the caller's.
  bool bind(const Rule& rule, const ModuleString& s, std::size_t i, const std::array<bool, kSymbolCount>& ignored);
  std::span<const double> bound() const { return values_; }

 private:
  bool matchLeft(const Rule& rule, const ModuleString& s, std::size_t i, const std::array<bool, kSymbolCount>& ignored);
  bool matchRight(const Rule& rule, const ModuleString& s, std::size_t i, const std::array<bool, kSymbolCount>& ignored);
  std::vector<std::size_t> partner_;  // the index of each bracket's partner; npos if unpaired
  std::vector<std::size_t> leftAt_;   // where the left context's modules matched, pattern order
  std::vector<double> values_;
};

}  // namespace ink
