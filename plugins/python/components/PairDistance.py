"""python.PairDistance: the stretch sensor core.PairDistance, written in Python with NumPy.

One call of process(ctx) per frame; every per-pair operation is a NumPy array operation in float32,
in the order core's C++ does it, so that both sense the same pairs (the test
python_components checks the fabric example's frames byte for byte).
"""
import numpy as np

# The candidates cached below are derived from the clusters again by a fresh instance.
STATELESS = True

_candidates = {"revision": None, "pairs": np.empty((0, 2), np.uint32)}


def neighbour_point_pairs(clusters):
    """Every pair of distinct points of two neighbouring clusters, in core's order: neighbour
    pair by neighbour pair, then the points of the first cluster, then those of the second."""
    offsets, points, neighbours = clusters.point_offsets, clusters.points, clusters.neighbours
    if len(neighbours) == 0:
        return np.empty((0, 2), np.uint32)
    counts = np.diff(offsets)
    if (counts == 1).all():  # one point a cluster: one pair a neighbour pair
        point_a, point_b = points[neighbours[:, 0]], points[neighbours[:, 1]]
    else:
        a, b = neighbours[:, 0], neighbours[:, 1]
        count_b = counts[b].astype(np.int64)
        per_pair = counts[a].astype(np.int64) * count_b
        owner = np.repeat(np.arange(len(neighbours)), per_pair)
        k = np.arange(per_pair.sum()) - np.repeat(np.cumsum(per_pair) - per_pair, per_pair)
        point_a = points[offsets[a[owner]] + k // count_b[owner]]
        point_b = points[offsets[b[owner]] + k % count_b[owner]]
    keep = point_a != point_b
    return np.stack([point_a[keep], point_b[keep]], axis=1)


def candidates(ctx):
    given = ctx.inlets.candidates
    if len(given):
        return given
    clusters = ctx.clusters
    if _candidates["revision"] != clusters.revision:
        _candidates["pairs"] = neighbour_point_pairs(clusters)
        _candidates["revision"] = clusters.revision
    return _candidates["pairs"]


def distances(frame, a, b):
    """glm::distance in float32: ((dx*dx + dy*dy) + dz*dz), then its square root."""
    d = frame[a] - frame[b]
    squared = d[:, 0] * d[:, 0]
    for c in range(1, frame.shape[1]):
        squared = squared + d[:, c] * d[:, c]
    return np.sqrt(squared)


def frames(ctx):
    clock, motion = ctx.frame, ctx.motion
    rest = clock.first if ctx.params.rest_frame < 0 else ctx.params.rest_frame
    if not (0 <= rest < motion.frames and 0 <= clock.current < motion.frames):
        raise ValueError(f"frames {rest} (rest) and {clock.current} must be in the motion "
                         f"({motion.frames} frames)")
    return motion.frame(clock.current), motion.frame(rest)


def process(ctx):
    now, rest = frames(ctx)
    pairs = candidates(ctx)
    points = min(len(now), len(rest))
    if len(pairs) and pairs.max() >= points:
        i = int(np.argmax((pairs >= points).any(axis=1)))
        raise IndexError(f"pair {i} ({pairs[i, 0]}, {pairs[i, 1]}) names a point past the "
                         f"{points} points of the motion; candidates must name points of the motion")
    a, b = pairs[:, 0], pairs[:, 1]
    value = distances(now, a, b)
    if ctx.params.relative:
        at_rest = distances(rest, a, b)
        value = np.divide(value, at_rest, out=np.zeros_like(value), where=at_rest > 0)
    over = value > np.float32(ctx.params.threshold)
    ctx.outlets.pairs = pairs[over]
    ctx.outlets.max_stretch = float(max(np.float32(0), value.max(initial=np.float32(0))))
