#include "core/approx/approx_spec.hpp"

namespace ink {

ApproxSpec::ApproxSpec() = default;
ApproxSpec::ApproxSpec(const ApproxSpec&) = default;
ApproxSpec::ApproxSpec(ApproxSpec&&) noexcept = default;
ApproxSpec& ApproxSpec::operator=(const ApproxSpec&) = default;
ApproxSpec& ApproxSpec::operator=(ApproxSpec&&) noexcept = default;
ApproxSpec::~ApproxSpec() = default;
bool ApproxSpec::operator==(const ApproxSpec&) const = default;

const ApproxPose* ApproxSpec::poseOf(const std::string& extremeId) const {
  for (const ApproxPose& p : poses)
    if (p.extremeId == extremeId) return &p;
  return nullptr;
}

}  // namespace ink
