#pragma once
// Shared helpers of the tree suites: rule text read (failing the test on a mistake) and derived.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "core/tree/derivation.hpp"
#include "core/tree/lsystem_reader.hpp"

namespace ink::tree_test {

inline LSystem rules(std::string_view text) {
  auto r = readLSystem(text);
  EXPECT_TRUE(r.system.ok()) << r.system.error();
  return r.system.valueOr(LSystem{});
}

/// The derived string's text, or "refused: <message>".
inline std::string derived(std::string_view text, DeriveOptions options = {}) {
  auto s = derive(rules(text), options);
  if (!s) return "refused: " + s.error();
  return s.value().text();
}

}  // namespace ink::tree_test
