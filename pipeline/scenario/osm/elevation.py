"""Elevation that real roads have, from sparse or noisy OSM `ele` tags or a heightmap.

`clean_elevation` gives every road node of an OSM extract (and, for heightmaps, points added every
`DENSIFY_STEP_M` along the roads so they follow the terrain between OSM nodes) an elevation:

1. Observations: the `ele` tags of road nodes, or the heightmap sampled at every node. Interior
   nodes of tunnels and bridges (`tunnel=*`, `bridge=*` other than "no", or a `layer` other than
   0) are not observed: the tags or the terrain there are the ground above or below the road.
2. A robust Whittaker-Henderson smoother along the roads (Whittaker 1923; Eilers 2003, "A perfect
   smoother", Anal. Chem. 75, 3631, with divided differences for uneven spacing), on the whole
   network at once so junctions stay shared: minimise
       sum_i w_i (z_i - y_i)^2 + LAMBDA * sum_triples l_t * kappa_t^2 + TENSION * sum_segments (dz/h)^2 h
   where kappa_t is the change of grade per metre over three consecutive nodes of a road (also
   across the node where exactly two roads continue each other), l_t the length it stands for and
   w_i the length of road a node stands for. A penalty on the change of grade leaves steady grades
   as they are (a steep straight street keeps its grade) and removes what no road does: steps and
   spikes from noisy tags, kinks between sparse ones. Its gain on a wave of wavelength L is
   1 / (1 + (2 pi)^4 LAMBDA / L^4): LAMBDA = (200 m / 2 pi)^4 halves a 200 m wave, passes a hill of
   1 km with 99.8 % and takes 94 % off a 100 m wiggle. Three reweighting rounds with Tukey's
   biweight (c = 4.685 robust standard deviations of the residuals, at least 2 m: tags and DEMs are good
   to a few metres at best) take out tags
   that are plainly wrong (a summit's ele on a valley road). The small tension makes a road part
   with a single observation level instead of undetermined.
3. Tunnels and bridges: their interior nodes get the straight line between the structure's ends
   (the elevation of the roads they join, after step 2); a structure of several ways is
   interpolated harmonically over its ways (on a chain: linear in distance).

The report says what was changed (observations, outliers, structures, largest changes, raw and
cleaned grades with their places); the grade limits by road class are checked on the lap by the
build (`pipeline.scenario.grades`). What netconvert would make of the cleaned elevation is repaired
after this step and added to the report: nodes at one position on different levels
(`pipeline.scenario.osm.levels`), lanes flattened at junctions (`pipeline.scenario.osm.net_elevation`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.scenario.grades import grade_limit_pct
from evtorque.pipeline.scenario.osm.source import ROAD_TYPES, OsmScan, road_class
from evtorque.vehicle.constants import MPS_PER_KMH, MPS_PER_MPH

SMOOTHING_WAVELENGTH_M = 200.0  # the wavelength the smoother halves
LAMBDA_M4 = (SMOOTHING_WAVELENGTH_M / (2.0 * math.pi)) ** 4
TENSION_M2 = 0.1
DENSIFY_STEP_M = 10.0  # heightmaps: longest road segment after adding points (SRTM's 30 m cells: 3)
TUKEY_C = 4.685
ROBUST_SCALE_MIN_M = 2.0  # OSM ele tags and SRTM-like grids are good to a few metres at best
ROBUST_ROUNDS = 3
NODE_LENGTH_MAX_M = 50.0  # the most road one observation stands for in the data term
GRADE_SEGMENT_MIN_M = 2.0  # shorter segments are not used for the reported grades
M_PER_DEG = 111_195.0  # mean metres per degree of latitude


def structure_kind(tags: dict) -> str | None:
    """"tunnel", "bridge", "layer" (a layer other than 0 without either tag) or None."""
    for key in ("tunnel", "bridge"):
        if tags.get(key) not in (None, "no"):
            return key
    try:
        return "layer" if float(tags.get("layer", 0)) != 0.0 else None
    except ValueError:
        return None


def _way_speed_mps(tags: dict) -> float:
    hw = tags.get("highway", "")
    default = ROAD_TYPES[hw].speed_kmh * MPS_PER_KMH if hw in ROAD_TYPES else 50.0 * MPS_PER_KMH
    text = str(tags.get("maxspeed", "")).strip().lower()
    try:
        if text.endswith("mph"):
            return float(text[:-3]) * MPS_PER_MPH
        return float(text) * MPS_PER_KMH
    except ValueError:
        return default


@dataclass
class CleanResult:
    ele: dict[str, float]  # node id -> elevation (m), every road node and every added node
    new_nodes: dict[str, tuple[float, float]] = field(default_factory=dict)  # id -> (lat, lon)
    way_refs: dict[str, list[str]] = field(default_factory=dict)  # way id -> refs with added nodes
    report: dict = field(default_factory=dict)


class _Network:
    """Road nodes (original and added) with local metric coordinates and the roads through them."""

    def __init__(self, scan: OsmScan, densify_m: float | None):
        self.ids: list[str] = []
        self.lat: list[float] = []
        self.lon: list[float] = []
        self.index: dict[str, int] = {}
        self.new_nodes: dict[str, tuple[float, float]] = {}
        self.way_refs: dict[str, list[str]] = {}
        nodes = scan.nodes
        road_refs = [(wid, [r for r in refs if r in nodes]) for wid, refs in scan.roads]
        lat0 = float(np.mean([nodes[r][0] for _, refs in road_refs for r in refs]))
        self.kx = M_PER_DEG * math.cos(math.radians(lat0))
        numeric = [int(i) for i in nodes if i.lstrip("-").isdigit()]
        next_id = min(min(numeric, default=0), 0) - 1
        self.ways: list[tuple[str, list[int], str | None]] = []  # (way id, node indices, structure)
        for wid, refs in road_refs:
            tags = scan.way_tags.get(wid, {})
            kind = structure_kind(tags)
            seq: list[int] = []
            out_refs: list[str] = []
            for a, b in zip(refs, refs[1:] + [None]):
                seq.append(self._node(a, *nodes[a][:2]))
                out_refs.append(a)
                if b is None or densify_m is None or kind is not None:
                    continue
                (la, lo), (lb, lob) = nodes[a][:2], nodes[b][:2]
                length = math.hypot((lob - lo) * self.kx, (lb - la) * M_PER_DEG)
                n = int(math.ceil(length / densify_m))
                for k in range(1, n):
                    nid = str(next_id)
                    next_id -= 1
                    f = k / n
                    p = (la + f * (lb - la), lo + f * (lob - lo))
                    self.new_nodes[nid] = p
                    seq.append(self._node(nid, *p))
                    out_refs.append(nid)
            if len(seq) >= 1:
                self.ways.append((wid, seq, kind))
            if densify_m is not None and out_refs != refs:
                self.way_refs[wid] = out_refs
        self.x = (np.asarray(self.lon) - float(np.mean(self.lon))) * self.kx
        self.y = (np.asarray(self.lat) - float(np.mean(self.lat))) * M_PER_DEG
        self.way_tags = scan.way_tags

    def _node(self, nid: str, lat: float, lon: float) -> int:
        k = self.index.get(nid)
        if k is None:
            k = self.index[nid] = len(self.ids)
            self.ids.append(nid)
            self.lat.append(lat)
            self.lon.append(lon)
        return k

    @property
    def n(self) -> int:
        return len(self.ids)

    def segments(self, which: str = "all") -> tuple[np.ndarray, np.ndarray, list[str]]:
        """(a, b, way id of each) of consecutive nodes along ways; which: all / terrain / structure."""
        a, b, owner = [], [], []
        for wid, seq, kind in self.ways:
            if which == "terrain" and kind is not None or which == "structure" and kind is None:
                continue
            a += seq[:-1]
            b += seq[1:]
            owner += [wid] * (len(seq) - 1)
        return np.asarray(a, dtype=np.int64), np.asarray(b, dtype=np.int64), owner

    def triples(self) -> np.ndarray:
        """Consecutive node triples along ways, and across nodes where exactly two way ends meet."""
        out = []
        ends: dict[int, list[tuple[int, int]]] = {}  # node -> (neighbour along the way, way number)
        use = np.zeros(self.n, dtype=np.int64)
        for w, (_, seq, _) in enumerate(self.ways):
            for k in range(1, len(seq) - 1):
                out.append((seq[k - 1], seq[k], seq[k + 1]))
            use[seq] += 1
            if len(seq) >= 2 and seq[0] != seq[-1]:
                ends.setdefault(seq[0], []).append((seq[1], w))
                ends.setdefault(seq[-1], []).append((seq[-2], w))
        for node, nb in ends.items():
            if len(nb) == 2 and use[node] == 2 and nb[0][1] != nb[1][1]:
                out.append((nb[0][0], node, nb[1][0]))
        return np.asarray(out, dtype=np.int64).reshape(-1, 3)

    def dist(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.hypot(self.x[a] - self.x[b], self.y[a] - self.y[b])


# ---- the linear algebra: a sparse symmetric system, solved by preconditioned CG --------------
class _Sparse:
    """Symmetric matrix as COO triplets (duplicates add up)."""

    def __init__(self, n: int):
        self.n = n
        self.rows: list[np.ndarray] = []
        self.cols: list[np.ndarray] = []
        self.vals: list[np.ndarray] = []

    def add_outer(self, idx: np.ndarray, coef: np.ndarray, weight: np.ndarray) -> None:
        """Add weight_t * g_t g_t^T for rows t of idx (m, k) and coef (m, k)."""
        k = idx.shape[1]
        for i in range(k):
            for j in range(k):
                self.rows.append(idx[:, i])
                self.cols.append(idx[:, j])
                self.vals.append(weight * coef[:, i] * coef[:, j])

    def finish(self):
        rows, cols, vals = (np.concatenate(v) for v in (self.rows, self.cols, self.vals))
        key = rows * self.n + cols
        uniq, inv = np.unique(key, return_inverse=True)
        self.r, self.c = uniq // self.n, uniq % self.n
        self.v = np.bincount(inv, weights=vals, minlength=len(uniq))
        self.diag = np.bincount(self.r[self.r == self.c], weights=self.v[self.r == self.c], minlength=self.n)
        return self

    def matvec(self, x: np.ndarray) -> np.ndarray:
        return np.bincount(self.r, weights=self.v * x[self.c], minlength=self.n)


def _pcg(matvec, diag: np.ndarray, b: np.ndarray, x0: np.ndarray, *, tol: float = 1e-9,
         max_iter: int = 20_000) -> np.ndarray:
    """Jacobi-preconditioned conjugate gradients for a symmetric positive definite system."""
    x = x0.copy()
    r = b - matvec(x)
    inv = 1.0 / np.where(diag > 0, diag, 1.0)
    z = inv * r
    p = z.copy()
    rz = float(r @ z)
    stop = tol * max(float(np.linalg.norm(b)), 1e-30)
    for _ in range(max_iter):
        if float(np.linalg.norm(r)) <= stop:
            break
        ap = matvec(p)
        alpha = rz / float(p @ ap)
        x += alpha * p
        r -= alpha * ap
        z = inv * r
        rz_new = float(r @ z)
        p = z + (rz_new / rz) * p
        rz = rz_new
    return x


def _components(n: int, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Connected component label of every node (label propagation with pointer jumping)."""
    lab = np.arange(n)
    while True:
        m = np.minimum(lab[a], lab[b])
        new = lab.copy()
        np.minimum.at(new, a, m)
        np.minimum.at(new, b, m)
        new = new[new]
        if np.array_equal(new, lab):
            return lab
        lab = new


