#pragma once
// Reading the modules of rule text: symbols, a successor's modules with their parameter
// expressions, a rule's left side with its parameters' names (core/tree/lsystem_reader.hpp).
#include <string>
#include <vector>

#include "core/tree/expression_reader.hpp"
#include "core/tree/lsystem.hpp"
#include "core/tree/rule_text_cursor.hpp"

namespace ink {

/// A module binds at most this many parameters (the classic systems use two or three).
inline constexpr std::size_t kModuleParamLimit = 16;

inline constexpr const char* kLeftBrackets =
    "[ and ] may only be in a right context (a left context skips branches by itself)";

/// One symbol ("F", "+", "?E"); refuses digits and the characters the syntax uses.
bool readSymbol(RuleTextCursor& c, Symbol& s);
/// A name (letters, digits, _); `what` names it in the refusal.
bool readName(RuleTextCursor& c, std::string& name, const char* what);
/// Modules with arguments (a successor or the axiom), up to ':' or the end of the line; the
/// turtle's symbols are checked for their number of parameters.
bool readSuccessor(RuleTextCursor& c, const ExprNames& names, std::vector<SuccessorModule>& out);
/// Modules of a rule's left side, each with its parameters' names (appended to `params`), up to
/// '<', '>', ':' or '->'. `bracketAt`, when given, takes where the first [ or ] was (brackets
/// are then let through for the caller to judge); else they are refused unless `brackets`.
bool readPattern(RuleTextCursor& c, std::vector<PatternModule>& out, std::vector<std::string>& params, bool brackets,
                 std::size_t* bracketAt = nullptr);
/// Nothing but spaces left on the line.
bool expectLineEnd(RuleTextCursor& c);

}  // namespace ink
