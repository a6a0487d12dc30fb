#!/usr/bin/env python3
"""The largest Shapiro-Wilk p any sample of n values with a given mean, SD, min and max can have.

Used for docs/MATERIAL.md: the paper's seed-steel restitution (Table 3: 0.49 +- 0.13,
0.24...0.66, SW p 0.193) cannot be matched by 30 drops, whatever their values.

W = (a . x_sorted)^2 / SS with Royston's (1995, AS R94) coefficients a and SS = (n - 1) SD^2.
With the mean, SS, min and max fixed, the largest W is the largest a . x over the n - 2
interior values, a linear function maximised over a convex set (box, plane, ball), so the KKT
point x_i = clip(nu + lambda a_i, min, max) is the global maximum; nu fixes the mean, lambda
the SD. The p value is Royston's normal approximation for n >= 12, as libdoe computes it.
Standard library only.

Run:  python3 scripts/shapiro_wilk_bound.py N MEAN SD MIN MAX
      python3 scripts/shapiro_wilk_bound.py 30 0.49 0.13 0.24 0.66
"""

import math
import sys
from statistics import NormalDist, fmean

ND = NormalDist()


def royston_coefficients(n):
    m = [ND.inv_cdf((i - 0.375) / (n + 0.25)) for i in range(1, n + 1)]
    mm = sum(x * x for x in m)
    u = 1 / math.sqrt(n)
    an = m[-1] / math.sqrt(mm) + 0.221157 * u - 0.147981 * u**2 - 2.071190 * u**3 + 4.434685 * u**4 - 2.706056 * u**5
    an1 = m[-2] / math.sqrt(mm) + 0.042981 * u - 0.293762 * u**2 - 1.752461 * u**3 + 5.682633 * u**4 - 3.582633 * u**5
    phi = (mm - 2 * m[-1] ** 2 - 2 * m[-2] ** 2) / (1 - 2 * an**2 - 2 * an1**2)
    a = [x / math.sqrt(phi) for x in m]
    a[0], a[1], a[-2], a[-1] = -an, -an1, an1, an
    return a


def shapiro_wilk(x):
    n = len(x)
    x = sorted(x)
    a = royston_coefficients(n)
    mean = fmean(x)
    w = sum(ai * xi for ai, xi in zip(a, x)) ** 2 / sum_of_squares(x, mean)
    ln = math.log(n)
    mu = 0.0038915 * ln**3 - 0.083751 * ln**2 - 0.31082 * ln - 1.5861
    sigma = math.exp(0.0030302 * ln**2 - 0.082676 * ln - 0.4803)
    return w, 1 - ND.cdf((math.log(1 - w) - mu) / sigma)


def bisect(f, lo, hi, steps=200):
    """The x in [lo, hi] where the increasing function f crosses 0."""
    for _ in range(steps):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if f(mid) < 0 else (lo, mid)
    return (lo + hi) / 2


def most_normal_sample(n, mean, sd, lo, hi):
    inner = royston_coefficients(n)[1:-1]
    interior_sum = n * mean - lo - hi

    def sample(lam):
        clip = lambda nu, ai: min(hi, max(lo, nu + lam * ai))  # noqa: E731
        nu = bisect(lambda nu: sum(clip(nu, ai) for ai in inner) - interior_sum, lo - 10, hi + 10)
        return [lo] + [clip(nu, ai) for ai in inner] + [hi]

    target = (n - 1) * sd * sd
    x = sample(bisect(lambda lam: sum_of_squares(sample(lam), mean) - target, 0, 10))
    # Where nothing fits, the bisections end on a sample with the wrong mean or SD.
    if not lo <= mean <= hi or abs(sum_of_squares(x, mean) - target) > 1e-9 * target:
        raise SystemExit("no sample has this mean, SD, min and max")
    return x


def sum_of_squares(x, mean):
    return sum((v - mean) ** 2 for v in x)


def main():
    if len(sys.argv) != 6:
        raise SystemExit(__doc__)
    n = int(sys.argv[1])
    if n < 12:
        raise SystemExit("n must be >= 12 (Royston's p approximation used here)")
    mean, sd, lo, hi = map(float, sys.argv[2:])
    x = most_normal_sample(n, mean, sd, lo, hi)
    w, p = shapiro_wilk(x)
    sample_sd = math.sqrt(sum_of_squares(x, fmean(x)) / (n - 1))
    print(f"n = {n}: largest W = {w:.4f}, p = {p:.3f} (the sample: mean {fmean(x):.4f}, SD {sample_sd:.4f})")


if __name__ == "__main__":
    main()