# ---- the cleaning ---------------------------------------------------------------------------
def clean_elevation(scan: OsmScan, *, heightmap=None, raw_ele: dict[str, float] | None = None) -> CleanResult:
    """Elevation of every road node (see the module docstring).

    Parameters
    ----------
    scan : the OSM extract (`scan_osm`)
    heightmap : callable (lat, lon) -> elevation in m (arrays), or None for the ele tags
    raw_ele : the tags completed linearly along the roads (`fill_elevation`), for the report's
        raw grades; None to report the tags' grades only where both ends are tagged
    """
    net = _Network(scan, DENSIFY_STEP_M if heightmap is not None else None)
    n = net.n
    sa, sb, _ = net.segments()
    h = net.dist(sa, sb)
    structure_nodes, anchors = _structure_nodes(net)
    # observations
    if heightmap is not None:
        y = np.asarray(heightmap(np.asarray(net.lat), np.asarray(net.lon)), dtype=float)
        bad = ~np.isfinite(y)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise InputError(f"{getattr(heightmap, 'path', 'heightmap')}: no elevation (no-data) at lat "
                             f"{net.lat[k]:.6f}, lon {net.lon[k]:.6f}; expected a heightmap with values on every road")
        observed = np.ones(n, dtype=bool)
    else:
        tags = [scan.nodes[i][2] if i in scan.nodes else None for i in net.ids]
        observed = np.array([t is not None for t in tags])
        y = np.array([t if t is not None else np.nan for t in tags], dtype=float)
    raw = y.copy()
    observed &= ~structure_nodes
    comp = _components(n, sa, sb)
    seen = np.zeros(n, dtype=bool)
    seen[np.unique(comp[observed])] = True
    lonely = ~seen[comp]
    if lonely.any():
        k = int(np.flatnonzero(lonely)[0])
        way = next(wid for wid, seq, _ in net.ways if k in seq)
        raise InputError(f"{scan.path}: way {way} and the roads joined to it have no elevation (no ele tag "
                         "outside tunnels and bridges); expected ele tags on every connected road network, "
                         "a heightmap, or a flat import")
    # the system: data + change-of-grade penalty + tension
    node_len = np.minimum(np.bincount(np.concatenate([sa, sb]), weights=np.concatenate([h, h]) / 2.0,
                                      minlength=n), NODE_LENGTH_MAX_M)
    node_len = np.maximum(node_len, 1.0)
    tri = net.triples()
    h1 = np.maximum(net.dist(tri[:, 0], tri[:, 1]), 0.5)
    h2 = np.maximum(net.dist(tri[:, 1], tri[:, 2]), 0.5)
    span = 0.5 * (h1 + h2)
    coef = np.column_stack([1.0 / h1, -(1.0 / h1 + 1.0 / h2), 1.0 / h2]) / span[:, None]
    hs = np.maximum(h, 0.5)
    base = _Sparse(n)
    if len(tri):
        base.add_outer(tri, coef, LAMBDA_M4 * span)
    base.add_outer(np.column_stack([sa, sb]), np.column_stack([np.ones_like(hs), -np.ones_like(hs)]) / hs[:, None],
                   TENSION_M2 * hs)
    base.finish()
    y0 = np.where(observed, y, 0.0)
    robust = np.ones(n)
    z = _initial(net, y, observed, raw_ele)
    for _ in range(ROBUST_ROUNDS + 1):  # the data weights change each round, the penalties do not
        w = np.where(observed, node_len * robust, 0.0)
        z = _pcg(lambda x, w=w: base.matvec(x) + w * x, base.diag + w, w * y0, z)
        resid = np.where(observed, y - z, 0.0)
        scale = max(1.4826 * float(np.median(np.abs(resid[observed]))), ROBUST_SCALE_MIN_M)
        u = resid / (TUKEY_C * scale)
        robust = np.where(np.abs(u) < 1.0, (1.0 - u ** 2) ** 2, 1e-6)
    z = _straighten(net, z, structure_nodes, anchors)
    ele = {nid: round(float(v), 2) for nid, v in zip(net.ids, z)}
    report = _report(net, y, raw, raw_ele, z, observed, robust, structure_nodes, heightmap is not None)
    return CleanResult(ele=ele, new_nodes=net.new_nodes, way_refs=net.way_refs, report=report)


