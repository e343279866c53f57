#include "renderer/render/reference.h"

#include "materials/material_registry.h"
#include "materials/textures/texture_registry.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/integrators/integrator.h"
#include "renderer/media/medium_registry.h"
#include "renderer/render/light_factory.h"
#include "renderer/render/shape_factory.h"

namespace bendrt {

namespace {
struct Topic {
    const char *name;
    std::string (*markdown)();
};
const Topic kTopics[] = {
    {"materials", [] { return MaterialRegistry().Reference(); }},
    {"textures", [] { return TextureRegistry().Reference(); }},
    {"shapes", [] { return ShapeRegistry().Reference(); }},
    {"lights", [] { return LightRegistry().Reference() + "\n" + AreaLightRegistry().Reference(); }},
    {"edits", [] { return std::string(kEditCommonDoc) + "\n" + EditOperatorRegistry().Reference(); }},
    {"masks", [] { return MaskTypeRegistry().Reference(); }},
    {"media", [] { return MediumRegistry().Reference() + "\nNamed measured media for `preset`: " + MeasuredMediumNames() + ".\n"; }},
    {"integrators", [] { return IntegratorRegistry().Reference(); }},
};
}  // namespace

std::optional<std::string> ReferenceMarkdown(const std::string &topic) {
    for (const auto &t : kTopics)
        if (topic == t.name) return t.markdown();
    return std::nullopt;
}

std::string ReferenceTopicList(const std::string &sep) {
    std::string s;
    for (const auto &t : kTopics) s += (s.empty() ? "" : sep) + std::string(t.name);
    return s;
}

std::string FullReferenceMarkdown() {
    std::string s;
    for (const auto &t : kTopics) s += (s.empty() ? "" : "\n") + t.markdown();
    return s;
}

}  // namespace bendrt
