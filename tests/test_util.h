// Shared helpers for bendrt's tests: scenes from strings, captured diagnostics, rendering
// to memory, and running the bendrt executable end to end.
#pragma once
#include <string>
#include <vector>

#include "core/error.h"
#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"
#include "renderer/scene/tokenizer.h"

namespace bendrt::test {

// Captures every Warning/Error line while alive.
class CaptureDiagnostics {
  public:
    CaptureDiagnostics() {
        SetDiagnosticSink([this](const std::string &l) { lines.push_back(l); });
    }
    ~CaptureDiagnostics() { SetDiagnosticSink(nullptr); }
    std::vector<std::string> lines;
};

// The messages of the UserError thrown by f, or {} if it does not throw.
template <typename F> std::vector<std::string> ErrorsOf(F &&f) {
    try {
        f();
    } catch (const UserError &e) {
        return e.Messages();
    }
    return {};
}

// A small scene for the frame-sequence tests: two diffuse spheres off the y axis, a sky and a
// point light, 4 spp, at w x h pixels.
std::string TwoSpheresScene(int w, int h);
// The head of the small live-scene scenes: a 48x32 film at 4 spp looking down -z from (0, 0, 4),
// WorldBegin and a distant light.
std::string SmallLitSceneHead();

// A fresh empty directory under this test process's temp root (TempRoot()), which is removed
// when the test program ends, passed or failed.
std::string TempDir(const std::string &name);
std::string TempRoot();
void WriteFile(const std::string &path, const std::string &contents);
std::string ReadFile(const std::string &path);  // the bytes (empty, with a test failure, if unreadable)
// Every channel of an image file as float, interleaved (empty, with a test failure, if unreadable).
std::vector<float> ReadImagePixels(const std::string &path);
// A w x h image of nc float channels (8-bit for .png names), interleaved.
void WriteImagePixels(const std::string &path, int w, int h, int nc, const std::vector<float> &px);

struct RenderedImage {
    int width = 0, height = 0;
    std::vector<RGB> pixels;
    RenderStats stats;
    RGB Mean(int x0, int y0, int x1, int y1) const;
};

// Parses and renders a scene (text or file) on `threads` threads.
// rgbBasis: transport in the RGB basis (RenderOptions::rgbBasis), exact where spectra are not.
RenderedImage RenderSceneText(const std::string &text, int threads = 2, int spp = 0, const std::string &dir = ".",
                              bool rgbBasis = false);
RenderedImage RenderSceneFile(const std::string &path, int threads = 2, int spp = 0, bool rgbBasis = false);

struct CommandResult {
    int exitCode;      // the process's exit status, or 128 + signal
    std::string out, err;
};
// Runs a shell command line, its output captured.
CommandResult RunCommand(const std::string &command);
// Runs the bendrt binary with the given shell-quoted argument string.
CommandResult RunBendrt(const std::string &args);

std::string SourceDir();
// A generated scene asset of this build (<build>/scenes/assets/NAME).
std::string Asset(const std::string &name);

// README tables of measured figures, which scripts/readme-tables.sh writes from the tests' own
// rows: the rows between <!-- NAME:begin and <!-- NAME:end, each as its cells.
std::vector<std::vector<std::string>> ReadmeTable(const std::string &name);
// The numbers in a cell, in order ("0.22–0.28 (ε = 2.5)" -> 0.22, 0.28, 2.5; '–' separates, a
// '-' before a digit is a sign).
std::vector<double> CellNumbers(const std::string &cell);
// A two-column measured row "| key | measured |" of README table `table`: written to
// $BENDRT_README_TABLE_DIR/<table>-<order>.md when that is set, and checked: the README's row
// with that key must hold measured's numbers, each within rel x |value| + abs.
void CheckReadmeRow(const std::string &table, const std::string &order, const std::string &key,
                    const std::string &measured, double rel, double abs);

}  // namespace bendrt::test
