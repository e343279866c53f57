#include "tests/test_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/image_file.h"

namespace bendrt::test {

std::string SourceDir() { return BENDRT_SOURCE_DIR; }
std::string Asset(const std::string &name) { return std::string(BENDRT_ASSET_DIR) + "/" + name; }

std::string TempRoot() {
    return (std::filesystem::temp_directory_path() / ("bendrt-test-" + std::to_string(getpid()))).string();
}

namespace {
// Removes this process's temp root when the test program ends, whether its tests passed or
// failed (gtest runs TearDown after failures too); also points the mask cache there, so tests
// never write into the user's ~/.cache.
class TempRootCleanup : public ::testing::Environment {
  public:
    void SetUp() override { setenv("BENDRT_CACHE_DIR", (TempRoot() + "/cache").c_str(), 1); }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(TempRoot(), ec);
    }
};
[[maybe_unused]] ::testing::Environment *const kCleanup = ::testing::AddGlobalTestEnvironment(new TempRootCleanup);
}  // namespace

std::string TempDir(const std::string &name) {
    namespace fs = std::filesystem;
    fs::path p = fs::path(TempRoot()) / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

std::string SmallLitSceneHead() {
    return R"(LookAt 0 0 4  0 0 0  0 1 0
Camera "perspective" "float fov" 50
Sampler "zsobol" "integer pixelsamples" 4
Film "rgb" "integer xresolution" 48 "integer yresolution" 32
WorldBegin
LightSource "distant" "point3 from" [1 2 3] "point3 to" [0 0 0] "rgb L" [3 3 3]
)";
}

std::string TwoSpheresScene(int w, int h) {
    return "LookAt 0 1 -6  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 40\n"
           "Sampler \"zsobol\" \"integer pixelsamples\" 4\n"
           "Film \"rgb\" \"integer xresolution\" " + std::to_string(w) + " \"integer yresolution\" " + std::to_string(h) + "\n"
           "WorldBegin\nLightSource \"infinite\" \"rgb L\" [0.3 0.3 0.35]\n"
           "LightSource \"point\" \"point3 from\" [2 4 -3] \"rgb I\" [20 20 20]\n"
           "AttributeBegin\n  Material \"diffuse\" \"rgb reflectance\" [0.8 0.1 0.1]\n  Translate -1 0 0\n"
           "  Shape \"sphere\" \"float radius\" 0.6\nAttributeEnd\n"
           "AttributeBegin\n  Material \"diffuse\" \"rgb reflectance\" [0.1 0.2 0.8]\n  Translate 1.2 0 0.3\n"
           "  Shape \"sphere\" \"float radius\" 0.4\nAttributeEnd\n";
}

// Through the project's own readers and writers (OpenEXR, libpng), not OpenImageIO: loading OIIO
// costs each test process ~0.45 s of dynamic linking. tests/image_file_test.cpp checks those
// readers and writers against OpenImageIO, the independent reference.
std::vector<float> ReadImagePixels(const std::string &path) {
    try {
        return ReadImageFile(path).pixels;
    } catch (const std::exception &e) {
        ADD_FAILURE() << e.what();
        return {};
    }
}

void WriteImagePixels(const std::string &path, int w, int h, int nc, const std::vector<float> &px) {
    ImageFile image;
    image.width = w;
    image.height = h;
    image.channels = nc;
    image.pixels = px;
    const bool png = path.size() > 4 && path.substr(path.size() - 4) == ".png";
    image.stored = png ? StoredPixels::UInt8 : StoredPixels::Float;
    try {
        WriteImageFile(path, image);
    } catch (const std::exception &e) {
        FAIL() << e.what();
    }
}

void WriteFile(const std::string &path, const std::string &contents) {
    std::ofstream out(path, std::ios::binary);
    out << contents;
}

std::string ReadFile(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in.good()) << path << ": cannot be read";
    return std::string(std::istreambuf_iterator<char>(in), {});
}

RGB RenderedImage::Mean(int x0, int y0, int x1, int y1) const {
    RGB sum(0.f);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) sum += pixels[size_t(y) * width + x];
    return sum / float((x1 - x0) * (y1 - y0));
}

