#pragma once
// An open L-system's environment (Mech & Prusinkiewicz 96): after every derivation step the
// turtle reads the string, and at each communication module ?X the caller answers from where
// the turtle is there (its position, heading, width) by setting the module's parameters, which
// the next step's rules read (for example "?E(r) < A -> ..." grows only where r allows).
#include <functional>
#include <span>

#include "core/tree/lsystem.hpp"
#include "core/tree/module_string.hpp"
#include "core/tree/turtle.hpp"

namespace ink {

/// Sets the parameters of one communication module: its letter ('E' for ?E), the turtle's
/// pose there and its parameters (as the rules wrote them, to be overwritten).
using EnvironmentAnswer = std::function<void(char letter, const TurtlePose& pose, std::span<double> params)>;

/// A DeriveOptions::environment that interprets the string with `defaults` and lets `answer`
/// set each ?X module's parameters.
std::function<void(ModuleString&, int)> turtleEnvironment(const TurtleDefaults& defaults, EnvironmentAnswer answer);

}  // namespace ink
