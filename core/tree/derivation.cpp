#include "core/tree/derivation.hpp"

#include <array>
#include <cmath>

#include "core/tree/context_match.hpp"

namespace ink {

namespace {

std::string withThousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

struct Deriver {
  const LSystem& sys;
  std::vector<double> open;
  TreeRandom random;
  std::vector<std::vector<std::uint32_t>> rulesOf;  // by predecessor symbol, in the text's order
  std::array<bool, kSymbolCount> ignored{};
  ContextMatcher matcher;
  bool anyContext = false;
  std::vector<std::uint32_t> candidates;
  std::vector<double> weights;

  Deriver(const LSystem& s, std::vector<double> o, std::uint64_t seed)
      : sys(s), open(std::move(o)), random(seed), rulesOf(kSymbolCount) {
    for (std::uint32_t r = 0; r < sys.rules.size(); ++r) {
      rulesOf[sys.rules[r].predecessor.symbol].push_back(r);
      anyContext = anyContext || !sys.rules[r].left.empty() || !sys.rules[r].right.empty();
    }
    for (Symbol s : sys.ignored) ignored[s] = true;
  }

  ExprInputs inputs() { return {matcher.bound(), open, &random}; }

  bool applies(const Rule& r, const ModuleString& in, std::size_t i) {
    if (!matcher.bind(r, in, i, ignored)) return false;
    if (!r.condition) return true;
    const double v = evaluate(*r.condition, inputs());
    return v != 0 && v == v;  // not a number is false, as a failed comparison is
  }

  // The rule that rewrites module i (its parameters bound in the matcher), or -1.
  int choose(const ModuleString& in, std::size_t i) {
    candidates.clear();
    weights.clear();
    bool stochastic = false;
    double total = 0;
    for (std::uint32_t r : rulesOf[in.modules[i].symbol]) {
      const Rule& rule = sys.rules[r];
      if (stochastic && !rule.probability) continue;  // once a stochastic rule matched, only stochastic ones compete
      if (!applies(rule, in, i)) continue;
      if (!rule.probability) return int(r);
      stochastic = true;
      const double w = evaluate(*rule.probability, inputs());
      if (!(w > 0) || !std::isfinite(w)) continue;
      candidates.push_back(r);
      weights.push_back(w);
      total += w;
    }
    if (candidates.empty()) return -1;
    double u = random.uniform() * total;
    std::size_t k = 0;
    while (k + 1 < candidates.size() && u >= weights[k]) u -= weights[k++];
    matcher.bind(sys.rules[candidates[k]], in, i, ignored);
    return int(candidates[k]);
  }

  void write(const std::vector<SuccessorModule>& succ, ModuleString& out) {
    for (const SuccessorModule& m : succ) {
      out.modules.push_back({m.symbol, std::uint16_t(m.args.size()), std::uint32_t(out.params.size())});
      for (const Expression& e : m.args) out.params.push_back(evaluate(e, inputs()));
    }
  }

  Result<Done> step(const ModuleString& in, ModuleString& out, int stepNumber, int depth, std::size_t limit) {
    out.clear();
    out.modules.reserve(in.modules.size() * 2);
    if (anyContext) matcher.index(in);
    for (std::size_t i = 0; i < in.modules.size(); ++i) {
      const int r = rulesOf[in.modules[i].symbol].empty() ? -1 : choose(in, i);
      const std::size_t adds = r < 0 ? 1 : sys.rules[r].successor.size();
      if (out.modules.size() + adds > limit)
        return refuse("the derivation stopped at step " + std::to_string(stepNumber) + " of " + std::to_string(depth) +
                      ": the string would pass the limit of " + withThousands(limit) +
                      " modules (lower the depth, or raise the limit)");
      if (r < 0) {
        out.append(in.modules[i].symbol, in.paramsOf(i));
      } else {
        write(sys.rules[r].successor, out);
      }
    }
    return {};
  }
};

}  // namespace

Result<std::vector<double>> openValues(const LSystem& system, const std::vector<OpenValueSetting>& settings) {
  std::vector<double> values;
  for (const OpenValue& o : system.open) values.push_back(o.defaultValue);
  for (const OpenValueSetting& s : settings) {
    std::size_t k = 0;
    while (k < system.open.size() && system.open[k].name != s.name) ++k;
    if (k == system.open.size()) {
      std::string names;
      for (const OpenValue& o : system.open) names += (names.empty() ? "" : ", ") + o.name;
      return refuse("the rules have no open value " + s.name +
                    (names.empty() ? std::string(" (they have none)") : " (they have " + names + ")"));
    }
    if (!std::isfinite(s.value)) return refuse("the open value " + s.name + " is not a finite number");
    values[k] = s.value;
  }
  return values;
}

Result<ModuleString> derive(const LSystem& system, const DeriveOptions& options) {
  auto open = openValues(system, options.open);
  if (!open) return open.refusal();
  const int depth = options.depth.value_or(system.depth);
  if (depth < 0 || depth > 100) return refuse("the depth is a whole number from 0 to 100");
  if (options.moduleLimit == 0 || options.moduleLimit > kModuleLimitCeiling)
    return refuse("the module limit is from 1 to " + withThousands(kModuleLimitCeiling));
  Deriver d(system, std::move(open).value(), options.seed);
  ModuleString current, next;
  d.write(system.axiom, current);
  if (current.size() > options.moduleLimit)
    return refuse("the axiom alone passes the limit of " + withThousands(options.moduleLimit) + " modules");
  if (options.environment) options.environment(current, 0);
  for (int s = 1; s <= depth; ++s) {
    if (auto r = d.step(current, next, s, depth, options.moduleLimit); !r) return r.refusal();
    std::swap(current, next);
    if (options.environment) options.environment(current, s);
  }
  return current;
}

}  // namespace ink