def _initial(net: _Network, y: np.ndarray, observed: np.ndarray, raw_ele) -> np.ndarray:
    """Start of the solver: the observations, the tags completed along the roads, else their mean."""
    start = np.where(observed, y, np.nan)
    if raw_ele is not None:
        fill = np.array([raw_ele.get(i, np.nan) for i in net.ids])
        start = np.where(np.isfinite(start), start, fill)
    return np.where(np.isfinite(start), start, float(np.nanmean(y[observed])))


def _structure_nodes(net: _Network) -> tuple[np.ndarray, np.ndarray]:
    """(interior nodes of structures with at least one end on a terrain road, those ends)."""
    on_terrain = np.zeros(net.n, dtype=bool)
    on_structure = np.zeros(net.n, dtype=bool)
    for _, seq, kind in net.ways:
        (on_structure if kind else on_terrain)[seq] = True
    interior = on_structure & ~on_terrain
    anchors = on_structure & on_terrain
    # a structure part that touches no terrain road keeps its own observations
    a, b, _ = net.segments("structure")
    comp = _components(net.n, a, b) if len(a) else np.arange(net.n)
    anchored = np.zeros(net.n, dtype=bool)
    anchored[np.unique(comp[anchors])] = True
    return interior & anchored[comp], anchors


def _straighten(net: _Network, z: np.ndarray, interior: np.ndarray, anchors: np.ndarray) -> np.ndarray:
    """Interior structure nodes: harmonic in distance between the fixed nodes (linear on a chain):
    solve L_II z_I = -L_IF z_F for the Laplacian L of the structure segments, weights 1 / length."""
    if not interior.any():
        return z
    a, b, _ = net.segments("structure")
    keep = (interior[a] | interior[b]) & (a != b)
    a, b = a[keep], b[keep]
    w = 1.0 / np.maximum(net.dist(a, b), 0.5)
    idx = np.full(net.n, -1)
    inner = np.flatnonzero(interior)
    idx[inner] = np.arange(len(inner))
    m = len(inner)
    diag = np.zeros(m)
    rhs = np.zeros(m)
    rows, cols, vals = [], [], []
    for p, q in ((a, b), (b, a)):  # each segment seen from both ends
        on = interior[p]
        np.add.at(diag, idx[p[on]], w[on])
        both = on & interior[q]
        rows.append(idx[p[both]])
        cols.append(idx[q[both]])
        vals.append(-w[both])
        fixed = on & ~interior[q]
        np.add.at(rhs, idx[p[fixed]], w[fixed] * z[q[fixed]])
    r, c, v = (np.concatenate(x) for x in (rows, cols, vals))
    r, c, v = np.concatenate([r, np.arange(m)]), np.concatenate([c, np.arange(m)]), np.concatenate([v, diag])

    def matvec(x):
        return np.bincount(r, weights=v * x[c], minlength=m)

    out = z.copy()
    out[inner] = _pcg(matvec, diag, rhs, z[inner])
    return out


