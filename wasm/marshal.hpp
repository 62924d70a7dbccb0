#pragma once
// The one converter between core values and JavaScript values, generic over the types: numbers,
// text, enums (by their toName), points, optionals, lists, typed arrays (copied once), any type
// whose fields are listed (core/base/fields.hpp), and Results ({ok: true, value} or {ok: false,
// error}). Bindings never build a JS object by hand.
//
// A value without typed arrays crosses as JSON text parsed once on the JS side: a JS object
// built field by field through embind costs about 3 us a field in Emscripten 3.1.6 (the
// snapshot's document part of a 200-curve model took 4 ms), the text and one JSON.parse a
// fraction of that. Values holding typed arrays (paths, dabs, PNG bytes) are built as objects.
#include <emscripten/val.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <glm/vec3.hpp>

#include "core/base/fields.hpp"
#include "core/base/result.hpp"
#include "core/geom/vec2.hpp"
#include "core/io/text_out.hpp"

namespace ink::js {

using emscripten::val;

template <class T>
val toJs(const T& v);

namespace detail {

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsResult : std::false_type {};
template <class T>
struct IsResult<Result<T>> : std::true_type {};
template <class T>
struct IsSpan : std::false_type {};
template <class T, std::size_t N>
struct IsSpan<std::span<T, N>> : std::true_type {};

template <class T>
const char* typedArrayOf() {
  if constexpr (std::is_same_v<T, double>) return "Float64Array";
  else if constexpr (std::is_same_v<T, float>) return "Float32Array";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "Uint8Array";
  else static_assert(sizeof(T) == 0, "no typed array for this element type");
}

/// Whether a value of T holds a typed array somewhere (a span), so it cannot cross as JSON.
template <class T>
constexpr bool holdsSpan();

template <class T>
constexpr bool holdsSpan() {
  if constexpr (IsSpan<T>::value) return true;
  else if constexpr (IsVector<T>::value || IsOptional<T>::value) return holdsSpan<typename T::value_type>();
  else if constexpr (IsArray<T>::value) return holdsSpan<typename T::value_type>();
  else if constexpr (IsResult<T>::value) return holdsSpan<std::remove_cvref_t<decltype(std::declval<T>().value())>>();
  else if constexpr (Described<T> && !std::is_enum_v<T>) {
    bool any = false;
    std::apply([&](const auto&... fs) {
      ((any = any || holdsSpan<std::remove_cvref_t<decltype(std::declval<const T&>().*(fs.member))>>()), ...);
    }, fieldsOfType<T>());
    return any;
  } else return false;
}

/// `v` as JSON text: numbers exact (NaN and infinities, which JSON lacks, as null).
template <class T>
void writeJson(io::TextOut& out, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    out.raw(v ? "true" : "false");
  } else if constexpr (std::is_enum_v<T>) {
    out.string(toName(v));
  } else if constexpr (std::is_integral_v<T>) {
    // Integers beyond 2^53 are not exact in JS; no count here comes near.
    if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(std::int64_t)) out.integer(std::int64_t(std::min<T>(v, T(INT64_MAX))));
    else out.integer(std::int64_t(v));
  } else if constexpr (std::is_floating_point_v<T>) {
    const double d = double(v);
    if (!std::isfinite(d)) out.raw("null");
    else if (d == std::floor(d) && std::fabs(d) < 9007199254740992.0) out.integer(std::int64_t(d));
    else out.exact(d);
  } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::string_view>) {
    out.string(v);
  } else if constexpr (std::is_same_v<T, Done>) {
    out.raw("null");
  } else if constexpr (std::is_same_v<T, Vec2>) {
    writeJson(out, std::array<double, 2>{v.x, v.y});
  } else if constexpr (std::is_same_v<T, glm::dvec3>) {
    writeJson(out, std::array<double, 3>{v.x, v.y, v.z});
  } else if constexpr (IsVector<T>::value || IsArray<T>::value) {
    out.raw("[");
    bool first = true;
    for (const auto& x : v) {
      if (!first) out.raw(",");
      first = false;
      writeJson(out, x);
    }
    out.raw("]");
  } else if constexpr (IsOptional<T>::value) {
    if (v) writeJson(out, *v);
    else out.raw("null");
  } else if constexpr (IsResult<T>::value) {
    if (!v.ok()) {
      out.raw("{\"ok\":false,\"error\":");
      out.string(v.error());
      out.raw("}");
    } else if constexpr (std::is_same_v<std::decay_t<decltype(v.value())>, Done>) {
      out.raw("{\"ok\":true}");
    } else {
      out.raw("{\"ok\":true,\"value\":");
      writeJson(out, v.value());
      out.raw("}");
    }
  } else if constexpr (Described<T>) {
    out.raw("{");
    bool first = true;
    forEachField(v, [&](std::string_view name, const auto& x) {
      if (!first) out.raw(",");
      first = false;
      out.string(name);
      out.raw(":");
      writeJson(out, x);
    });
    out.raw("}");
  } else {
    static_assert(sizeof(T) == 0, "writeJson: no conversion for this type");
  }
}

