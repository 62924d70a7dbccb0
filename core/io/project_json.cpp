#include "core/io/project_json.hpp"

namespace ink {
// Placeholder until core/io lands; replaced by the real reader/writer.
std::string saveProject(const Document&) { return "{}"; }
LoadResult loadProject(std::string_view) { return {false, "not implemented", {}}; }
}  // namespace ink
