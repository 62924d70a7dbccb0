#include "core/tree/tree_spec.hpp"

namespace ink {

TreeSpec::TreeSpec() = default;
TreeSpec::TreeSpec(const TreeSpec&) = default;
TreeSpec::TreeSpec(TreeSpec&&) noexcept = default;
TreeSpec& TreeSpec::operator=(const TreeSpec&) = default;
TreeSpec& TreeSpec::operator=(TreeSpec&&) noexcept = default;
TreeSpec::~TreeSpec() = default;
bool TreeSpec::operator==(const TreeSpec&) const = default;

}  // namespace ink
