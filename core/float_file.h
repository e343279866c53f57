// Text files of numbers, as pbrt-v4's ReadFloatFile reads them: whitespace- (or comma-)
// separated decimal numbers, '#' to the end of a line a comment. Spectrum files (λ/value pairs)
// and realistic-camera lens files are of this kind.
#pragma once
#include <string>
#include <vector>

namespace bendrt {

// The numbers of a file that is already in memory; a token that is not a number is a UserError
// "path:line: "token": not a number (<what>)".
std::vector<double> ParseFloatFile(const std::string &text, const std::string &path, const std::string &what);

}  // namespace bendrt
