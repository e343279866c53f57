// Type checks of a glTF 2.0 document against the core schema (the JSON types of every
// property bendrt reads and of their containers), before tinygltf interprets it: tinygltf
// silently ignores many ill-typed properties, and a malformed file must be an error.
#pragma once
#include <string>

namespace bendrt {

// Throws UserError "file: invalid glTF: /json/pointer: expected X, got Y" for the first
// violation; for .glb files the JSON chunk is checked (and the container header).
void ValidateGltfSchema(const std::string &path);

}  // namespace bendrt
