#include "core/tree/turtle.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>

namespace ink {

namespace {

constexpr double kRadian = std::numbers::pi / 180;
const glm::dvec3 kUp{0, -1, 0};  // the scene's up (its +y is down)

struct State {
  TurtlePose pose;
  int branch = -1;          // the last branch drawn on this path
  bool startsAxis = false;  // a "[" since then: the next F starts a lateral axis
};

// Cosine and sine of the last few angles turned by: a tree turns by the same handful of
// angles (its branching and divergence angles) tens of thousands of times.
class TurnCache {
 public:
  void of(double degrees, double& c, double& s) {
    for (int k = 0; k < kSize; ++k)
      if (degrees_[k] == degrees) {
        c = c_[k];
        s = s_[k];
        return;
      }
    c = std::cos(degrees * kRadian);
    s = std::sin(degrees * kRadian);
    degrees_[next_] = degrees;
    c_[next_] = c;
    s_[next_] = s;
    next_ = (next_ + 1) % kSize;
  }

 private:
  static constexpr int kSize = 8;
  double degrees_[kSize] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};  // NaN equals nothing
  double c_[kSize] = {}, s_[kSize] = {};
  int next_ = 0;
};

// Rotation of the frame about one of its own axes (0 H, 1 L, 2 U), right-handed, degrees.
void turn(glm::dmat3& frame, int axis, double degrees, TurnCache& cache) {
  double c, s;
  cache.of(degrees, c, s);
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;  // axis x takes a towards b
  const glm::dvec3 va = frame[a], vb = frame[b];
  frame[a] = c * va + s * vb;
  frame[b] = c * vb - s * va;
}

// Keeps the frame orthonormal against rounding over thousands of turns.
void orthonormalise(glm::dmat3& f) {
  f[0] = glm::normalize(f[0]);
  f[1] = glm::normalize(f[1] - glm::dot(f[1], f[0]) * f[0]);
  f[2] = glm::cross(f[0], f[1]);
}

void bend(glm::dmat3& frame, const Tropism& t) {
  if (t.strength == 0) return;
  const glm::dvec3 axis = glm::cross(frame[0], glm::dvec3(t.direction[0], t.direction[1], t.direction[2]));
  const double sine = glm::length(axis);
  if (sine < 1e-12) return;
  // Rodrigues' rotation of each axis about k by the bending angle.
  const glm::dvec3 k = axis / sine;
  const double angle = t.strength * sine, c = std::cos(angle), s = std::sin(angle);
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 v = frame[i];
    frame[i] = v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1 - c));
  }
}

void level(glm::dmat3& frame) {
  const glm::dvec3 left = glm::cross(kUp, frame[0]);
  const double n = glm::length(left);
  if (n < 1e-12) return;  // heading straight up or down: no horizontal left to choose
  frame[1] = left / n;
  frame[2] = glm::cross(frame[0], frame[1]);
}

Refusal badValue(std::size_t i, const ModuleString& s, const char* what) {
  return refuse("module " + std::to_string(i + 1) + " (" + symbolText(s.modules[i].symbol) + "): " + what +
                " is not a finite number");
}

}  // namespace

glm::dmat3 turtleStartFrame() { return glm::dmat3(glm::dvec3(0, -1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, -1)); }

Result<TreeSkeleton> interpret(const ModuleString& s, const TurtleDefaults& d, const OpenModuleVisit& visit) {
  if (!std::isfinite(d.step) || !std::isfinite(d.angle) || !std::isfinite(d.width) || !std::isfinite(d.taper))
    return refuse("the turtle's step, angle, width and taper must be finite numbers");
  TreeSkeleton tree;
  std::size_t segments = 0;  // one pass to count the Fs: the branches are allocated once
  for (const Module& m : s.modules) segments += m.symbol == 'F';
  tree.branches.reserve(segments);
  std::vector<State> stack;
  State st;
  TurnCache turns;
  st.pose.frame = turtleStartFrame();
  st.pose.width = d.width;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Symbol sym = s.modules[i].symbol;
    const auto p = s.paramsOf(i);
    switch (sym) {
      case 'F':
      case 'f': {
        const double length = p.empty() ? d.step : p[0];
        if (!std::isfinite(length)) return badValue(i, s, "its length");
        if (sym == 'F' && p.size() > 1) {
          if (!std::isfinite(p[1])) return badValue(i, s, "its width");
          if (p[1] < 0) return refuse("module " + std::to_string(i + 1) + " (F): a width is 0 or more");
          st.pose.width = p[1];
        }
        const glm::dvec3 from = st.pose.position;
        st.pose.position += length * st.pose.frame[0];
        if (sym == 'f' || length <= 0) break;  // moves, draws no branch
        Branch b;
        b.parent = st.branch;
        b.base = from;
        b.tip = st.pose.position;
        b.world = st.pose.frame;
        b.length = length;
        b.width = st.pose.width;
        b.module = std::uint32_t(i);
        if (b.parent >= 0) {
          const Branch& parent = tree.branches[std::size_t(b.parent)];
          b.relative = glm::transpose(parent.world) * b.world;
          b.baseInParent = glm::transpose(parent.world) * (b.base - parent.tip);
          b.order = parent.order + (st.startsAxis ? 1 : 0);
        } else {
          b.relative = b.world;
          b.baseInParent = b.base;
        }
        st.branch = int(tree.branches.size());
        st.startsAxis = false;
        tree.branches.push_back(b);
        bend(st.pose.frame, d.tropism);
        orthonormalise(st.pose.frame);
        break;
      }
      case '+': case '-': case '&': case '^': case '\\': case '/': {
        const double a = p.empty() ? d.angle : p[0];
        if (!std::isfinite(a)) return badValue(i, s, "its angle");
        const int axis = (sym == '+' || sym == '-') ? 2 : (sym == '&' || sym == '^') ? 1 : 0;
        const bool positive = sym == '+' || sym == '&' || sym == '\\';
        turn(st.pose.frame, axis, positive ? a : -a, turns);
        break;
      }
      case '|': turn(st.pose.frame, 2, 180, turns); break;
      case '$': level(st.pose.frame); break;
      case '!': {
        const double w = p.empty() ? st.pose.width * d.taper : p[0];
        if (!std::isfinite(w)) return badValue(i, s, "its width");
        if (w < 0) return refuse("module " + std::to_string(i + 1) + " (!): a width is 0 or more");
        st.pose.width = w;
        break;
      }
      case '[':
        stack.push_back(st);
        st.startsAxis = true;
        break;
      case ']':
        if (stack.empty()) return refuse("module " + std::to_string(i + 1) + ": ] closes a branch that was never opened");
        st = stack.back();
        stack.pop_back();
        break;
      default:
        if (isOpenSymbol(sym) && visit) visit(i, st.pose);
        break;
    }
  }
  fillAges(tree);
  return tree;
}

void fillAges(TreeSkeleton& tree) {
  for (Branch& b : tree.branches) b.age = 1;
  for (std::size_t i = tree.branches.size(); i-- > 0;) {
    const int parent = tree.branches[i].parent;
    if (parent >= 0 && tree.branches[std::size_t(parent)].age < tree.branches[i].age + 1)
      tree.branches[std::size_t(parent)].age = tree.branches[i].age + 1;
  }
}

}  // namespace ink
