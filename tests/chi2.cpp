#include "tests/chi2.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/rng.h"

namespace bendrt::test {

// Series and continued-fraction evaluations of the incomplete gamma function
// (Numerical Recipes 6.2): no dependency of ours offers it.
static double GammaPSeries(double a, double x) {
    double ap = a, sum = 1 / a, del = sum;
    for (int n = 0; n < 1000; ++n) {
        ap += 1;
        del *= x / ap;
        sum += del;
        if (std::abs(del) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}
static double GammaQContinuedFraction(double a, double x) {
    double b = x + 1 - a, c = 1 / 1e-300, d = 1 / b, h = d;
    for (int i = 1; i < 1000; ++i) {
        double an = -i * (i - a);
        b += 2;
        d = an * d + b;
        if (std::abs(d) < 1e-300) d = 1e-300;
        c = b + an / c;
        if (std::abs(c) < 1e-300) c = 1e-300;
        d = 1 / d;
        double del = d * c;
        h *= del;
        if (std::abs(del - 1) < 1e-15) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}
double GammaQ(double a, double x) {
    if (x <= 0) return 1;
    if (x < a + 1) return 1 - GammaPSeries(a, x);
    return GammaQContinuedFraction(a, x);
}

Chi2Result Chi2Test(const std::function<std::optional<DirectionSample>(float, Point2f)> &sample,
                    const std::function<float(const Vector3f &)> &pdf, int sampleCount, int numTests, int thetaRes,
                    int phiRes) {
    Chi2Result res;
    std::ostringstream msg;
    const int n = thetaRes * phiRes;
    std::vector<double> observed(n, 0), expected(n, 0);
    RNG rng(12345);
    auto cell = [&](const Vector3f &w) {
        float theta = SafeACos(w.z), phi = std::atan2(w.y, w.x);
        if (phi < 0) phi += 2 * Pi;
        int t = std::min(int(theta / Pi * thetaRes), thetaRes - 1);
        int p = std::min(int(phi / (2 * Pi) * phiRes), phiRes - 1);
        return t * phiRes + p;
    };
    for (int i = 0; i < sampleCount; ++i) {
        float u0 = rng.Uniform();
        Point2f u(rng.Uniform(), rng.Uniform());
        auto s = sample(u0, u);
        if (!s) continue;
        if (!IsFinite(s->w) || std::abs(Length(s->w) - 1) > 1e-3f) {
            res.message = "sample outside the unit sphere";
            return res;
        }
        if (!std::isfinite(s->pdf) || s->pdf < 0) {
            res.message = "sampler returned a non-finite or negative pdf";
            return res;
        }
        observed[cell(s->w)] += 1;
    }
    // Expected counts: the pdf integrated over each cell by 2D Simpson's rule.
    const int sub = 64;
    double integral = 0;
    for (int t = 0; t < thetaRes; ++t)
        for (int p = 0; p < phiRes; ++p) {
            double t0 = Pi * t / thetaRes, t1 = Pi * (t + 1) / thetaRes;
            double p0 = 2 * Pi * p / phiRes, p1 = 2 * Pi * (p + 1) / phiRes;
            double sum = 0;
            for (int i = 0; i <= sub; ++i)
                for (int j = 0; j <= sub; ++j) {
                    double wi = (i == 0 || i == sub) ? 1 : (i % 2 ? 4 : 2);
                    double wj = (j == 0 || j == sub) ? 1 : (j % 2 ? 4 : 2);
                    // Nodes on a cell's theta edge are nudged inside: at theta = 90 degrees the
                    // pdf of the other hemisphere's lobe must not leak into this cell.
                    double theta = std::clamp(t0 + (t1 - t0) * i / sub, t0 + 1e-6, t1 - 1e-6);
                    double phi = p0 + (p1 - p0) * j / sub;
                    Vector3f w = SphericalDirection(float(std::sin(theta)), float(std::cos(theta)), float(phi));
                    float v = pdf(w);
                    if (!std::isfinite(v) || v < 0) {
                        res.message = "pdf evaluation returned a non-finite or negative value";
                        return res;
                    }
                    sum += wi * wj * v * std::sin(theta);
                }
            double cellIntegral = sum * (t1 - t0) / (3 * sub) * (p1 - p0) / (3 * sub);
            expected[t * phiRes + p] = cellIntegral * sampleCount;
            integral += cellIntegral;
        }
    res.pdfIntegral = integral;
    auto dump = [&] {
        std::ostringstream d;
        d << "observed / expected per cell (theta rows):\n";
        for (int t = 0; t < thetaRes; ++t) {
            for (int p = 0; p < phiRes; ++p)
                d << observed[t * phiRes + p] << "/" << std::lround(expected[t * phiRes + p]) << " ";
            d << "\n";
        }
        return d.str();
    };
    if (integral > 1.1) {
        res.message = "pdf integrates to " + std::to_string(integral) + " > 1.1\n" + dump();
        return res;
    }
    for (int i = 0; i < n; ++i)
        if (observed[i] > 0 && expected[i] == 0) {
            res.message = "samples in a cell where the pdf is zero\n" + dump();
            return res;
        }
    // Pool low-expectation cells, smallest first, until the pool reaches 5.
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
    double pooledObs = 0, pooledExp = 0, chsq = 0;
    int pooledCells = 0, dof = 0;
    for (int i : order) {
        if (expected[i] == 0) continue;
        if (expected[i] < 5) {
            pooledObs += observed[i];
            pooledExp += expected[i];
            ++pooledCells;
        } else if (pooledCells > 0 && pooledExp < 5) {
            pooledObs += observed[i];
            pooledExp += expected[i];
            ++pooledCells;
        } else {
            chsq += Sqr(observed[i] - expected[i]) / expected[i];
            ++dof;
        }
    }
    if (pooledCells > 0 && pooledExp > 0) {
        chsq += Sqr(pooledObs - pooledExp) / pooledExp;
        ++dof;
    }
    dof -= 1;
    if (dof <= 0) {
        res.message = "too few cells for a chi-square test\n" + dump();
        return res;
    }
    res.pValue = GammaQ(dof / 2.0, chsq / 2.0);
    double alpha = 1 - std::pow(1 - 0.01, 1.0 / numTests);
    res.passed = res.pValue >= alpha;
    if (!res.passed) {
        msg << "rejected the null hypothesis: p = " << res.pValue << " < " << alpha << " (chi2 = " << chsq
            << ", dof = " << dof << ")\n" << dump();
        res.message = msg.str();
    }
    return res;
}

Chi2WeightResult Chi2WeightTest(const std::function<std::optional<WeightedSample>(float, Point2f)> &sample,
                                const std::function<double(const Vector3f &)> &fCos, int sampleCount, int pointsPerCell,
                                int numTests, int thetaRes, int phiRes) {
    Chi2WeightResult res;
    const int n = thetaRes * phiRes;
    std::vector<double> sum(n, 0), sum2(n, 0), hits(n, 0), quad(n, 0), quadVar(n, 0);
    RNG rng(54321);
    for (int i = 0; i < sampleCount; ++i) {
        float u0 = rng.Uniform();
        Point2f u(rng.Uniform(), rng.Uniform());
        auto s = sample(u0, u);
        if (!s) continue;
        if (!IsFinite(s->w) || std::abs(Length(s->w) - 1) > 1e-3f || !std::isfinite(s->weight) || s->weight < 0) {
            res.message = "sample outside the unit sphere or with a non-finite or negative weight";
            return res;
        }
        float theta = SafeACos(s->w.z), phi = std::atan2(s->w.y, s->w.x);
        if (phi < 0) phi += 2 * Pi;
        int c = std::min(int(theta / Pi * thetaRes), thetaRes - 1) * phiRes +
                std::min(int(phi / (2 * Pi) * phiRes), phiRes - 1);
        sum[c] += s->weight;
        sum2[c] += Sqr(s->weight);
        hits[c] += 1;
    }
    // Jittered quadrature, uniform in (cos theta, phi) within each cell.
    for (int t = 0; t < thetaRes; ++t)
        for (int p = 0; p < phiRes; ++p) {
            double z0 = std::cos(Pi * t / thetaRes), z1 = std::cos(Pi * (t + 1) / thetaRes);
            double p0 = 2 * Pi * p / phiRes, p1 = 2 * Pi * (p + 1) / phiRes;
            double area = (z0 - z1) * (p1 - p0), s1 = 0, s2 = 0;
            for (int k = 0; k < pointsPerCell; ++k) {
                double z = z1 + (z0 - z1) * rng.Uniform(), phi = p0 + (p1 - p0) * rng.Uniform();
                z = std::clamp(z, std::min(z0, z1) + 1e-7, std::max(z0, z1) - 1e-7);
                Vector3f w = SphericalDirection(float(std::sqrt(std::max(0.0, 1 - z * z))), float(z), float(phi));
                double v = fCos(w) * area;
                if (!std::isfinite(v) || v < 0) {
                    res.message = "f evaluation returned a non-finite or negative value";
                    return res;
                }
                s1 += v;
                s2 += v * v;
            }
            int c = t * phiRes + p;
            quad[c] = s1 / pointsPerCell;
            quadVar[c] = std::max(0.0, s2 / pointsPerCell - Sqr(quad[c])) / (pointsPerCell - 1);
        }
    std::ostringstream dump;
    dump << "sampled / integrated per cell (theta rows, x1000):\n";
    double chsq = 0, pooledDiff = 0, pooledVar = 0;
    int dof = 0, pooled = 0;
    for (int c = 0; c < n; ++c) {
        double m = sum[c] / sampleCount;
        double varM = std::max(0.0, sum2[c] / sampleCount - Sqr(m)) / sampleCount;
        res.sampledAlbedo += m;
        res.integratedAlbedo += quad[c];
        dump << std::lround(1000 * m) << "/" << std::lround(1000 * quad[c]) << ((c + 1) % phiRes ? " " : "\n");
        if (m == 0 && quad[c] == 0) continue;
        if (hits[c] < 100) {
            pooledDiff += m - quad[c];
            pooledVar += varM + quadVar[c];
            ++pooled;
            continue;
        }
        chsq += Sqr(m - quad[c]) / (varM + quadVar[c]);
        ++dof;
    }
    if (pooled > 0) {
        if (pooledVar == 0) {
            res.message = "f is nonzero where no sample landed, or the reverse\n" + dump.str();
            return res;
        }
        chsq += Sqr(pooledDiff) / pooledVar;
        ++dof;
    }
    if (dof < 2) {
        res.message = "too few cells for a chi-square test\n" + dump.str();
        return res;
    }
    res.pValue = GammaQ(dof / 2.0, chsq / 2.0);
    double alpha = 1 - std::pow(1 - 0.01, 1.0 / numTests);
    res.passed = res.pValue >= alpha;
    if (!res.passed) {
        std::ostringstream msg;
        msg << "sampled weights disagree with f: p = " << res.pValue << " < " << alpha << " (chi2 = " << chsq
            << ", dof = " << dof << ")\n" << dump.str();
        res.message = msg.str();
    }
    return res;
}

}  // namespace bendrt::test
