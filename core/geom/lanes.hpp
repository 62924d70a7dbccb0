#pragma once
// Two doubles or four floats side by side, for the few hot loops where the wasm compiler's own
// vectorisation falls short (docs/performance.md, "Wasm against native"). Wasm SIMD where the
// build has it (-msimd128), plain members elsewhere, where the native compiler vectorises them
// as it does any pair of doubles. Either way each lane gets the scalar code's operations in the
// scalar code's order (no fused multiply-add, min and max as comparisons), so results are
// bit-for-bit the same on both sides.
#include <cstddef>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#define INK_WASM_LANES 1
#else
#define INK_WASM_LANES 0
#endif

namespace ink::lanes {

#if INK_WASM_LANES

struct F64x2 {
  v128_t v;
  static F64x2 load(const double* p) { return {wasm_v128_load(p)}; }
  static F64x2 splat(double x) { return {wasm_f64x2_splat(x)}; }
  static F64x2 of(double x, double y) { return {wasm_f64x2_make(x, y)}; }
  void store(double* p) const { wasm_v128_store(p, v); }
  F64x2 first() const { return {wasm_i64x2_shuffle(v, v, 0, 0)}; }   // lane 0 in both
  F64x2 second() const { return {wasm_i64x2_shuffle(v, v, 1, 1)}; }  // lane 1 in both
  friend F64x2 operator+(F64x2 a, F64x2 b) { return {wasm_f64x2_add(a.v, b.v)}; }
  friend F64x2 operator*(F64x2 a, F64x2 b) { return {wasm_f64x2_mul(a.v, b.v)}; }
};

struct F32x4 {
  v128_t v;
  static F32x4 load(const float* p) { return {wasm_v128_load(p)}; }
  static F32x4 splat(float x) { return {wasm_f32x4_splat(x)}; }
  void store(float* p) const { wasm_v128_store(p, v); }
  friend F32x4 operator+(F32x4 a, F32x4 b) { return {wasm_f32x4_add(a.v, b.v)}; }
  friend F32x4 operator*(F32x4 a, F32x4 b) { return {wasm_f32x4_mul(a.v, b.v)}; }
  /// Per lane std::max(a, b): a < b ? b : a (one instruction, unlike wasm's NaN-aware max).
  friend F32x4 max(F32x4 a, F32x4 b) { return {wasm_f32x4_pmax(a.v, b.v)}; }
  /// Per lane std::min(a, b): b < a ? b : a.
  friend F32x4 min(F32x4 a, F32x4 b) { return {wasm_f32x4_pmin(a.v, b.v)}; }
};

#else

struct F64x2 {
  double x, y;
  static F64x2 load(const double* p) { return {p[0], p[1]}; }
  static F64x2 splat(double v) { return {v, v}; }
  static F64x2 of(double a, double b) { return {a, b}; }
  void store(double* p) const { p[0] = x, p[1] = y; }
  F64x2 first() const { return {x, x}; }
  F64x2 second() const { return {y, y}; }
  friend F64x2 operator+(F64x2 a, F64x2 b) { return {a.x + b.x, a.y + b.y}; }
  friend F64x2 operator*(F64x2 a, F64x2 b) { return {a.x * b.x, a.y * b.y}; }
};

struct F32x4 {
  float l[4];
  static F32x4 load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
  static F32x4 splat(float v) { return {{v, v, v, v}}; }
  void store(float* p) const {
    for (int i = 0; i < 4; ++i) p[i] = l[i];
  }
  template <class Op>
  static F32x4 each(F32x4 a, F32x4 b, Op op) {
    return {{op(a.l[0], b.l[0]), op(a.l[1], b.l[1]), op(a.l[2], b.l[2]), op(a.l[3], b.l[3])}};
  }
  friend F32x4 operator+(F32x4 a, F32x4 b) { return each(a, b, [](float p, float q) { return p + q; }); }
  friend F32x4 operator*(F32x4 a, F32x4 b) { return each(a, b, [](float p, float q) { return p * q; }); }
  friend F32x4 max(F32x4 a, F32x4 b) { return each(a, b, [](float p, float q) { return p < q ? q : p; }); }
  friend F32x4 min(F32x4 a, F32x4 b) { return each(a, b, [](float p, float q) { return q < p ? q : p; }); }
};

#endif

}  // namespace ink::lanes
