// What a sequence of rendered frames becomes besides its EXRs: a contact sheet (thumbnails in a
// grid) and an H.264 MP4 through OpenCV's VideoWriter (Debian's FFmpeg backend). Both read the
// frames' sRGB PNG previews and write through a temporary file and a rename.
#pragma once
#include <string>
#include <vector>

namespace bendrt {

// Thumbnails at most `thumbWidth` pixels wide, ceil(sqrt(n)) columns, frame numbers unlabelled.
void WriteContactSheet(const std::vector<std::string> &pngs, const std::string &out, int thumbWidth = 192);

// H.264 at `fps`; odd frame sizes are padded by one pixel (4:2:0 needs even sizes).
void WriteVideo(const std::vector<std::string> &pngs, const std::string &out, double fps = 12);

// The number of frames a video decodes to (OpenCV VideoCapture), -1 if it cannot be opened.
int CountVideoFrames(const std::string &path);

}  // namespace bendrt
