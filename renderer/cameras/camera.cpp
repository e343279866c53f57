#include "renderer/cameras/camera.h"

#include <limits>
#include <sstream>

#include "renderer/cameras/realistic_camera.h"
#include "core/file_path.h"
#include "core/sampling.h"

namespace bendrt {

static float RayDifferentialScale(int samplesPerPixel) {
    return std::max(0.125f, 1 / std::sqrt(float(std::max(samplesPerPixel, 1))));
}

Camera::Camera(const Transform &worldFromCamera, Point2i resolution, std::array<float, 4> screenWindow,
               float lensRadius, float focalDistance)
    : worldFromCamera_(worldFromCamera), resolution_(resolution), screen_(screenWindow), lensRadius_(lensRadius),
      focalDistance_(focalDistance), cameraFromWorld_(Inverse(worldFromCamera)) {}

void Camera::FindMinimumDifferentials() {
    const float inf = std::numeric_limits<float>::infinity();
    Vector3f pos[2] = {Vector3f(inf, inf, inf), Vector3f(inf, inf, inf)}, dir[2] = {pos[0], pos[1]};
    const int n = 512;
    for (int i = 0; i < n; ++i) {
        const Point2f pFilm(float(i) / (n - 1) * float(resolution_.x), float(i) / (n - 1) * float(resolution_.y));
        auto ray = GenerateRay(CameraSample{pFilm, Point2f(0.5f, 0.5f)});
        if (!ray) continue;
        const Vector3f o = Vector3f(cameraFromWorld_.ApplyPoint(ray->ray.o));
        const Vector3f d = Normalize(cameraFromWorld_.ApplyVector(ray->ray.d));
        // The neighbour rays themselves: differentials at 1 spp are not scaled.
        const auto diff = GenerateDifferentials(CameraSample{pFilm, Point2f(0.5f, 0.5f)}, ray->ray, 1);
        if (!diff) continue;
        const Frame f = Frame::FromZ(d);
        const Point3f origin[2] = {diff->ox, diff->oy};
        const Vector3f direction[2] = {diff->dx, diff->dy};
        for (int axis = 0; axis < 2; ++axis) {
            const Vector3f dox = Vector3f(cameraFromWorld_.ApplyPoint(origin[axis])) - o;
            if (Length(dox) < Length(pos[axis])) pos[axis] = dox;
            const Vector3f dd = Normalize(f.ToLocal(Normalize(cameraFromWorld_.ApplyVector(direction[axis])))) -
                                Vector3f(0, 0, 1);
            if (Length(dd) < Length(dir[axis])) dir[axis] = dd;
        }
    }
    auto finite = [](const Vector3f &v) { return IsFinite(v) ? v : Vector3f(0, 0, 0); };
    minPosDifferentialX_ = finite(pos[0]);
    minPosDifferentialY_ = finite(pos[1]);
    minDirDifferentialX_ = finite(dir[0]);
    minDirDifferentialY_ = finite(dir[1]);
}

std::optional<RayDifferentials> Camera::GenerateDifferentials(const CameraSample &s, const Ray &main,
                                                              int samplesPerPixel) const {
    auto rx = GenerateRay(CameraSample{s.pFilm + Vector2f(1, 0), s.pLens});
    auto ry = GenerateRay(CameraSample{s.pFilm + Vector2f(0, 1), s.pLens});
    if (!rx || !ry) return std::nullopt;
    const float k = RayDifferentialScale(samplesPerPixel);
    return RayDifferentials{main.o + (rx->ray.o - main.o) * k, main.o + (ry->ray.o - main.o) * k,
                            main.d + (rx->ray.d - main.d) * k, main.d + (ry->ray.d - main.d) * k};
}

void Camera::Approximate_dp_dxy(const Point3f &p, const Normal3f &n, int samplesPerPixel, Vector3f *dpdx,
                                Vector3f *dpdy) const {
    // In a camera frame turned so that p lies on its z axis, the two offset rays leave from the
    // smallest position offsets along z plus the smallest direction offsets, and meet the plane
    // of p and n.
    const Vector3f pCamera(cameraFromWorld_.ApplyPoint(p));
    const float dist = Length(pCamera);
    *dpdx = *dpdy = Vector3f(0, 0, 0);
    if (!(dist > 0)) return;
    const Frame downZ = Frame::FromZ(pCamera / dist);
    const Vector3f pDownZ = downZ.ToLocal(pCamera);
    const Vector3f nDownZ = downZ.ToLocal(Normalize(cameraFromWorld_.ApplyVector(Vector3f(n))));
    const float d = nDownZ.z * pDownZ.z;
    const float sppScale = RayDifferentialScale(samplesPerPixel);
    auto offset = [&](const Vector3f &o, const Vector3f &dir) {
        const Vector3f rd = Vector3f(0, 0, 1) + dir;
        const float denom = Dot(nDownZ, rd);
        if (denom == 0) return Vector3f(0, 0, 0);
        const float t = -(Dot(nDownZ, o) - d) / denom;
        const Vector3f delta = downZ.FromLocal(o + rd * t - pDownZ) * sppScale;
        return IsFinite(delta) ? worldFromCamera_.ApplyVector(delta) : Vector3f(0, 0, 0);
    };
    *dpdx = offset(minPosDifferentialX_, minDirDifferentialX_);
    *dpdy = offset(minPosDifferentialY_, minDirDifferentialY_);
}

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

std::optional<RayDifferentials> PerspectiveCamera::GenerateDifferentials(const CameraSample &s, const Ray &main,
                                                                         int samplesPerPixel) const {
    if (lensRadius_ > 0) return Camera::GenerateDifferentials(s, main, samplesPerPixel);
    const Point2f sp = RasterToScreen(s.pFilm);
    const Vector3f d(sp.x * tanHalfFov_, sp.y * tanHalfFov_, 1);
    // One pixel in raster x (y) moves the screen point by this much (y runs down the raster).
    const float sx = (screen_[1] - screen_[0]) / float(resolution_.x) * tanHalfFov_,
                sy = -(screen_[3] - screen_[2]) / float(resolution_.y) * tanHalfFov_;
    const float k = RayDifferentialScale(samplesPerPixel);
    const Vector3f dx = Normalize(worldFromCamera_.ApplyVector(Normalize(d + Vector3f(sx, 0, 0)))),
                   dy = Normalize(worldFromCamera_.ApplyVector(Normalize(d + Vector3f(0, sy, 0))));
    return RayDifferentials{main.o, main.o, main.d + (dx - main.d) * k, main.d + (dy - main.d) * k};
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
    // The shutter interval (ray times, the film's exposure) is the render scene's.
    params.GetOneFloat("shutteropen", 0);
    params.GetOneFloat("shutterclose", 1);
    if (cameraFromWorld.IsSingular())
        throw UserError(loc, "the camera's transformation (the CTM at \"Camera\") is singular");
    Transform worldFromCamera = Inverse(cameraFromWorld);
    if (type == "realistic") {
        auto cam = CreateRealisticCamera(params, loc, worldFromCamera, res, filmDiagonalMm, searchDirectory);
        params.ReportUnused();
        cam->FindMinimumDifferentials();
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
    cam->FindMinimumDifferentials();
    return cam;
}

}  // namespace bendrt
