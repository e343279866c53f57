#include "renderer/cameras/realistic_camera.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <sstream>

#include "materials/fresnel.h"
#include "materials/textures/image.h"
#include "core/error.h"
#include "core/file_bytes.h"
#include "core/float_file.h"

namespace bendrt {

std::vector<LensInterface> ReadLensFile(const std::string &path) {
    std::vector<double> v = ParseFloatFile(ReadFileBytes(path), path, "lens file");
    if (v.empty()) throw UserError(path + ": the lens file has no interfaces");
    if (v.size() % 4)
        throw UserError(path + ": " + std::to_string(v.size()) +
                        " numbers; a lens file has four per interface (radius, thickness, eta, aperture diameter)");
    std::vector<LensInterface> lens;
    for (size_t i = 0; i < v.size(); i += 4) {
        LensInterface l{float(v[i] / 1000), float(v[i + 1] / 1000), float(v[i + 2]), float(v[i + 3] / 2000)};
        int row = int(i / 4) + 1;
        if (!(l.thickness >= 0) || !(l.apertureRadius > 0) || !(l.eta >= 0))
            throw UserError(path + ": interface " + std::to_string(row) +
                            ": thickness and eta must be >= 0 and the aperture diameter > 0");
        if (l.curvatureRadius != 0 && std::abs(l.curvatureRadius) < l.apertureRadius)
            throw UserError(path + ": interface " + std::to_string(row) + ": its aperture is wider than its sphere");
        lens.push_back(l);
    }
    return lens;
}

float ApertureMask::Lookup(float x, float y) const {
    // Bilinear, black outside [-1, 1]^2; texel centres at (i + 0.5) / n.
    float fx = (x + 1) / 2 * width - 0.5f, fy = (y + 1) / 2 * height - 0.5f;
    int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    float tx = fx - x0, ty = fy - y0;
    auto at = [&](int i, int j) {
        return i < 0 || j < 0 || i >= width || j >= height ? 0.f : values[size_t(j) * width + i];
    };
    return (1 - tx) * (1 - ty) * at(x0, y0) + tx * (1 - ty) * at(x0 + 1, y0) + (1 - tx) * ty * at(x0, y0 + 1) +
           tx * ty * at(x0 + 1, y0 + 1);
}

namespace {
void NormalizeMask(ApertureMask *m, const std::string &what) {
    double sum = 0;
    for (float v : m->values) sum += v;
    if (!(sum > 0)) throw UserError(what + ": the aperture passes no light");
    float scale = float((Pi / 4) / (sum / m->values.size()));
    for (float &v : m->values) v *= scale;
}

// Inside test by crossings (the shapes are simple polygons, the star not convex).
ApertureMask Rasterize(const std::vector<Point2f> &poly, int res) {
    ApertureMask m{res, res, std::vector<float>(size_t(res) * res)};
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) {
            Point2f p(-1 + 2 * (i + 0.5f) / res, -1 + 2 * (j + 0.5f) / res);
            bool inside = false;
            for (size_t k = 0, l = poly.size() - 1; k < poly.size(); l = k++)
                if ((poly[k].y > p.y) != (poly[l].y > p.y) &&
                    p.x < poly[l].x + (p.y - poly[l].y) * (poly[k].x - poly[l].x) / (poly[k].y - poly[l].y))
                    inside = !inside;
            m.values[size_t(j) * res + i] = inside ? 1.f : 0.f;
        }
    return m;
}
}  // namespace

std::optional<ApertureMask> BuiltinAperture(const std::string &name) {
    const int res = 256;
    ApertureMask m{res, res, std::vector<float>(size_t(res) * res, 0.f)};
    if (name == "gaussian") {
        for (int j = 0; j < res; ++j)
            for (int i = 0; i < res; ++i) {
                float x = -1 + 2 * (i + 0.5f) / res, y = -1 + 2 * (j + 0.5f) / res;
                m.values[size_t(j) * res + i] = std::max(0.f, std::exp(-(x * x + y * y)) - std::exp(-1.f));
            }
    } else if (name == "square") {
        for (int j = res / 4; j < 3 * res / 4; ++j)
            for (int i = res / 4; i < 3 * res / 4; ++i) m.values[size_t(j) * res + i] = 1;
    } else if (name == "pentagon" || name == "star") {
        // pbrt-v4 draws these in image space and flips the image vertically, so in lens space
        // the pentagon (circumradius 0.8) has a vertex at -y, and the star alternates the inner
        // pentagon its diagonals cut (radius cos 72° / cos 36°) with points at full radius,
        // one at -x.
        std::vector<Point2f> poly;
        const bool star = name == "star";
        for (int k = 0; k < (star ? 10 : 5); ++k) {
            float a = star ? Pi * k / 5 : -Pi / 2 + 2 * Pi * k / 5;
            float r = star ? (k % 2 ? 1.f : std::cos(Radians(72)) / std::cos(Radians(36))) : 0.8f;
            poly.emplace_back(r * std::cos(a), r * std::sin(a));
        }
        m = Rasterize(poly, res);
    } else {
        return std::nullopt;
    }
    NormalizeMask(&m, "aperture \"" + name + "\"");
    return m;
}

