#pragma once
// Deriving an L-system: the axiom rewritten `depth` times, every module in parallel by the
// first rule that applies (docs/trees.md, "How a rule is chosen"). Seeded: the same system,
// seed and open values always give the same string. Bounded: a string that would pass the
// module limit stops the derivation with a message instead of growing without end.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/module_string.hpp"

namespace ink {

/// Default module limit: ten times the largest tree the studio draws at its frame budget.
inline constexpr std::size_t kDefaultModuleLimit = 250'000;
/// The highest limit a caller may ask for (about 100 MB of string).
inline constexpr std::size_t kModuleLimitCeiling = 5'000'000;

struct OpenValueSetting {
  std::string name;
  double value = 0;
  bool operator==(const OpenValueSetting&) const = default;
};

struct DeriveOptions {
  std::uint64_t seed = 0;
  std::optional<int> depth;  // instead of the rules' own depth
  std::size_t moduleLimit = kDefaultModuleLimit;
  std::vector<OpenValueSetting> open;  // values for the system's open values (others keep their defaults)
  /// An open L-system's environment (Mech & Prusinkiewicz 96): called with the string before
  /// the first step (step 0) and after each step (1..depth), it may set the parameters of the
  /// communication modules ?X (core/tree/environment.hpp asks the turtle where each one is).
  std::function<void(ModuleString&, int step)> environment;
};

/// The derived string, or why the derivation stopped (the module limit, an unknown open value).
Result<ModuleString> derive(const LSystem& system, const DeriveOptions& options = {});

/// The open values as a derivation reads them: each default, replaced by the caller's setting.
Result<std::vector<double>> openValues(const LSystem& system, const std::vector<OpenValueSetting>& settings);

}  // namespace ink
