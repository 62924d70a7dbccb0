#include "core/tree/environment.hpp"

namespace ink {

std::function<void(ModuleString&, int)> turtleEnvironment(const TurtleDefaults& defaults, EnvironmentAnswer answer) {
  return [defaults, answer = std::move(answer)](ModuleString& s, int) {
    // A string the turtle refuses answers the modules it reached; the refusal itself comes
    // from interpreting the final string.
    (void)interpret(s, defaults, [&](std::size_t i, const TurtlePose& pose) {
      answer(char(s.modules[i].symbol - kOpenSymbol), pose, s.paramsOf(i));
    });
  };
}

}  // namespace ink
