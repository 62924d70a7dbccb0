#pragma once
// Reading one line of rule text: the position, its column as the animator counts it (one per
// character, UTF-8 aware), and the first error met, so every refusal says where.
#include <optional>
#include <string>
#include <string_view>

namespace ink {

struct RuleTextError {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in characters
  std::string message;
};

class RuleTextCursor {
 public:
  RuleTextCursor(std::string_view line, int lineNumber) : text_(line), line_(lineNumber) {}

  std::size_t pos() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  bool atEnd() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }
  void advance(std::size_t n = 1) { pos_ += n; }
  std::string_view rest() const { return text_.substr(pos_ < text_.size() ? pos_ : text_.size()); }
  std::string_view slice(std::size_t from, std::size_t to) const { return text_.substr(from, to - from); }

  void skipSpace() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t' || peek() == '\r')) ++pos_;
  }
  /// Skips spaces; then true (and consumed) if `token` comes next.
  bool take(std::string_view token) {
    skipSpace();
    if (rest().substr(0, token.size()) != token) return false;
    pos_ += token.size();
    return true;
  }
  /// "->" or the arrow ABOP prints, "→", at the position (spaces skipped first).
  bool atArrow() {
    skipSpace();
    return rest().starts_with("->") || rest().starts_with("\xE2\x86\x92");
  }
  void takeArrow() { pos_ += rest().starts_with("->") ? 2 : 3; }

  /// The column of byte offset `at` (1-based, counting characters, not UTF-8 bytes).
  int columnOf(std::size_t at) const {
    int column = 1;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i)
      if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
    return column;
  }

  /// Records the first error (at the current position, or `at`) and returns false.
  bool fail(std::string message) { return failAt(pos_, std::move(message)); }
  bool failAt(std::size_t at, std::string message) {
    if (!error_) error_ = RuleTextError{line_, columnOf(at), std::move(message)};
    return false;
  }
  const std::optional<RuleTextError>& error() const { return error_; }
  int line() const { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_;
  std::optional<RuleTextError> error_;
};

inline bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
inline bool isNameChar(char c) { return isNameStart(c) || (c >= '0' && c <= '9'); }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace ink
