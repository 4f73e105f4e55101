#!/usr/bin/env python3
"""rng_reference.py: the expected values of test/core/test_rng.cpp's pins, from an implementation
of the published algorithms written separately from core/src/rng.cpp: splitmix64
(Steele, Lea and Flood 2014; Vigna's reference code), xoshiro256** 1.0 (Blackman and Vigna
2018), FNV-1a 64 for stream names, 53-bit uniforms, rejection for below(n) and Marsaglia's polar
method for normal(). Run it to print the C++ initialisers again."""

import math

M = (1 << 64) - 1


class SplitMix64:
    def __init__(self, state):
        self.state = state & M

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & M
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
        return z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & M


class Xoshiro256ss:
    def __init__(self, seed):
        sm = SplitMix64(seed)
        self.s = [sm.next() for _ in range(4)]

    def next(self):
        s = self.s
        result = (rotl((s[1] * 5) & M, 7) * 9) & M
        t = (s[1] << 17) & M
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def uniform(self):
        return (self.next() >> 11) * 2.0 ** -53

    def below(self, n):
        limit = M - (M % n)
        while True:
            x = self.next()
            if x < limit:
                return x % n

    def normal(self):
        while True:
            u = 2.0 * self.uniform() - 1.0
            v = 2.0 * self.uniform() - 1.0
            s = u * u + v * v
            if 0.0 < s < 1.0:
                return u * math.sqrt(-2.0 * math.log(s) / s)


def derive_named(seed, name):
    h = 0xCBF29CE484222325
    for c in name.encode():
        h = ((h ^ c) * 0x100000001B3) & M
    return SplitMix64(seed ^ h).next()


def derive_index(seed, index):
    return SplitMix64(seed ^ ((index * 0xD1B54A32D192ED03 + 0x8CB92BA72F3D8DD7) & M)).next()


if __name__ == "__main__":
    # This implementation against the published test vectors of the two algorithms.
    assert SplitMix64(1234567).next() == 6457827717110365317
    x = Xoshiro256ss(0)
    x.s = [1, 2, 3, 4]
    assert [x.next() for _ in range(4)] == [11520, 0, 1509978240, 1215971899390074240]
    def ints(xs):
        return "{" + ", ".join(f"0x{x:016X}ull" for x in xs) + "}"

    def floats(xs):
        return "{" + ", ".join(repr(x) for x in xs) + "}"

    r = Xoshiro256ss(0)
    print("next(seed 0)", ints([r.next() for _ in range(8)]))
    r = Xoshiro256ss(2024)
    print("uniform(seed 2024)", floats([r.uniform() for _ in range(8)]))
    r = Xoshiro256ss(2024)
    print("normal(seed 2024)", floats([r.normal() for _ in range(8)]))
    r = Xoshiro256ss(99)
    print("below(7) (seed 99)", [r.below(7) for _ in range(8)])
    r = Xoshiro256ss(99)
    print("below(2^63 + 1) (seed 99)", [r.below((1 << 63) + 1) for _ in range(8)])
    print("derive(7, name)", ints([derive_named(7, n) for n in ["", "doors", "lidar", "episode", "motion", "a", "b", "explore/tmp/0"]]))
    print("derive(7, index)", ints([derive_index(7, i) for i in range(8)]))
