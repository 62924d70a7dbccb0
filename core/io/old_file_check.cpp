#include "core/io/old_file_check.hpp"

#include <set>
#include <vector>

#include "core/io/json_cursor.hpp"
#include "core/io/project_reader.hpp"

namespace ink::io {

namespace {
class OldFileCheck {
 public:
  OldFileCheck(std::string_view text, int maxDepth) : in_(text, maxDepth) {}

  std::string run() {
    if (!value()) return where() + ": " + (problem_.empty() ? in_.textError() : problem_);
    if (!in_.atEnd())
      return "top level: malformed JSON at byte " + std::to_string(in_.offset()) + ": text after the project object";
    return {};
  }

 private:
  struct Step {
    std::string key;  // empty for an array index
    std::size_t index;
  };

  // On failure the path is left as it stands: it names where the problem is.
  bool value() {
    switch (in_.peek()) {
      case JsonKind::Object: return object();
      case JsonKind::Array:
        return in_.elements([&](std::size_t i) {
          path_.push_back({{}, i});
          if (!value()) return false;
          path_.pop_back();
          return true;
        });
      case JsonKind::Number: {
        JsonNumber n;
        double v;
        if (!in_.readNumber(n)) return false;
        return toDouble(n, v) || refuse(shown(n.text) + " is not a finite number");
      }
      case JsonKind::String: return in_.readString(nullptr);
      default: return in_.skipValue();
    }
  }

  bool object() {
    std::vector<std::string> small;
    std::set<std::string> large;  // past a few keys, lookups stop being linear
    return in_.members([&](const std::string& key) {
      path_.push_back({key, 0});
      bool repeated = false;
      if (small.size() < 16) {
        for (const std::string& k : small) repeated |= k == key;
        small.push_back(key);
      } else {
        if (large.empty()) large.insert(small.begin(), small.end());
        repeated = !large.insert(key).second;
      }
      if (repeated) return refuse("appears twice in the same object");
      if (!value()) return false;
      path_.pop_back();
      return true;
    });
  }

  bool refuse(std::string what) {
    problem_ = std::move(what);
    return false;
  }

  std::string where() const {
    if (path_.empty()) return "top level";
    std::string out;
    for (const Step& s : path_) {
      if (s.key.empty()) {
        out += "[" + std::to_string(s.index) + "]";
      } else {
        if (!out.empty()) out += '.';
        out += s.key;
      }
    }
    return out;
  }

  JsonCursor in_;
  std::vector<Step> path_;
  std::string problem_;
};
}  // namespace

std::string checkOldFileText(std::string_view text, int maxDepth) {
  return OldFileCheck(text, maxDepth).run();
}

}  // namespace ink::io
