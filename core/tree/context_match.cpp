#include "core/tree/context_match.hpp"

namespace ink {

namespace {
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

bool same(const PatternModule& p, const ModuleString& s, std::size_t j) {
  return s.modules[j].symbol == p.symbol && s.modules[j].paramCount == p.paramCount;
}
}  // namespace

void ContextMatcher::index(const ModuleString& s) {
  partner_.assign(s.size(), kNone);
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.modules[i].symbol == '[') {
      open.push_back(i);
    } else if (s.modules[i].symbol == ']' && !open.empty()) {
      partner_[i] = open.back();
      partner_[open.back()] = i;
      open.pop_back();
    }
  }
}

bool ContextMatcher::matchLeft(const Rule& rule, const ModuleString& s, std::size_t i,
                               const std::array<bool, kSymbolCount>& ignored) {
  leftAt_.resize(rule.left.size());
  std::size_t j = i;  // one past the next module to look at
  for (std::size_t p = rule.left.size(); p-- > 0;) {
    for (;;) {
      if (j == 0) return false;
      const Symbol sym = s.modules[j - 1].symbol;
      if (sym == ']') {  // a branch beside the path back to the root: skip it whole
        if (partner_[j - 1] == kNone) return false;
        j = partner_[j - 1];
      } else if (sym == '[' || (ignored[sym] && sym != rule.left[p].symbol)) {
        --j;  // out of the branch, onto the axis it grows from
      } else {
        break;
      }
    }
    if (!same(rule.left[p], s, j - 1)) return false;
    leftAt_[p] = --j;
  }
  return true;
}

bool ContextMatcher::matchRight(const Rule& rule, const ModuleString& s, std::size_t i,
                                const std::array<bool, kSymbolCount>& ignored) {
  std::size_t j = i + 1;
  const std::size_t n = s.size();
  for (const PatternModule& p : rule.right) {
    if (p.symbol == ']') {  // to the end of the branch the match is in
      for (;;) {
        if (j >= n) return false;
        const Symbol sym = s.modules[j].symbol;
        if (sym == ']') break;
        j = sym == '[' ? (partner_[j] == kNone ? n : partner_[j] + 1) : j + 1;
      }
      ++j;
      continue;
    }
    for (;;) {
      if (j >= n) return false;
      const Symbol sym = s.modules[j].symbol;
      if (sym == '[' && p.symbol != '[') {  // a side branch the pattern does not enter
        j = partner_[j] == kNone ? n : partner_[j] + 1;
      } else if (ignored[sym] && sym != p.symbol) {
        ++j;
      } else {
        break;
      }
    }
    if (!same(p, s, j)) return false;
    const auto v = s.paramsOf(j);
    values_.insert(values_.end(), v.begin(), v.end());
    ++j;
  }
  return true;
}

bool ContextMatcher::bind(const Rule& rule, const ModuleString& s, std::size_t i,
                          const std::array<bool, kSymbolCount>& ignored) {
  if (!same(rule.predecessor, s, i)) return false;
  values_.clear();
  if (!rule.left.empty()) {
    if (!matchLeft(rule, s, i, ignored)) return false;
    for (std::size_t j : leftAt_) {
      const auto v = s.paramsOf(j);
      values_.insert(values_.end(), v.begin(), v.end());
    }
  }
  const auto v = s.paramsOf(i);
  values_.insert(values_.end(), v.begin(), v.end());
  return rule.right.empty() || matchRight(rule, s, i, ignored);
}

}  // namespace ink
