#include "renderer/lights/bvh_light_sampler.h"

#include <algorithm>
#include <cmath>

namespace bendrt {

namespace {

// pbrt-v4's cost of a cluster: power x the solid-angle measure of its emission cone x the
// surface area of its box, with the box's aspect ratio penalising splits along a thin axis.
float Cost(const LightBounds &b, const Bounds3f &all, int dim) {
    float thetaO = SafeACos(b.cosTheta_o), thetaE = SafeACos(b.cosTheta_e);
    float thetaW = std::min(thetaO + thetaE, Pi);
    float sinThetaO = SafeSqrt(1 - b.cosTheta_o * b.cosTheta_o);
    float mOmega = 2 * Pi * (1 - b.cosTheta_o) +
                   Pi / 2 * (2 * thetaW * sinThetaO - std::cos(thetaO - 2 * thetaW) - 2 * thetaO * sinThetaO +
                             b.cosTheta_o);
    Vector3f d = all.pMax - all.pMin, e = b.bounds.pMax - b.bounds.pMin;
    float kr = std::max({d.x, d.y, d.z}) / d[dim];
    float area = 2 * (e.x * e.y + e.x * e.z + e.y * e.z);
    return b.phi * mOmega * kr * area;
}

constexpr float kOneMinusEpsilon = 0x1.fffffep-1f;

}  // namespace

BvhLightSampler::BvhLightSampler(std::span<const Light *const> lights) {
    std::vector<Entry> entries;
    for (const Light *light : lights) {
        std::optional<LightBounds> b = light->Bounds();
        if (!b) infinite_.push_back(light);
        else if (b->phi > 0) entries.emplace_back(light, *b);
    }
    if (!entries.empty()) Build(entries, 0, int(entries.size()), -1);
}

LightBounds BvhLightSampler::Build(std::vector<Entry> &e, int start, int end, int parent) {
    if (end - start == 1) {
        nodes_.push_back(Node{e[start].second, int(bounded_.size()), parent, true});
        leafOf_[e[start].first] = int(nodes_.size()) - 1;
        bounded_.push_back(e[start].first);
        return e[start].second;
    }
    Bounds3f bounds, centroids;
    for (int i = start; i < end; ++i) {
        bounds.Extend(e[i].second.bounds);
        centroids.Extend(e[i].second.Centroid());
    }
    constexpr int kBuckets = 12;
    auto bucketOf = [&](const Point3f &c, int dim) {
        float o = (c[dim] - centroids.pMin[dim]) / (centroids.pMax[dim] - centroids.pMin[dim]);
        return std::clamp(int(kBuckets * o), 0, kBuckets - 1);
    };
    float minCost = Infinity;
    int bestBucket = -1, bestDim = -1;
    for (int dim = 0; dim < 3; ++dim) {
        if (centroids.pMax[dim] == centroids.pMin[dim]) continue;
        LightBounds buckets[kBuckets];
        for (int i = start; i < end; ++i) {
            LightBounds &b = buckets[bucketOf(e[i].second.Centroid(), dim)];
            b = Union(b, e[i].second);
        }
        // pbrt-v4 never splits after the first bucket (i starts at 1); kept for equal trees.
        for (int i = 1; i < kBuckets - 1; ++i) {
            LightBounds below, above;
            for (int j = 0; j <= i; ++j) below = Union(below, buckets[j]);
            for (int j = i + 1; j < kBuckets; ++j) above = Union(above, buckets[j]);
            float cost = (below.phi > 0 ? Cost(below, bounds, dim) : 0) + (above.phi > 0 ? Cost(above, bounds, dim) : 0);
            if (cost > 0 && cost < minCost) {
                minCost = cost;
                bestBucket = i;
                bestDim = dim;
            }
        }
    }
    int mid = (start + end) / 2;
    if (bestDim >= 0) {
        auto it = std::partition(e.begin() + start, e.begin() + end, [&](const Entry &x) {
            return bucketOf(x.second.Centroid(), bestDim) <= bestBucket;
        });
        int m = int(it - e.begin());
        if (m != start && m != end) mid = m;
    }
    int index = int(nodes_.size());
    nodes_.push_back(Node{});
    LightBounds b0 = Build(e, start, mid, index);
    int second = int(nodes_.size());
    LightBounds b1 = Build(e, mid, end, index);
    nodes_[index] = Node{Union(b0, b1), second, parent, false};
    return nodes_[index].bounds;
}

float BvhLightSampler::PInfinite() const {
    return float(infinite_.size()) / float(infinite_.size() + (nodes_.empty() ? 0 : 1));
}

std::optional<SampledLight> BvhLightSampler::Sample(const LightSampleContext &ctx, float u) const {
    float pInf = PInfinite();
    if (u < pInf) {
        u = std::min(u / pInf, kOneMinusEpsilon);
        size_t i = std::min(size_t(u * infinite_.size()), infinite_.size() - 1);
        return SampledLight{infinite_[i], pInf / float(infinite_.size())};
    }
    if (nodes_.empty()) return std::nullopt;
    u = std::min((u - pInf) / (1 - pInf), kOneMinusEpsilon);
    float p = 1 - pInf;
    int node = 0;
    while (true) {
        const Node &n = nodes_[node];
        if (n.leaf) {
            if (n.bounds.Importance(ctx.p, ctx.ns) > 0) return SampledLight{bounded_[n.childOrLight], p};
            return std::nullopt;
        }
        float c0 = nodes_[node + 1].bounds.Importance(ctx.p, ctx.ns);
        float c1 = nodes_[n.childOrLight].bounds.Importance(ctx.p, ctx.ns);
        if (c0 == 0 && c1 == 0) return std::nullopt;
        float p0 = c0 / (c0 + c1);
        if (u < p0) {
            u = std::min(u / p0, kOneMinusEpsilon);
            p *= p0;
            node = node + 1;
        } else {
            u = std::min((u - p0) / (1 - p0), kOneMinusEpsilon);
            p *= 1 - p0;
            node = n.childOrLight;
        }
    }
}

float BvhLightSampler::PMF(const LightSampleContext &ctx, const Light *light) const {
    auto it = leafOf_.find(light);
    if (it == leafOf_.end()) {
        bool isInfinite = std::find(infinite_.begin(), infinite_.end(), light) != infinite_.end();
        return isInfinite ? 1.f / float(infinite_.size() + (nodes_.empty() ? 0 : 1)) : 0.f;
    }
    int node = it->second;
    if (nodes_[node].bounds.Importance(ctx.p, ctx.ns) == 0) return 0;
    float p = 1 - PInfinite();
    while (nodes_[node].parent >= 0) {
        int parent = nodes_[node].parent;
        float c0 = nodes_[parent + 1].bounds.Importance(ctx.p, ctx.ns);
        float c1 = nodes_[nodes_[parent].childOrLight].bounds.Importance(ctx.p, ctx.ns);
        float c = node == parent + 1 ? c0 : c1;
        if (c == 0) return 0;
        p *= c / (c0 + c1);
        node = parent;
    }
    return p;
}

}  // namespace bendrt
