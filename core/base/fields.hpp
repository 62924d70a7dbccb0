#pragma once
// Named fields of a plain value type, so one generic converter can hand any such value to the
// page (wasm/marshal.hpp) or write it out, instead of a hand-written conversion per getter. A
// type lists its fields itself, or a layer above describes it with a `fieldsOf` overload in the
// type's namespace (found by argument-dependent lookup), leaving the type's own header alone:
//
//   struct PartInfo {
//     std::string id, name;
//     static constexpr auto fields() { return std::tuple{field("id", &PartInfo::id), field("name", &PartInfo::name)}; }
//   };
//   constexpr auto fieldsOf(const View*) { return std::tuple{field("zoom", &View::zoom), ...}; }
#include <string_view>
#include <tuple>

namespace ink {

template <class C, class M>
struct Field {
  std::string_view name;
  M C::*member;
};

template <class C, class M>
constexpr Field<C, M> field(std::string_view name, M C::*member) {
  return {name, member};
}

template <class T>
concept ListsFields = requires { T::fields(); };
template <class T>
concept DescribedAbove = requires(const T* p) { fieldsOf(p); };
/// Whether T's fields are known.
template <class T>
concept Described = ListsFields<T> || DescribedAbove<T>;

template <Described T>
constexpr auto fieldsOfType() {
  if constexpr (ListsFields<T>) return T::fields();
  else return fieldsOf(static_cast<const T*>(nullptr));
}

/// Calls f(name, value) for each field of `value`, in the listed order.
template <Described T, class F>
void forEachField(const T& value, F&& f) {
  std::apply([&](const auto&... fs) { (f(fs.name, value.*(fs.member)), ...); }, fieldsOfType<T>());
}
template <Described T, class F>
void forEachField(T& value, F&& f) {
  std::apply([&](const auto&... fs) { (f(fs.name, value.*(fs.member)), ...); }, fieldsOfType<T>());
}

}  // namespace ink