ApertureMask ApertureFromImage(const std::string &path) {
    auto img = ReadImageCached(path, ColorEncoding::Linear);
    ApertureMask m{img->Width(), img->Height(), std::vector<float>(size_t(img->Width()) * img->Height())};
    for (int y = 0; y < img->Height(); ++y)
        for (int x = 0; x < img->Width(); ++x) {
            RGB c = img->GetRGB(x, img->Height() - 1 - y);
            m.values[size_t(y) * m.width + x] = (c.r + c.g + c.b) / 3;
        }
    NormalizeMask(&m, path);
    return m;
}

namespace {
// The ray's hit with a spherical interface centred on the axis at zCenter: the nearer root when
// the ray travels toward the sphere's convex side, else the farther. n faces the incoming ray.
bool IntersectSphericalInterface(float radius, float zCenter, const Ray &r, float *t, Normal3f *n) {
    Vector3f o = r.o - Point3f(0, 0, zCenter);
    float A = Dot(r.d, r.d), B = 2 * Dot(r.d, o), C = Dot(o, o) - radius * radius;
    double disc = double(B) * B - 4.0 * A * C;
    if (disc < 0) return false;
    double root = std::sqrt(disc), q = B < 0 ? -0.5 * (B - root) : -0.5 * (B + root);
    float t0 = float(q / A), t1 = float(C / q);
    if (t0 > t1) std::swap(t0, t1);
    bool closer = (r.d.z > 0) != (radius < 0);
    *t = closer ? t0 : t1;
    if (*t < 0) return false;
    *n = FaceForward(Normalize(o + r.d * *t), -r.d);
    return true;
}
float AirIfZero(float eta) { return eta == 0 ? 1.f : eta; }
}  // namespace

float RealisticCamera::FrontZ() const {
    float z = 0;
    for (const auto &l : lens_) z += l.thickness;
    return z;
}

// One interface crossed in lens space, the interface's vertex at z: the hit (plane for the
// stop, sphere otherwise), its aperture (the stop's mask when there is one, its transmission
// then multiplies *weight), refraction from etaFrom to etaTo. False when the ray is blocked.
bool RealisticCamera::CrossInterface(const LensInterface &l, float z, float etaFrom, float etaTo, Ray *r,
                                     float *weight) const {
    const bool stop = l.curvatureRadius == 0;
    float t;
    Normal3f n;
    if (stop) {
        if (r->d.z == 0) return false;
        t = (z - r->o.z) / r->d.z;
        if (t < 0) return false;
    } else if (!IntersectSphericalInterface(l.curvatureRadius, z + l.curvatureRadius, *r, &t, &n)) {
        return false;
    }
    Point3f p = (*r)(t);
    if (stop && aperture_ && weight) {
        *weight *= aperture_->Lookup(p.x / l.apertureRadius, p.y / l.apertureRadius);
        if (*weight <= 0) return false;
    } else if (p.x * p.x + p.y * p.y > l.apertureRadius * l.apertureRadius) {
        return false;
    }
    r->o = p;
    if (stop) return true;
    Vector3f w;
    if (!Refract(Normalize(-r->d), n, etaTo / etaFrom, nullptr, &w)) return false;
    r->d = w;
    return true;
}

namespace {
// Lens space is camera space with z negated: the film at 0 and the lens toward -z.
Ray FlipZ(const Ray &r) { return Ray(Point3f(r.o.x, r.o.y, -r.o.z), Vector3f(r.d.x, r.d.y, -r.d.z)); }
}  // namespace

