#include "core/model/channel_names.hpp"

#include <utility>

namespace ink {

namespace {
constexpr std::pair<ChannelKind, std::string_view> kKinds[] = {
    {ChannelKind::Yaw, "yaw"}, {ChannelKind::Pitch, "pitch"}, {ChannelKind::Custom, "custom"}};
constexpr std::pair<BlendMode, std::string_view> kBlends[] = {
    {BlendMode::Linear, "linear"}, {BlendMode::Smooth, "smooth"}};

template <class E, std::size_t N>
std::string_view nameIn(const std::pair<E, std::string_view> (&table)[N], E e) {
  for (const auto& [value, name] : table)
    if (value == e) return name;
  return table[0].second;
}

template <class E, std::size_t N>
std::optional<E> valueIn(const std::pair<E, std::string_view> (&table)[N], std::string_view n) {
  for (const auto& [value, name] : table)
    if (name == n) return value;
  return std::nullopt;
}
}  // namespace

std::string_view toName(ChannelKind k) { return nameIn(kKinds, k); }
std::optional<ChannelKind> channelKindFromName(std::string_view n) { return valueIn(kKinds, n); }
std::string_view toName(BlendMode b) { return nameIn(kBlends, b); }
std::optional<BlendMode> blendModeFromName(std::string_view n) { return valueIn(kBlends, n); }

}  // namespace ink
