#include "records.h"

namespace augur::console {

std::optional<Channel> ChannelNamed(std::string_view field) {
  for (std::size_t k = 0; k < kChannelCount; ++k)
    if (kChannelNames[k] == field) return static_cast<Channel>(k);
  return std::nullopt;
}

}  // namespace augur::console
