#include "bad_file_cases.hpp"

#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink::test {

namespace {
const char* kMarkerText = "12345.678";  // kMarker as the writer prints it
}  // namespace

std::string badFileText(nlohmann::json valid, const BadFile& c) {
  c.change(valid);
  valid.erase("format");
  valid.erase("version");
  std::string text = test::currentHeader() + valid.dump().substr(1);
  if (c.marker) {
    std::size_t at = text.find(kMarkerText);
    if (at != std::string::npos) text.replace(at, std::string(kMarkerText).size(), c.marker);
  }
  return text;
}

void expectEachRefused(const nlohmann::json& valid, const std::vector<BadFile>& cases) {
  for (const BadFile& c : cases) {
    SCOPED_TRACE(c.what);
    std::string text = badFileText(valid, c);
    if (c.marker) ASSERT_NE(text.find(c.marker), std::string::npos) << "the marker was not placed";
    LoadResult r = loadProject(text);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error().substr(0, c.errorStart.size()), c.errorStart) << "full error: " << r.error();
  }
}

}  // namespace ink::test
