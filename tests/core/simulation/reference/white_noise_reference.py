#!/usr/bin/env python3
"""Independent reference for tests/core/white_noise_test.cc (FirstSamplesArePinned).

Re-implements std::mt19937_64 (C++ [rand.eng.mers] parameters, checked against the
standard's required 10000th output 9981545732273789042 for the default seed 5489), the
top-53-bit uniform and the Marsaglia polar method, and prints the first samples for
seed 1, variance 1. Run: python3 tests/core/simulation/reference/white_noise_reference.py
"""
import math

MASK64 = (1 << 64) - 1


class Mt19937_64:
    N, M = 312, 156
    MATRIX_A = 0xB5026F5AA96619E9
    UPPER, LOWER = 0xFFFFFFFF80000000, 0x7FFFFFFF

    def __init__(self, seed):
        self.mt = [seed & MASK64]
        for i in range(1, self.N):
            prev = self.mt[-1]
            self.mt.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & MASK64)
        self.index = self.N

    def __call__(self):
        if self.index >= self.N:
            for i in range(self.N):
                y = (self.mt[i] & self.UPPER) | (self.mt[(i + 1) % self.N] & self.LOWER)
                value = self.mt[(i + self.M) % self.N] ^ (y >> 1)
                self.mt[i] = value ^ self.MATRIX_A if y & 1 else value
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & MASK64


def white_gaussian_noise(count, variance, seed):
    engine = Mt19937_64(seed)
    uniform = lambda: (engine() >> 11) * 2.0**-53
    samples = []
    while len(samples) < count:
        while True:
            v1, v2 = 2.0 * uniform() - 1.0, 2.0 * uniform() - 1.0
            s = v1 * v1 + v2 * v2
            if 0.0 < s < 1.0:
                break
        scale = math.sqrt(variance) * math.sqrt(-2.0 * math.log(s) / s)
        samples += [v1 * scale, v2 * scale]
    return samples[:count]


if __name__ == "__main__":
    check = Mt19937_64(5489)
    for _ in range(9999):
        check()
    assert check() == 9981545732273789042, "mt19937_64 does not match the C++ standard"
    print(", ".join("%.17g" % v for v in white_gaussian_noise(4, 1.0, 1)))
