"""Generates ccd_python_cases.json: central composite designs of pyDOE3 and dexpy.

pyDOE3 (relf/pyDOE3 commit b4f56a5) ccdesign(alpha="orthogonal") blocks the design orthogonally,
as R rsm does; dexpy 0.12 (statease/dexpy commit e79f262, Stat-Ease's Python package) build_ccd
(alpha="orthogonal") makes the square columns uncorrelated (an unblocked design, one group of
centre points). Both were run from their sources with Debian 12's python3 3.11 and its
python3-numpy, -scipy, -pandas and -patsy; pyDOE3's generated _version.py was written by hand.
Run from this folder:
    PYTHONPATH=PYDOE3_SOURCES:DEXPY_SOURCES /usr/bin/python3 make_ccd_python_cases.py > ccd_python_cases.json
The packages' row orders differ from rsm's: compare the runs as multisets.
"""
import json
import warnings

import dexpy.ccd
import pyDOE3

warnings.simplefilter("ignore", FutureWarning)  # dexpy uses pandas' DataFrame.append
cases = []
for k in (2, 3, 4):
    for centres in ((4, 4), (2, 1), (0, 3)):
        for face in ("circumscribed", "inscribed"):
            design = pyDOE3.ccdesign(k, center=centres, alpha="orthogonal", face=face)
            cases.append({"id": f"pydoe3_ccd_k{k}_orthogonal_{face}_n0_{centres[0]}_{centres[1]}",
                          "call": f"pyDOE3.ccdesign({k}, center={centres}, alpha='orthogonal', face='{face}')",
                          "package": "pyDOE3", "k": k, "cube_centres": centres[0], "axial_centres": centres[1],
                          "alpha": "orthogonal", "type": face, "matrix": design.tolist()})
    for centres in (8, 3, 0):
        design = dexpy.ccd.build_ccd(k, alpha="orthogonal", center_points=centres)
        cases.append({"id": f"dexpy_ccd_k{k}_orthogonal_n0_{centres}",
                      "call": f"dexpy.ccd.build_ccd({k}, alpha='orthogonal', center_points={centres})",
                      "package": "dexpy", "k": k, "centres": centres, "alpha": "orthogonal",
                      "type": "circumscribed", "matrix": design.to_numpy().tolist()})
print(json.dumps({"about": "pyDOE3 git b4f56a5 and dexpy 0.12 git e79f262 on Debian 12 python3", "cases": cases},
                 indent=1))
