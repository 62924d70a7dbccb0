#pragma once
// The one limit on a name (project, model, part, channel, group, brush tip): the file holds at
// most this many bytes of UTF-8, so the editor refuses a longer one rather than have the save
// cut it.
#include <cstddef>
#include <string>

namespace ink {

inline constexpr std::size_t kMaxNameBytes = 4096;

/// The refusal for a name longer than the limit, `what` naming its kind ("a group").
inline std::string nameTooLongMessage(const char* what) {
  return std::string(what) + " name is at most " + std::to_string(kMaxNameBytes) + " bytes";
}

}  // namespace ink
