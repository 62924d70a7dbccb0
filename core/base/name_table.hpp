#pragma once
// The names of an enum as the file, the page and messages spell them, in one table per enum, so
// a refusal always lists exactly the names that are accepted:
//
//   inline constexpr NameTable<Tool, 3> kToolNames{"the tool", {{{Tool::Pen, "pen"}, ...}}};
//   kToolNames.parse("brush")  // refused: "the tool is 'pen', 'eraser' or 'select', not 'brush'"
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "core/base/result.hpp"

namespace ink {

template <class E>
struct Named {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
struct NameTable {
  std::string_view what;  // "the tool", as the refusal's subject
  std::array<Named<E>, N> entries;

  /// The name of `value` ("" for a value the table lacks).
  constexpr std::string_view name(E value) const {
    for (const Named<E>& e : entries)
      if (e.value == value) return e.name;
    return {};
  }

  Result<E> parse(std::string_view name) const {
    for (const Named<E>& e : entries)
      if (e.name == name) return e.value;
    return refuse(std::string(what) + " is " + choices() + ", not '" + std::string(name) + "'");
  }

  /// "'a', 'b' or 'c'".
  std::string choices() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) out += i + 1 == N ? " or " : ", ";
      out += "'" + std::string(entries[i].name) + "'";
    }
    return out;
  }
};

}  // namespace ink
