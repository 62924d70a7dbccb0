#include "core/tree/expression.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ink {

namespace {

constexpr double kDegree = std::numbers::pi / 180;

double call(ExprFunction f, const double* a, TreeRandom* random) {
  switch (f) {
    case ExprFunction::Sin: return std::sin(a[0] * kDegree);
    case ExprFunction::Cos: return std::cos(a[0] * kDegree);
    case ExprFunction::Tan: return std::tan(a[0] * kDegree);
    case ExprFunction::Asin: return std::asin(a[0]) / kDegree;
    case ExprFunction::Acos: return std::acos(a[0]) / kDegree;
    case ExprFunction::Atan: return std::atan(a[0]) / kDegree;
    case ExprFunction::Atan2: return std::atan2(a[0], a[1]) / kDegree;
    case ExprFunction::Sqrt: return std::sqrt(a[0]);
    case ExprFunction::Abs: return std::abs(a[0]);
    case ExprFunction::Floor: return std::floor(a[0]);
    case ExprFunction::Ceil: return std::ceil(a[0]);
    case ExprFunction::Exp: return std::exp(a[0]);
    case ExprFunction::Log: return std::log(a[0]);
    case ExprFunction::Min: return std::min(a[0], a[1]);
    case ExprFunction::Max: return std::max(a[0], a[1]);
    case ExprFunction::Random: return random ? random->uniform(a[0], a[1]) : a[0];
  }
  return 0;
}

}  // namespace

int functionArity(ExprFunction f) {
  switch (f) {
    case ExprFunction::Atan2:
    case ExprFunction::Min:
    case ExprFunction::Max:
    case ExprFunction::Random: return 2;
    default: return 1;
  }
}

const char* functionName(ExprFunction f) {
  static const char* const names[] = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt",
                                      "abs", "floor", "ceil", "exp", "log", "min", "max", "random"};
  return names[int(f)];
}

bool Expression::isConstant() const {
  return std::none_of(steps.begin(), steps.end(), [](const ExprStep& s) {
    return s.op == ExprOp::Param || s.op == ExprOp::Open ||
           (s.op == ExprOp::Call && ExprFunction(s.index) == ExprFunction::Random);
  });
}

double evaluate(const Expression& e, const ExprInputs& in) {
  double stack[kExprStackLimit];
  int top = 0;  // number of values on the stack
  for (const ExprStep& s : e.steps) {
    switch (s.op) {
      case ExprOp::Number: stack[top++] = s.value; continue;
      case ExprOp::Param: stack[top++] = s.index < in.params.size() ? in.params[s.index] : 0; continue;
      case ExprOp::Open: stack[top++] = s.index < in.open.size() ? in.open[s.index] : 0; continue;
      case ExprOp::Negate: stack[top - 1] = -stack[top - 1]; continue;
      case ExprOp::Not: stack[top - 1] = stack[top - 1] == 0 ? 1 : 0; continue;
      case ExprOp::Call: {
        const int n = functionArity(ExprFunction(s.index));
        top -= n;
        stack[top] = call(ExprFunction(s.index), stack + top, in.random);
        ++top;
        continue;
      }
      default: break;
    }
    const double b = stack[--top], a = stack[top - 1];
    double& r = stack[top - 1];
    switch (s.op) {
      case ExprOp::Add: r = a + b; break;
      case ExprOp::Sub: r = a - b; break;
      case ExprOp::Mul: r = a * b; break;
      case ExprOp::Div: r = a / b; break;
      case ExprOp::Mod: r = std::fmod(a, b); break;
      case ExprOp::Pow: r = std::pow(a, b); break;
      case ExprOp::Less: r = a < b; break;
      case ExprOp::LessEq: r = a <= b; break;
      case ExprOp::Greater: r = a > b; break;
      case ExprOp::GreaterEq: r = a >= b; break;
      case ExprOp::Equal: r = a == b; break;
      case ExprOp::NotEqual: r = a != b; break;
      case ExprOp::And: r = (a != 0 && b != 0); break;
      case ExprOp::Or: r = (a != 0 || b != 0); break;
      default: break;
    }
  }
  return top > 0 ? stack[top - 1] : 0;
}

}  // namespace ink