float RealisticCamera::TraceFromFilm(const Ray &rCamera, Ray *out) const {
    Ray r = FlipZ(rCamera);
    float z = 0, weight = 1;
    for (int i = int(lens_.size()) - 1; i >= 0; --i) {
        z -= lens_[i].thickness;
        float etaTo = i > 0 ? AirIfZero(lens_[i - 1].eta) : 1.f;
        if (!CrossInterface(lens_[i], z, AirIfZero(lens_[i].eta), etaTo, &r, &weight)) return 0;
    }
    if (out) *out = FlipZ(r);
    return weight;
}

bool RealisticCamera::TraceFromScene(const Ray &rCamera, Ray *out) const {
    // (The aperture mask only weights film rays; from the scene the stop is its circle.)
    Ray r = FlipZ(rCamera);
    float z = -FrontZ();
    for (size_t i = 0; i < lens_.size(); ++i) {
        float etaFrom = i > 0 ? AirIfZero(lens_[i - 1].eta) : 1.f;
        if (!CrossInterface(lens_[i], z, etaFrom, AirIfZero(lens_[i].eta), &r, nullptr)) return false;
        z += lens_[i].thickness;
    }
    if (out) *out = FlipZ(r);
    return true;
}

void RealisticCamera::CardinalPoints(float pz[2], float fz[2]) const {
    // A paraxial ray parallel to the axis, from each side: where it crosses the axis is the
    // focal point, where its extension meets the incoming ray's height the principal plane.
    const float x = 0.001f * diagonal_;
    auto cardinal = [](const Ray &in, const Ray &out, float *p, float *f) {
        float tf = -out.o.x / out.d.x, tp = (in.o.x - out.o.x) / out.d.x;
        *f = -out(tf).z;
        *p = -out(tp).z;
    };
    Ray scene(Point3f(x, 0, FrontZ() + 1), Vector3f(0, 0, -1)), film;
    if (!TraceFromScene(scene, &film) || film.d.x == 0)
        throw UserError("realistic camera: no paraxial ray passes the lens system (is the aperture stop tiny?)");
    cardinal(scene, film, &pz[0], &fz[0]);
    film = Ray(Point3f(x, 0, FilmDistance() - 1), Vector3f(0, 0, 1));
    if (TraceFromFilm(film, &scene) == 0 || scene.d.x == 0)
        throw UserError("realistic camera: no paraxial ray passes the lens system (is the aperture stop tiny?)");
    cardinal(film, scene, &pz[1], &fz[1]);
}

RealisticCamera::PupilBounds RealisticCamera::BoundExitPupil(float r0, float r1) const {
    // Rays from points along [r0, r1] on the film's x axis to a grid over 1.5x the rear
    // element's extent; the bound of those that pass, grown by two grid cells.
    const int n = 256;
    const float rear = lens_.back().apertureRadius, span = 3 * rear;
    PupilBounds b;
    for (int k = 0; k < n * n; ++k) {
        int i = k % n, j = k / n;
        Point3f pFilm(Lerp((k + 0.5f) / (n * n), r0, r1), 0, 0);
        Point3f pRear(-1.5f * rear + span * (i + 0.5f) / n, -1.5f * rear + span * (j + 0.5f) / n, FilmDistance());
        if (pRear.x >= b.lo.x && pRear.x <= b.hi.x && pRear.y >= b.lo.y && pRear.y <= b.hi.y) continue;
        if (TraceFromFilm(Ray(pFilm, pRear - pFilm), nullptr) > 0) {
            b.lo = Point2f(std::min(b.lo.x, pRear.x), std::min(b.lo.y, pRear.y));
            b.hi = Point2f(std::max(b.hi.x, pRear.x), std::max(b.hi.y, pRear.y));
        }
    }
    if (b.Empty()) return b;
    float grow = 2 * span / n;
    b.lo = Point2f(b.lo.x - grow, b.lo.y - grow);
    b.hi = Point2f(b.hi.x + grow, b.hi.y + grow);
    return b;
}

