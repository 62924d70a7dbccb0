#pragma once
// A phenomenon's spec as text, for the studio's Gas panel: the very "gas" object the project
// file holds (docs/file-format.md, "Gaseous phenomena"), so the panel edits by the file's
// field names and every value is checked by the file reader's rules, with its path.
#include <string>
#include <string_view>

#include "core/base/result.hpp"
#include "core/gas/gas_spec.hpp"

namespace ink::io {

/// `text` as one gas object (every field optional) over `base`; part and component ids are not
/// checked here (the commands check them against the project).
Result<GasSpec> readGasSettings(std::string_view text, const GasSpec& base);
/// The gas object as the file writes it (numbers on the file's grids).
std::string gasSettingsText(const GasSpec& spec);

}  // namespace ink::io
