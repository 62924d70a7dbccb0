#pragma once
// Broken files made from a valid fixture: each case changes one thing in its JSON and names the
// error the reader must give (its start: the path of what is wrong and the problem). Values
// JSON cannot hold (NaN, infinity) are written into the text where the change left kMarker.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ink::test {

/// A number no fixture holds: the text replacement turns it into something JSON lacks.
inline constexpr double kMarker = 12345.678;

struct BadFile {
  const char* what;
  std::function<void(nlohmann::json&)> change;
  std::string errorStart;
  const char* marker = nullptr;  // replaces kMarker's text in the file, if set
};

/// The file text of `valid` changed by `c`: format and version first, as the writer puts them
/// (a field before them is only skimmed, and its problems named by the field alone).
std::string badFileText(nlohmann::json valid, const BadFile& c);

/// Expects every case refused with its error start and no document handed back.
void expectEachRefused(const nlohmann::json& valid, const std::vector<BadFile>& cases);

}  // namespace ink::test