def _segment_grades(net: _Network, z: np.ndarray, which: str = "all"):
    a, b, owner = net.segments(which)
    h = net.dist(a, b)
    ok = h >= GRADE_SEGMENT_MIN_M
    g = np.full(len(a), np.nan)
    g[ok] = 100.0 * (z[b[ok]] - z[a[ok]]) / h[ok]
    return a, b, owner, g


def _report(net, y, raw, raw_ele, z, observed, robust, interior, densified: bool) -> dict:
    change = np.abs(z - y)
    change_obs = np.where(observed, change, 0.0)
    if raw_ele is not None and not densified:
        raw_z = np.array([raw_ele.get(i, np.nan) for i in net.ids])
    else:
        raw_z = raw
    a, b, owner, g_raw = _segment_grades(net, raw_z)
    _, _, _, g_new = _segment_grades(net, z)
    way_class = {}
    for wid, _, _ in net.ways:
        tags = net.way_tags.get(wid, {})
        way_class[wid] = road_class(f"highway.{tags.get('highway', '')}", _way_speed_mps(tags))
    classes = [way_class[wid] for wid in owner]
    limits = np.array([grade_limit_pct(c) for c in classes]) if classes else np.zeros(0)

    def worst(g):
        if not np.isfinite(g).any():
            return None
        k = int(np.nanargmax(np.abs(g)))
        lat = 0.5 * (net.lat[a[k]] + net.lat[b[k]])
        lon = 0.5 * (net.lon[a[k]] + net.lon[b[k]])
        return {"grade_pct": round(float(g[k]), 2), "way": owner[k], "road_class": classes[k],
                "lat": round(lat, 6), "lon": round(lon, 6)}

    over_raw = np.nan_to_num(np.abs(g_raw)) > limits
    over_new = np.nan_to_num(np.abs(g_new)) > limits
    kinds = {"tunnel": 0, "bridge": 0, "layer": 0}
    length = {"tunnel": 0.0, "bridge": 0.0, "layer": 0.0}
    for wid, seq, kind in net.ways:
        if kind:
            kinds[kind] += 1
            length[kind] += float(net.dist(np.asarray(seq[:-1]), np.asarray(seq[1:])).sum()) if len(seq) > 1 else 0.0
    struct_change = change[interior & np.isfinite(y)]
    outliers = observed & (robust < 0.1)
    k_out = np.flatnonzero(outliers)
    report = {
        "filter": (f"robust Whittaker-Henderson smoother along the roads: grade changes penalised with "
                   f"lambda = {LAMBDA_M4:.4g} m^4 (halves a {SMOOTHING_WAVELENGTH_M:g} m wave), "
                   f"{ROBUST_ROUNDS} Tukey reweighting rounds; tunnels and bridges straight between their ends"),
        "road_nodes": int(net.n - len(net.new_nodes)),
        "added_nodes": len(net.new_nodes),
        "observations": int(observed.sum()),
        "outliers": int(outliers.sum()),
        "outlier_examples": [{"node": net.ids[k], "lat": round(net.lat[k], 6), "lon": round(net.lon[k], 6),
                              "observed_m": round(float(y[k]), 2), "cleaned_m": round(float(z[k]), 2)}
                             for k in k_out[np.argsort(-change[k_out])][:5]],
        "structures": {f"{kind}s": kinds[kind] for kind in kinds},
        "structure_length_m": {f"{kind}s": round(length[kind], 1) for kind in kinds},
        "structure_max_change_m": round(float(struct_change.max()), 2) if struct_change.size else 0.0,
        "max_change_m": round(float(change_obs.max()), 2) if observed.any() else 0.0,
        "rms_change_m": round(float(np.sqrt(np.mean(change_obs[observed] ** 2))), 3) if observed.any() else 0.0,
        "nodes_changed_over_1m": int(((change > 1.0) & np.isfinite(y)).sum()),
        "max_abs_grade_raw_pct": worst(g_raw),
        "max_abs_grade_pct": worst(g_new),
        "segments_over_limit_raw": int(over_raw.sum()),
        "segments_over_limit": int(over_new.sum()),
    }
    raw_w, new_w = report["max_abs_grade_raw_pct"], report["max_abs_grade_pct"]
    report["summary"] = (
        f"{report['observations']} observations ({report['outliers']} outliers), "
        f"{kinds['tunnel']} tunnels, {kinds['bridge']} bridges, {kinds['layer']} layered ways straightened; "
        f"largest change {report['max_change_m']:.1f} m; steepest road segment "
        f"{abs(raw_w['grade_pct']) if raw_w else 0:.1f} % -> {abs(new_w['grade_pct']) if new_w else 0:.1f} %")
    return report

