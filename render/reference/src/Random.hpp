#pragma once
// Deterministic random numbers for the reference tracer: every sample's stream is seeded from (seed, pixel,
// sample index) alone, so an image does not depend on the thread count or on which thread rendered a row.
#include <cstdint>

namespace facet::reference {

class Random {
public:
    Random(std::uint32_t seed, std::uint64_t pixel, std::uint32_t sample)
        : state_(mix(mix(std::uint64_t(seed) * 0x9e3779b97f4a7c15ull ^ pixel) ^ (std::uint64_t(sample) << 32 | sample))) {}
    // Uniform in [0, 1).
    double next() { return double(nextU64() >> 11) * (1.0 / 9007199254740992.0); }

private:
    // SplitMix64 (Steele, Lea and Flood 2014): passes BigCrush, one multiply-xorshift round per value.
    std::uint64_t nextU64() { return mix(state_ += 0x9e3779b97f4a7c15ull); }
    static std::uint64_t mix(std::uint64_t z) {
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    std::uint64_t state_;
};

}  // namespace facet::reference