RealisticCamera::RealisticCamera(const Transform &worldFromCamera, Point2i res, std::vector<LensInterface> lens,
                                 float filmDiagonalMm, float focusDistance, float apertureDiameterMm,
                                 std::optional<ApertureMask> aperture)
    : Camera(worldFromCamera, res, {-1, 1, -1, 1}, 0, 0), lens_(std::move(lens)), aperture_(std::move(aperture)),
      diagonal_(filmDiagonalMm / 1000) {
    float aspect = float(res.y) / float(res.x);
    float x = std::sqrt(diagonal_ * diagonal_ / (1 + aspect * aspect)), y = aspect * x;
    extentLo_ = Point2f(-x / 2, -y / 2);
    extentHi_ = Point2f(x / 2, y / 2);
    for (auto &l : lens_)
        if (l.curvatureRadius == 0) {
            float r = apertureDiameterMm / 2000;
            if (r > l.apertureRadius)
                Warning("realistic camera: \"aperturediameter\" " + std::to_string(apertureDiameterMm) +
                        " mm exceeds the lens's stop (" + std::to_string(2000 * l.apertureRadius) + " mm); using the stop");
            else
                l.apertureRadius = r;
        }
    // Focus: move the film so that the plane at focusDistance is imaged on it (thick lens).
    float pz[2], fz[2];
    CardinalPoints(pz, fz);
    focalLength_ = fz[0] - pz[0];
    // In double: for a distant focus the root nearly cancels the distance (pbrt-v4's float
    // arithmetic loses the film shift entirely at 1e6 m).
    const double z = -double(focusDistance), f = focalLength_;
    const double c = (pz[1] - z - pz[0]) * (pz[1] - z - 4 * f - pz[0]);
    if (!(c > 0))
        throw UserError("realistic camera: \"focusdistance\" " + std::to_string(focusDistance) +
                        " m is too close for this lens (focal length " + std::to_string(1000 * focalLength_) + " mm)");
    lens_.back().thickness += float((pz[1] - z + pz[0] - std::sqrt(c)) / 2);
    if (!(lens_.back().thickness > 0))
        throw UserError("realistic camera: focusing at " + std::to_string(focusDistance) + " m puts the film inside the lens");

    pupil_.resize(64);
    tbb::parallel_for(0, int(pupil_.size()), [&](int i) {
        float half = diagonal_ / 2;
        pupil_[i] = BoundExitPupil(half * i / pupil_.size(), half * (i + 1) / pupil_.size());
    });
    if (std::all_of(pupil_.begin(), pupil_.end(), [](const PupilBounds &b) { return b.Empty(); }))
        throw UserError("realistic camera: no ray from the film passes the lens system");
}

std::optional<CameraRay> RealisticCamera::GenerateRay(const CameraSample &s) const {
    // The film point (x mirrored: the lens turns the image upside down and right to left).
    Point2f u(s.pFilm.x / resolution_.x, s.pFilm.y / resolution_.y);
    Point3f pFilm(-Lerp(u.x, extentLo_.x, extentHi_.x), Lerp(u.y, extentLo_.y, extentHi_.y), 0);
    // A point in the exit pupil's bound for this film radius, rotated to the film point's azimuth.
    float rFilm = std::sqrt(pFilm.x * pFilm.x + pFilm.y * pFilm.y);
    int index = std::min(int(pupil_.size()) - 1, int(rFilm / (diagonal_ / 2) * pupil_.size()));
    const PupilBounds &b = pupil_[index];
    if (b.Empty()) return std::nullopt;
    Point2f pl(Lerp(s.pLens.x, b.lo.x, b.hi.x), Lerp(s.pLens.y, b.lo.y, b.hi.y));
    float sinT = rFilm > 0 ? pFilm.y / rFilm : 0, cosT = rFilm > 0 ? pFilm.x / rFilm : 1;
    Point3f pPupil(cosT * pl.x - sinT * pl.y, sinT * pl.x + cosT * pl.y, FilmDistance());
    Ray rFilmRay(pFilm, pPupil - pFilm), out;
    float weight = TraceFromFilm(rFilmRay, &out);
    if (weight == 0) return std::nullopt;
    float cosTheta = Normalize(rFilmRay.d).z, pdf = 1 / b.Area();
    weight *= Sqr(Sqr(cosTheta)) / (pdf * Sqr(FilmDistance()));
    return CameraRay{Ray(worldFromCamera_.ApplyPoint(out.o), Normalize(worldFromCamera_.ApplyVector(out.d))), weight};
}

std::string RealisticCamera::ToString() const {
    std::ostringstream s;
    s << "realistic " << lens_.size() << " interfaces, focal length " << 1000 * focalLength_ << " mm, film at "
      << 1000 * FilmDistance() << " mm";
    return s.str();
}

}  // namespace bendrt
