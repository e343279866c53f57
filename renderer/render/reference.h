// The plugin references `bendrt help TOPIC` prints and scripts/update-docs.sh writes into the
// README, each generated from its registry's documentation blocks.
#pragma once
#include <optional>
#include <string>

namespace bendrt {

// The markdown of one topic (materials, textures, shapes, lights, edits, masks), or nullopt.
std::optional<std::string> ReferenceMarkdown(const std::string &topic);
// The topics, joined by `sep`.
std::string ReferenceTopicList(const std::string &sep);
// Every topic, in README order: what the README's generated section holds.
std::string FullReferenceMarkdown();

}  // namespace bendrt
