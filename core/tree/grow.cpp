#include "core/tree/grow.hpp"

#include "core/tree/lsystem_reader.hpp"
#include "core/tree/turtle.hpp"

namespace ink {

Result<TreeSkeleton> growSkeleton(const LSystem& system, const DeriveOptions& options) {
  auto s = derive(system, options);
  if (!s) return s.refusal();
  return interpret(s.value(), system.turtle);
}

Result<TreeSkeleton> growSkeleton(std::string_view ruleText, const DeriveOptions& options) {
  auto read = readLSystem(ruleText);
  if (!read.system) return read.system.refusal();
  return growSkeleton(read.system.value(), options);
}

}  // namespace ink
