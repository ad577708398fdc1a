"""Chart decimation: the min and max of each bucket, as a per-bucket nanargmin / nanargmax picks them."""
import numpy as np

from raums_gui.analysis.svg import decimate


def _per_bucket(x, y, max_points):
    """The same selection, bucket by bucket."""
    if len(x) <= max_points:
        return x, y
    edges = np.linspace(0, len(x), max_points // 2 + 1).astype(int)
    idx = {0, len(x) - 1}
    for a, b in zip(edges[:-1], edges[1:]):
        seg = y[a:b]
        if b <= a:
            continue
        if np.all(np.isnan(seg)):
            idx.add(a)
        else:
            idx |= {a + int(np.nanargmin(seg)), a + int(np.nanargmax(seg))}
    idx = np.array(sorted(idx))
    return x[idx], y[idx]


def test_decimate_keeps_each_buckets_extremes_with_ties_nan_and_infinities():
    rng = np.random.default_rng(5)
    for trial in range(150):
        n = int(rng.integers(1, 30000))
        max_points = int(rng.choice([4, 10, 100, 1200]))
        y = rng.standard_normal(n)
        if trial % 3 == 0:
            y = np.round(y, 1)  # ties: the first of equal values
        if trial % 4 == 0:
            y[rng.random(n) < 0.3] = np.nan
        if trial % 5 == 0:
            y[rng.random(n) < 0.05] = np.inf
            y[rng.random(n) < 0.05] = -np.inf
        if trial % 7 == 0:
            y[: n // 2] = np.nan
        x = np.arange(n) * 0.1
        want, got = _per_bucket(x, y, max_points), decimate(x, y, max_points)
        assert np.array_equal(want[0], got[0]) and np.array_equal(want[1], got[1], equal_nan=True), trial
        assert len(got[0]) <= max(n, max_points + 2)
