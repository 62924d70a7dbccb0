#pragma once
// The symbols the turtle interprets (docs/trees.md, "Turtle") and how many parameters each
// takes; every other symbol is free for the rules and means nothing to the turtle.
#include "core/tree/module_string.hpp"

namespace ink {

/// The most parameters `s` takes when the turtle reads it; -1 for a symbol it does not read.
inline int turtleParamLimit(Symbol s) {
  switch (s) {
    case 'F': return 2;  // length, width
    case 'f': return 1;  // length
    case '+': case '-': case '&': case '^': case '\\': case '/': return 1;  // angle
    case '!': return 1;  // width
    case '|': case '$': case '[': case ']': return 0;
    default: return -1;
  }
}

/// How a turtle symbol's parameters read, for messages.
inline const char* turtleUsage(Symbol s) {
  switch (s) {
    case 'F': return "F, F(length) or F(length, width)";
    case 'f': return "f or f(length)";
    case '!': return "! or !(width)";
    case '|': return "| (turn around) takes no parameters";
    case '$': return "$ (level the left axis) takes no parameters";
    case '[': case ']': return "[ and ] take no parameters";
    default: return "a turn takes one angle in degrees, or none for the rules' angle";
  }
}

}  // namespace ink
