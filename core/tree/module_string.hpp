#pragma once
// A string of modules, what an L-system rewrites: each module a symbol with its parameters
// ("F(10,2)", "+(25)", "A"). Kept flat (modules, and every parameter in one array) because a
// tree's string runs to 100,000 modules and is rewritten whole at every derivation step.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ink {

/// A module's symbol: a printable ASCII character ("F", "+", "["), or for an open L-system's
/// communication module "?X" kOpenSymbol + 'X' (its parameters are set by the environment).
using Symbol = std::uint16_t;
inline constexpr Symbol kOpenSymbol = 256;
inline constexpr Symbol kSymbolCount = 512;

/// "?E" -> true.
inline bool isOpenSymbol(Symbol s) { return s >= kOpenSymbol; }
/// The symbol as written: "F", "?E".
std::string symbolText(Symbol s);

struct Module {
  Symbol symbol = 0;
  std::uint16_t paramCount = 0;
  std::uint32_t firstParam = 0;  // index into ModuleString::params
  bool operator==(const Module&) const = default;
};

struct ModuleString {
  std::vector<Module> modules;
  std::vector<double> params;

  std::size_t size() const { return modules.size(); }
  std::span<const double> paramsOf(std::size_t i) const {
    return {params.data() + modules[i].firstParam, modules[i].paramCount};
  }
  std::span<double> paramsOf(std::size_t i) { return {params.data() + modules[i].firstParam, modules[i].paramCount}; }
  void append(Symbol symbol, std::span<const double> values);
  void clear() {
    modules.clear();
    params.clear();
  }
  /// The string as the rules write it: "F(10,2)[+(25)A]" (numbers in shortest round-trip form).
  std::string text() const;
  bool operator==(const ModuleString&) const = default;
};

}  // namespace ink
