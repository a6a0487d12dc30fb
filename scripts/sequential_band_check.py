#!/usr/bin/env python3
"""Do sequential calibrations agree? Each one's chosen point tested against every other's band.

    scripts/sequential_band_check.py WORKDIR/report.json WORKDIR2/report.json ...

Each report.json of a `"strategy": "sequential"` calibration holds its final surrogate whole
(sequential/surrogate: coded runs, values, Matern 5/2 hyperparameters; docs/SEQUENTIAL.md). This
rebuilds each surrogate with the formulas of libdoe's GaussianProcess (constant GLS mean,
universal-kriging variance) and asks, for every pair, whether calibration j's chosen point lies
in calibration i's band: |m_i(x_j) - T| <= z sqrt(s_i(x_j)^2 + SE^2). It prints the matrix and
each surrogate's prediction at its own chosen point, which must equal the report's (a check that
the rebuild is right). Pure Python: the surrogates have tens of runs.
"""
import json
import math
import sys
from statistics import NormalDist


def matern52(a, b, signal, lengths):
    r2 = sum(((x - y) / l) ** 2 for x, y, l in zip(a, b, lengths))
    s = math.sqrt(5.0 * r2)
    return signal * (1 + s + 5.0 * r2 / 3.0) * math.exp(-s)


def cholesky(k):
    n = len(k)
    l = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            v = k[i][j] - sum(l[i][m] * l[j][m] for m in range(j))
            l[i][j] = math.sqrt(v) if i == j else v / l[j][j]
    return l


def solve_lower(l, b):
    x = []
    for i, row in enumerate(l):
        x.append((b[i] - sum(row[m] * x[m] for m in range(i))) / row[i])
    return x


class Surrogate:
    def __init__(self, g):
        self.x = g["runs_coded"]
        self.y = g["values_deg"]
        self.signal = g["signal_variance"]
        self.lengths = g["length_scales_coded"]
        self.noise = g["noise_variance"]
        n = len(self.x)
        diagonal = self.noise + 1e-10 * self.signal
        k = [[matern52(a, b, self.signal, self.lengths) + (diagonal if i == j else 0.0)
              for j, b in enumerate(self.x)] for i, a in enumerate(self.x)]
        self.l = cholesky(k)
        self.w = solve_lower(self.l, [1.0] * n)           # L^-1 1
        self.ones_precision = sum(v * v for v in self.w)   # 1' K^-1 1
        ly = solve_lower(self.l, self.y)
        self.beta = sum(a * b for a, b in zip(self.w, ly)) / self.ones_precision
        self.ly_res = [a - self.beta * b for a, b in zip(ly, self.w)]  # L^-1 (y - beta 1)

    def predict(self, point):
        k = [matern52(point, a, self.signal, self.lengths) for a in self.x]
        v = solve_lower(self.l, k)
        mean = self.beta + sum(a * b for a, b in zip(v, self.ly_res))
        u = 1 - sum(a * b for a, b in zip(self.w, v))
        variance = max(self.signal - sum(a * a for a in v) + u * u / self.ones_precision, 0.0)
        return mean, math.sqrt(variance)


def coded(point, factors):
    return [(v - 0.5 * (f["low"] + f["high"])) / (0.5 * (f["high"] - f["low"])) for v, f in zip(point, factors)]


def main(paths):
    reports = [json.load(open(p)) for p in paths]
    calibrations = []
    for path, r in zip(paths, reports):
        s = r["sequential"]
        calibrations.append({
            "path": path,
            "factors": s["factors"],
            "surrogate": Surrogate(s["surrogate"]),
            "chosen": s["chosen"]["point"],
            "reported": (s["chosen"]["predicted_deg"], s["chosen"]["sd_deg"]),
            "target": r["target"]["mean_deg"],
            "se": s["target_se_deg"],
            "confidence": s["band"]["confidence"],
        })
    for c in calibrations:
        m, sd = c["surrogate"].predict(coded(c["chosen"], c["factors"]))
        print(f"{c['path']}: chosen {[round(v, 4) for v in c['chosen']]}, rebuilt {m:.3f} ± {sd:.3f} deg, "
              f"reported {c['reported'][0]:.3f} ± {c['reported'][1]:.3f}")
    print("in band? row i's band, column j's chosen point")
    inside = 0
    for i, ci in enumerate(calibrations):
        z = NormalDist().inv_cdf(1 - (1 - ci["confidence"]) / 2)
        cells = []
        for j, cj in enumerate(calibrations):
            m, sd = ci["surrogate"].predict(coded(cj["chosen"], ci["factors"]))
            ok = abs(m - ci["target"]) <= z * math.hypot(sd, ci["se"])
            inside += ok and i != j
            cells.append(f"{'yes' if ok else 'NO '} ({m:.2f})")
        print(f"  {i + 1}: " + "  ".join(cells))
    pairs = len(calibrations) * (len(calibrations) - 1)
    print(f"{inside} of {pairs} chosen points lie in the other calibrations' bands")
    return 0 if inside == pairs else 1


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