template <class List>
val listOf(const List& items) {
  val a = val::array();
  int i = 0;
  for (const auto& x : items) a.set(i++, toJs(x));
  return a;
}

}  // namespace detail

template <class T>
val toJs(const T& v) {
  using namespace detail;
  if constexpr ((Described<T> || IsVector<T>::value || IsArray<T>::value || IsOptional<T>::value ||
                 IsResult<T>::value) && !holdsSpan<T>()) {
    io::TextOut out;
    writeJson(out, v);
    static const val json = val::global("JSON");
    return json.call<val>("parse", out.take());
  } else if constexpr (std::is_same_v<T, bool>) {
    return val(v);
  } else if constexpr (std::is_enum_v<T>) {
    return val(std::string(toName(v)));
  } else if constexpr (std::is_arithmetic_v<T>) {
    // As in JSON values: what is not a number is null.
    return std::isfinite(double(v)) ? val(double(v)) : val::null();
  } else if constexpr (std::is_same_v<T, std::string>) {
    return val(v);
  } else if constexpr (std::is_same_v<T, std::string_view>) {
    return val(std::string(v));
  } else if constexpr (std::is_same_v<T, Done>) {
    return val::undefined();
  } else if constexpr (std::is_same_v<T, Vec2>) {
    return listOf(std::array<double, 2>{v.x, v.y});
  } else if constexpr (std::is_same_v<T, glm::dvec3>) {
    return listOf(std::array<double, 3>{v.x, v.y, v.z});
  } else if constexpr (IsSpan<T>::value) {
    // A fresh typed array holding a copy (a view into wasm memory detaches when it grows).
    using E = std::remove_const_t<typename T::element_type>;
    return val::global(typedArrayOf<E>()).new_(emscripten::typed_memory_view(v.size(), v.data()));
  } else if constexpr (IsVector<T>::value || IsArray<T>::value) {
    return listOf(v);
  } else if constexpr (IsOptional<T>::value) {
    return v ? toJs(*v) : val::null();
  } else if constexpr (IsResult<T>::value) {
    val o = val::object();
    o.set("ok", v.ok());
    if (!v.ok()) o.set("error", v.error());
    else if constexpr (!std::is_same_v<std::decay_t<decltype(v.value())>, Done>) o.set("value", toJs(v.value()));
    return o;
  } else if constexpr (Described<T>) {
    val o = val::object();
    forEachField(v, [&](std::string_view name, const auto& x) { o.set(std::string(name), toJs(x)); });
    return o;
  } else {
    static_assert(sizeof(T) == 0, "toJs: no conversion for this type");
  }
}

/// What a JS value is, for refusals: "a number", "text", "a list", "nothing", ...
inline std::string kindOf(const val& v) {
  if (v.isUndefined()) return "missing";
  if (v.isNull()) return "null";
  if (v.isArray()) return "a list";
  const std::string t = v.typeOf().as<std::string>();
  if (t == "number") return "a number";
  if (t == "string") return "text";
  if (t == "boolean") return "true or false";
  return t == "object" ? "an object" : "a " + t;
}

/// `v` read as T, or why it is not one, naming where in the value: "pose[0].yaw must be a
/// number, not text".
template <class T>
Result<T> fromJs(const val& v, const std::string& path);

template <class T>
Result<T> fromJs(const val& v, const std::string& path) {
  using namespace detail;
  auto wrong = [&](const char* want) { return refuse(path + " must be " + want + ", not " + kindOf(v)); };
  if constexpr (std::is_same_v<T, bool>) {
    if (v.typeOf().as<std::string>() != "boolean") return wrong("true or false");
    return v.as<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.isNumber()) return wrong("a number");
    return T(v.as<double>());
  } else if constexpr (std::is_integral_v<T>) {
    const double d = v.isNumber() ? v.as<double>() : NAN;
    if (!(std::isfinite(d) && d == std::floor(d) && d >= double(std::numeric_limits<T>::min()) &&
          d <= double(std::numeric_limits<T>::max())))
      return wrong("a whole number");
    return T(d);
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.isString()) return wrong("text");
    return v.as<std::string>();
  } else if constexpr (IsVector<T>::value) {
    if (!v.isArray()) return wrong("a list");
    T out;
    const int n = v["length"].as<int>();
    for (int i = 0; i < n; ++i) {
      auto item = fromJs<typename T::value_type>(v[i], path + "[" + std::to_string(i) + "]");
      if (!item) return item.refusal();
      out.push_back(std::move(item).value());
    }
    return out;
  } else if constexpr (Described<T>) {
    if (v.isNull() || v.isUndefined() || v.isArray() || v.typeOf().as<std::string>() != "object")
      return wrong("an object");
    T out{};
    std::string problem;
    forEachField(out, [&](std::string_view name, auto& x) {
      if (!problem.empty()) return;
      auto r = fromJs<std::decay_t<decltype(x)>>(v[std::string(name)], path + "." + std::string(name));
      if (r) x = std::move(r).value();
      else problem = r.error();
    });
    if (!problem.empty()) return refuse(problem);
    return out;
  } else {
    static_assert(sizeof(T) == 0, "fromJs: no conversion for this type");
  }
}

}  // namespace ink::js
