#!/usr/bin/env python3
"""Generate tests/data/scipy_reference.json: SciPy's answers for rotlab_core's
cross-check test (tests/scipy_reference.rs). The Rust test only reads the JSON;
rerun this by hand after changing what is compared:

    pip install scipy numpy
    python3 crates/rotlab_core/scripts/scipy_reference.py

Quaternions are written scalar first (w, x, y, z), as everywhere in rotlab;
SciPy's own order is scalar last. Angles are radians.
"""

import json
import pathlib
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

TAIT_BRYAN = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"]
PROPER = ["xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
CONVENTIONS = TAIT_BRYAN + PROPER + [s.upper() for s in TAIT_BRYAN + PROPER]
DISTANCES = [1e-3, 1e-6, 1e-9, 1e-12, 0.0]
OUT = pathlib.Path(__file__).resolve().parent.parent / "tests" / "data" / "scipy_reference.json"


def wxyz(r):
    x, y, z, w = r.as_quat()
    return [float(w), float(x), float(y), float(z)]


def floats(a):
    return [float(v) for v in np.ravel(a)]


def one_case_per_line(data):
    """JSON with each test case on its own line: small, and diffs stay readable."""
    parts = []
    for key, value in data.items():
        if isinstance(value, list):
            rows = ",\n".join(json.dumps(case, separators=(",", ":")) for case in value)
            parts.append(f"{json.dumps(key)}: [\n{rows}\n]")
        else:
            parts.append(f"{json.dumps(key)}: {json.dumps(value)}")
    return "{\n" + ",\n".join(parts) + "\n}\n"


def main():
    rng = np.random.default_rng(20240607)
    to_euler, from_euler, align = [], [], []
    for seq in CONVENTIONS:
        proper = seq[0].lower() == seq[2].lower()
        locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
        for r in Rotation.random(8, random_state=rng):
            to_euler.append(
                {"seq": seq, "distance": None, "quat_wxyz": wxyz(r), "euler": floats(r.as_euler(seq))}
            )
        for lock in locks:
            for d in DISTANCES:
                middle = lock - d if lock > 0 else lock + d
                angles = [rng.uniform(-np.pi, np.pi), middle, rng.uniform(-np.pi, np.pi)]
                r = Rotation.from_euler(seq, angles)
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")  # SciPy warns about gimbal lock
                    euler = r.as_euler(seq)
                to_euler.append({"seq": seq, "distance": d, "quat_wxyz": wxyz(r), "euler": floats(euler)})
        for _ in range(4):
            middle = rng.uniform(0, np.pi) if proper else rng.uniform(-np.pi / 2, np.pi / 2)
            angles = [rng.uniform(-np.pi, np.pi), middle, rng.uniform(-np.pi, np.pi)]
            r = Rotation.from_euler(seq, angles)
            from_euler.append({"seq": seq, "euler": floats(angles), "quat_wxyz": wxyz(r)})
    for n in [2, 3, 5, 8]:
        truth = Rotation.random(random_state=rng)
        before = rng.normal(size=(n, 3))
        after = truth.apply(before) + 0.01 * rng.normal(size=(n, 3))
        weights = rng.uniform(0.5, 2.0, size=n)
        r, rssd = Rotation.align_vectors(after, before, weights=weights)
        align.append(
            {
                "before": [floats(v) for v in before],
                "after": [floats(v) for v in after],
                "weights": floats(weights),
                "quat_wxyz": wxyz(r),
                "rssd": float(rssd),
            }
        )
    data = {
        "generator": "crates/rotlab_core/scripts/scipy_reference.py",
        "scipy_version": scipy.__version__,
        "to_euler": to_euler,
        "from_euler": from_euler,
        "align_vectors": align,
    }
    OUT.write_text(one_case_per_line(data))
    print(f"wrote {OUT} ({len(to_euler)} to_euler, {len(from_euler)} from_euler, {len(align)} align cases)")


if __name__ == "__main__":
    main()
