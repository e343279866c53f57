#include "renderer/cameras/camera.h"

#include <sstream>

#include "renderer/cameras/realistic_camera.h"
#include "core/file_path.h"
#include "core/sampling.h"

namespace bendrt {

Camera::Camera(const Transform &worldFromCamera, Point2i resolution, std::array<float, 4> screenWindow,
               float lensRadius, float focalDistance)
    : worldFromCamera_(worldFromCamera), resolution_(resolution), screen_(screenWindow), lensRadius_(lensRadius),
      focalDistance_(focalDistance) {}

Point2f Camera::RasterToScreen(const Point2f &p) const {
    float sx = screen_[0] + (p.x / resolution_.x) * (screen_[1] - screen_[0]);
    float sy = screen_[3] - (p.y / resolution_.y) * (screen_[3] - screen_[2]);
    return {sx, sy};
}

PerspectiveCamera::PerspectiveCamera(const Transform &worldFromCamera, Point2i res, std::array<float, 4> screen,
                                     float fovDeg, float lensRadius, float focalDistance)
    : Camera(worldFromCamera, res, screen, lensRadius, focalDistance), tanHalfFov_(std::tan(Radians(fovDeg) / 2)) {}

std::optional<CameraRay> PerspectiveCamera::GenerateRay(const CameraSample &s) const {
    Point2f sp = RasterToScreen(s.pFilm);
    Vector3f dir = Normalize(Vector3f(sp.x * tanHalfFov_, sp.y * tanHalfFov_, 1));
    Point3f o(0, 0, 0);
    if (lensRadius_ > 0) {
        Point2f lens = SampleUniformDiskConcentric(s.pLens) * lensRadius_;
        float ft = focalDistance_ / dir.z;
        Point3f pFocus = dir * ft;
        o = Point3f(lens.x, lens.y, 0);
        dir = Normalize(pFocus - o);
    }
    return CameraRay{Ray(worldFromCamera_.ApplyPoint(o), Normalize(worldFromCamera_.ApplyVector(dir)))};
}

std::string PerspectiveCamera::ToString() const {
    std::ostringstream s;
    s << "perspective fov=" << Degrees(2 * std::atan(tanHalfFov_)) << " lensradius=" << lensRadius_;
    return s.str();
}

std::optional<CameraRay> OrthographicCamera::GenerateRay(const CameraSample &s) const {
    Point2f sp = RasterToScreen(s.pFilm);
    Point3f o(sp.x, sp.y, 0);
    Vector3f dir(0, 0, 1);
    if (lensRadius_ > 0) {
        Point2f lens = SampleUniformDiskConcentric(s.pLens) * lensRadius_;
        Point3f pFocus = o + dir * focalDistance_;
        o = Point3f(o.x + lens.x, o.y + lens.y, 0);
        dir = Normalize(pFocus - o);
    }
    return CameraRay{Ray(worldFromCamera_.ApplyPoint(o), Normalize(worldFromCamera_.ApplyVector(dir)))};
}

std::string OrthographicCamera::ToString() const { return "orthographic"; }

namespace {
std::unique_ptr<Camera> CreateRealisticCamera(const ParameterDictionary &params, const FileLoc &loc,
                                              const Transform &worldFromCamera, Point2i res, float diagonalMm,
                                              const std::string &dir) {
    std::string lensFile = params.GetOneString("lensfile", "");
    if (lensFile.empty()) throw UserError(loc, "the realistic camera needs a \"lensfile\"");
    float apertureDiameter = params.GetOneFloat("aperturediameter", 1);
    float focusDistance = params.GetOneFloat("focusdistance", 10);
    if (!(apertureDiameter > 0)) throw UserError(params.Find("aperturediameter")->loc, "\"aperturediameter\" must be positive");
    if (!(focusDistance > 0)) throw UserError(params.Find("focusdistance")->loc, "\"focusdistance\" must be positive");
    std::optional<ApertureMask> aperture;
    if (std::string name = params.GetOneString("aperture", ""); !name.empty()) {
        aperture = BuiltinAperture(name);
        if (!aperture) {
            try {
                aperture = ApertureFromImage(ResolveFilePath(dir, name));
            } catch (const UserError &e) {
                throw UserError(params.Find("aperture")->loc, std::string("\"aperture\": ") + e.what() +
                                                                  " (the built-in shapes: gaussian, square, pentagon, star)");
            }
        }
    }
    try {
        return std::make_unique<RealisticCamera>(worldFromCamera, res, ReadLensFile(ResolveFilePath(dir, lensFile)),
                                                 diagonalMm, focusDistance, apertureDiameter, std::move(aperture));
    } catch (const UserError &e) {
        throw e.At(loc);
    }
}
}  // namespace

std::unique_ptr<Camera> CreateCamera(const std::string &type, const ParameterDictionary &params, const FileLoc &loc,
                                     const Transform &cameraFromWorld, Point2i res, float filmDiagonalMm,
                                     const std::string &searchDirectory) {
    if (type != "perspective" && type != "orthographic" && type != "realistic")
        throw UnknownType(loc, "camera type", type, " (perspective, orthographic and realistic are supported).");
    // Read by the film as the exposure time; there is no motion blur.
    params.Ignore("shutteropen", "no motion blur: every ray is traced at one instant (the interval sets the exposure)");
    params.Ignore("shutterclose", "no motion blur: every ray is traced at one instant (the interval sets the exposure)");
    if (cameraFromWorld.IsSingular())
        throw UserError(loc, "the camera's transformation (the CTM at \"Camera\") is singular");
    Transform worldFromCamera = Inverse(cameraFromWorld);
    if (type == "realistic") {
        auto cam = CreateRealisticCamera(params, loc, worldFromCamera, res, filmDiagonalMm, searchDirectory);
        params.ReportUnused();
        return cam;
    }
    float frame = params.GetOneFloat("frameaspectratio", float(res.x) / float(res.y));
    std::array<float, 4> screen;
    if (frame > 1) screen = {-frame, frame, -1, 1};
    else screen = {-1, 1, -1 / frame, 1 / frame};
    auto sw = params.GetFloatArray("screenwindow");
    if (!sw.empty()) {
        if (sw.size() != 4) throw UserError(params.Find("screenwindow")->loc, "\"screenwindow\" needs four values");
        screen = {sw[0], sw[1], sw[2], sw[3]};
    }
    float lensRadius = params.GetOneFloat("lensradius", 0);
    float focalDistance = params.GetOneFloat("focaldistance", 1e6f);
    std::unique_ptr<Camera> cam;
    if (type == "perspective") {
        float fov = params.GetOneFloat("fov", 90);
        if (!(fov > 0 && fov < 180)) throw UserError(params.Find("fov")->loc, "\"fov\": must lie in (0, 180) degrees");
        cam = std::make_unique<PerspectiveCamera>(worldFromCamera, res, screen, fov, lensRadius, focalDistance);
    } else {
        cam = std::make_unique<OrthographicCamera>(worldFromCamera, res, screen, lensRadius, focalDistance);
    }
    params.ReportUnused();
    return cam;
}

}  // namespace bendrt
