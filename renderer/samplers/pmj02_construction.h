// Progressive multi-jittered (0,2) sequences with blue-noise candidate selection ("pmj02bn",
// Christensen, Kensler and Kilpatrick 2018), the point sets pbrt-v4's PMJ02BNSampler draws from.
// pbrt-v4 ships precomputed tables; bendrt builds its own with this construction at build time
// (tools/make_sampler_tables.cpp), so the sets differ from pbrt-v4's point for point but have
// the same structure: every prefix of 2^k points is a (0,2)-net (one point in each elementary
// interval of area 2^-k, all shapes 1 x 2^k ... 2^k x 1), each new point of a level is jittered
// in the subquadrant the pmj rule gives it, and among the valid positions the candidate farthest
// from the points already placed is kept.
#pragma once
#include <cstdint>
#include <vector>

namespace bendrt {

struct FixedPoint2 {
    uint32_t x, y;  // 32-bit fixed-point fractions
};

// `count` (a power of two) points of one pmj02bn sequence, deterministic in `seed`.
// `candidates` valid positions are drawn per point and the farthest kept (1: plain pmj02).
std::vector<FixedPoint2> GeneratePmj02bn(int count, uint64_t seed, int candidates = 12);

// The largest k such that every power-of-two prefix up to 2^k points is a (0,2)-net
// (ground truth for the tests and the table generator's self-check).
int Pmj02NetPrefixLog2(const std::vector<FixedPoint2> &points);

}  // namespace bendrt