static RenderedImage Render(const SceneDescription &desc, int threads, int spp, bool rgbBasis = false) {
    RenderOptions opt;
    opt.spp = spp;
    opt.quiet = true;
    opt.rgbBasis = rgbBasis;
    RenderScene scene(desc, opt);
    const float crop[4] = {scene.CropWindow()[0], scene.CropWindow()[1], scene.CropWindow()[2], scene.CropWindow()[3]};
    Film film(scene.Resolution(), crop);
    RenderedImage img;
    img.stats = RenderImage(scene, film, threads, true);
    const PixelBounds &b = film.Bounds();
    img.width = b.Width();
    img.height = b.Height();
    for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) img.pixels.push_back(film.GetPixel(x, y));
    return img;
}

RenderedImage RenderSceneText(const std::string &text, int threads, int spp, const std::string &dir, bool rgbBasis) {
    return Render(ParseSceneString(text, "test.pbrt", dir), threads, spp, rgbBasis);
}

RenderedImage RenderSceneFile(const std::string &path, int threads, int spp, bool rgbBasis) {
    return Render(ParseSceneFile(path), threads, spp, rgbBasis);
}

CommandResult RunCommand(const std::string &command) {
    std::string dir = TempDir("cli-run");
    std::string out = dir + "/stdout", err = dir + "/stderr";
    std::string cmd = command + " >'" + out + "' 2>'" + err + "' </dev/null";
    int status = std::system(cmd.c_str());
    CommandResult r;
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) r.exitCode = 128 + WTERMSIG(status);
    else r.exitCode = -1;
    r.out = ReadFile(out);
    r.err = ReadFile(err);
    return r;
}

CommandResult RunBendrt(const std::string &args) { return RunCommand(std::string("'") + BENDRT_BINARY + "' " + args); }

std::vector<std::vector<std::string>> ReadmeTable(const std::string &name) {
    std::ifstream in(std::string(BENDRT_SOURCE_DIR) + "/README.md");
    std::vector<std::vector<std::string>> rows;
    std::string line;
    bool inTable = false;
    while (std::getline(in, line)) {
        if (line.find("<!-- " + name + ":begin") != std::string::npos) inTable = true;
        if (line.find("<!-- " + name + ":end") != std::string::npos) break;
        if (!inTable || line.rfind("| ", 0) != 0) continue;
        std::vector<std::string> cells;
        for (size_t b = 2, e; b < line.size(); b = e + 3) {
            e = line.find(" |", b);
            if (e == std::string::npos) break;
            cells.push_back(line.substr(b, e - b));
        }
        rows.push_back(cells);
    }
    return rows;
}

std::vector<double> CellNumbers(const std::string &cell) {
    std::vector<double> v;
    const char *p = cell.c_str();
    while (*p) {
        const bool number = std::isdigit((unsigned char)*p) || ((*p == '-' || *p == '.') && std::isdigit((unsigned char)p[1]));
        if (!number) {
            ++p;
            continue;
        }
        char *end = nullptr;
        v.push_back(std::strtod(p, &end));
        p = end;
    }
    return v;
}

void CheckReadmeRow(const std::string &table, const std::string &order, const std::string &key,
                    const std::string &measured, double rel, double abs) {
    const std::string row = "| " + key + " | " + measured + " |";
    std::printf("%s\n", row.c_str());
    if (const char *dir = std::getenv("BENDRT_README_TABLE_DIR"))
        std::ofstream(std::string(dir) + "/" + table + "-" + order + ".md") << row << "\n";
    const std::vector<double> want = CellNumbers(measured);
    for (const auto &cells : ReadmeTable(table))
        if (cells.size() == 2 && cells[0] == key) {
            const std::vector<double> got = CellNumbers(cells[1]);
            ASSERT_EQ(got.size(), want.size()) << "README: " << cells[1] << "\n  measured: " << measured;
            for (size_t i = 0; i < got.size(); ++i)
                EXPECT_NEAR(got[i], want[i], rel * std::abs(want[i]) + abs)
                    << "README.md's " << table << " row \"" << key << "\": " << cells[1] << "\n  measured: " << measured
                    << "\n  (run scripts/readme-tables.sh)";
            return;
        }
    ADD_FAILURE() << "README.md's " << table << " table has no row \"" << key << "\": run scripts/readme-tables.sh\n  measured: " << measured;
}

}  // namespace bendrt::test
