#include "core/gas/gas_spec.hpp"

namespace ink {

GasSpec::GasSpec() = default;
GasSpec::GasSpec(const GasSpec&) = default;
GasSpec::GasSpec(GasSpec&&) noexcept = default;
GasSpec& GasSpec::operator=(const GasSpec&) = default;
GasSpec& GasSpec::operator=(GasSpec&&) noexcept = default;
GasSpec::~GasSpec() = default;
bool GasSpec::operator==(const GasSpec&) const = default;

}  // namespace ink
