"""A lap's road surface as SUMO runs it: lane friction in the network, the adapted vehicle types
and lane speeds (an additional file), and the SUMO worker's view.

`lap_surface(built, vehicle, plan)` gives a lap's `LapSurface` (None for a dry lap: the run is the
run of before). The surfaces, their values and the drivers' adaptation are
`pipeline.scenario.surface`'s; this module writes them in SUMO's terms.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

from evtorque.pipeline.errors import InputError
from evtorque.pipeline.scenario.surface import (DRY, SurfacePlan, adaptation, check_climbs, edge_friction, grip_coefficients,
                                       profile_is_dry, surface_key, surface_profile)

def net_lanes(net_text: str) -> list[tuple[str, str, float]]:
    """(lane id, edge id, speed m/s) of the network's normal lanes (not junction-internal)."""
    out = []
    for m in re.finditer(r'<edge id="([^"]+)"([^>]*)>(.*?)</edge>', net_text, flags=re.S):
        if 'function="' in m.group(2) and 'function="normal"' not in m.group(2):
            continue
        for lane in re.finditer(r'<lane id="([^"]+)"[^>]*?speed="([^"]+)"', m.group(3)):
            out.append((lane.group(1), m.group(1), float(lane.group(2))))
    return out


def _background_types(vtypes_path: Path) -> list[tuple[ET.Element, str | None]]:
    """The vTypes of the distribution "background" with their probability (None: the type's own)."""
    root = ET.parse(vtypes_path).getroot()
    types = {t.get("id"): t for t in root.iter("vType")}
    dist = next(d for d in root.iter("vTypeDistribution") if d.get("id") == "background")
    members = [(t, None) for t in dist.findall("vType")]
    if dist.get("vTypes"):
        probs = (dist.get("probabilities") or "").split()
        for k, tid in enumerate(dist.get("vTypes").split()):
            if tid in types:
                members.append((types[tid], probs[k] if k < len(probs) else None))
    return members


# SUMO's defaults for a passenger car where a vType gives no accel / decel (SUMO's vType docs)
_SUMO_DEFAULT = {"accel": 2.6, "decel": 4.5}
# heavy vehicles are power-limited: their 1.0-1.2 m/s² lie below what their loaded drive axles grip
# on snow, and less would leave KraussPS trucks standing on an 8 % climb (SUMO_NOTES); they keep
# their acceleration and brake more gently like everybody else
_HEAVY_CLASSES = ("truck", "trailer", "bus", "coach", "delivery_heavy")


def ego_type_id(ego_vtype: str, profile: dict) -> str:
    """The ego's vehicle type on a lap with a surface (its slipperiest surface's)."""
    return f"{ego_vtype}@{surface_key(min(profile['friction']), profile)}"


EIDM_SIGMAERROR_DEFAULT = 0.1  # SUMO's EIDM without a sigmaerror attribute (MSCFModel_EIDM)


def ego_vtype_line(vtypes_path: Path, ego_vtype: str, new_id: str, error_factor: float, *,
                   driver_factor: float = 1.0) -> str:
    """The ego's vType of `vtypes_path` as `new_id`, its EIDM driving error ``sigmaerror`` (an
    acceleration noise, m/s²) times `error_factor`. A type without one keeps SUMO's own unless a
    driver asks for another (`driver_factor` != 1): then it is EIDM's default 0.1 times the factor,
    and a type of another car-following model is refused (InputError: only EIDM has the error)."""
    root = ET.parse(vtypes_path).getroot()
    ego = next(t for t in root.iter("vType") if t.get("id") == ego_vtype)
    attrs = dict(ego.attrib)
    attrs["id"] = new_id
    if "sigmaerror" not in attrs and driver_factor != 1.0:
        if attrs.get("carFollowModel") != "EIDM":
            raise InputError(f"{vtypes_path}: vType {ego_vtype!r} has carFollowModel="
                             f"{attrs.get('carFollowModel', 'Krauss')!r}; expected EIDM for a driver's "
                             "driving_error_factor (EIDM's sigmaerror)")
        attrs["sigmaerror"] = str(EIDM_SIGMAERROR_DEFAULT)
    if "sigmaerror" in attrs:
        attrs["sigmaerror"] = f"{float(attrs['sigmaerror']) * error_factor:.4g}"
    return "    <vType " + " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items()) + "/>"


def driver_additional_xml(vtypes_path: Path, ego_vtype: str, error_factor: float) -> tuple[str, str]:
    """(additional file, ego type id) of a dry lap whose driver errs `error_factor` times the
    scenario ego's (`EgoStyle.driving_error_factor`)."""
    new_id = f"{ego_vtype}@error{error_factor:g}"
    return ("\n".join(['<?xml version="1.0" encoding="UTF-8"?>',
                       "<!-- the lap's driver: the ego's type with its driving error scaled "
                       "(pipeline.scenario.model.EgoStyle); written by evtorque -->", "<additional>",
                       ego_vtype_line(vtypes_path, ego_vtype, new_id, error_factor, driver_factor=error_factor),
                       "</additional>"]) + "\n", new_id)


def surface_additional_xml(vtypes_path: Path, profile: dict, by_edge: dict[str, float], default: float,
                           lanes: list[tuple[str, str, float]], ego_vtype: str = "ego",
                           error_factor: float = 1.0) -> str:
    """SUMO additional file of a lap with a surface: the background's vehicle types adapted to each
    slippery surface of the lap (``<type>@<surface>`` in a distribution ``background@<surface>``:
    acceleration and deceleration scaled), the ego's type for the lap and the lane speeds (a
    variable speed sign per speed: the posted limit times the speed factor, at most the cap, from
    t = 0).

    The ego's type (`ego_type_id`) is its own with EIDM's driving error ``sigmaerror`` (an
    acceleration noise, m/s²) scaled like the accelerations of the lap's slipperiest surface: a
    driver who accelerates gently errs in proportion, and EIDM with the dry error of 0.2 m/s² on
    an acceleration of 0.4 m/s² (ice) creeps at walking pace for minutes (measured on rwd_loop);
    a driver's own factor (`error_factor`, `EgoStyle.driving_error_factor`) multiplies it.
    Its acceleration and deceleration stay the dry type's: the run sets them for each road it
    is on (`pipeline.sumo.worker._HumanEgo.keep_accel`, from the dry values)."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             "<!-- the lap's road surface: background vehicle types adapted to it, lane speeds of its "
             "slippery stretches (pipeline.scenario.surface); written by evtorque -->", "<additional>"]
    fa = adaptation(min(profile["friction"]))[2]
    lines.append(ego_vtype_line(vtypes_path, ego_vtype, ego_type_id(ego_vtype, profile), fa * error_factor,
                                driver_factor=error_factor))
    members = _background_types(vtypes_path)
    for mu in sorted({m for m in profile["friction"] if m != DRY}):
        key = surface_key(mu, profile)
        _, _, fa, fd = adaptation(mu)
        lines.append(f'    <vTypeDistribution id="background@{key}">')
        for vt, prob in members:
            attrs = dict(vt.attrib)
            attrs["id"] = f"{vt.get('id')}@{key}"
            heavy = attrs.get("vClass") in _HEAVY_CLASSES or attrs.get("carFollowModel") == "KraussPS"
            for name, factor in (("accel", 1.0 if heavy else fa), ("decel", fd)):
                base = float(attrs.get(name, _SUMO_DEFAULT[name]))
                attrs[name] = f"{base * factor:.4g}"
            if prob is not None:
                attrs["probability"] = prob
            text = " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items())
            lines.append(f"        <vType {text}/>")
        lines.append("    </vTypeDistribution>")
    by_speed: dict[float, list[str]] = {}
    for lane_id, edge_id, speed in lanes:
        mu = by_edge.get(edge_id, default)
        if mu == DRY:
            continue
        factor, cap_kmh, _, _ = adaptation(mu)
        new = round(min(speed * factor, cap_kmh / 3.6), 3)
        if new < speed:
            by_speed.setdefault(new, []).append(lane_id)
    for k, (speed, ids) in enumerate(sorted(by_speed.items())):
        lines.append(f'    <variableSpeedSign id="surface_speed_{k}" lanes={quoteattr(" ".join(ids))}>')
        lines.append(f'        <step time="0" speed="{speed:g}"/>')
        lines.append("    </variableSpeedSign>")
    return "\n".join(lines + ["</additional>"]) + "\n"


def worker_surface(profile: dict, vehicle, distributions: dict[float, str]) -> dict:
    """The SUMO worker's view of a lap's surface (plain data): the step profile along the route, the
    adaptation at each of its frictions, the car's grip, the background distribution per friction."""
    mus = sorted(set(profile["friction"]))
    return {"distance_m": list(profile["distance_m"]), "friction": list(profile["friction"]),
            "adapt": {repr(m): adaptation(m) for m in mus}, "grip": grip_coefficients(vehicle),
            "distributions": {repr(m): name for m, name in distributions.items()}}


# ---- one lap's surface, ready for SUMO ---------------------------------------------------------
@dataclass(frozen=True)
class LapSurface:
    """A lap's surface as the run needs it: the plan, its profile along the route, the network
    with its lanes' friction, the additional file (adapted vehicle types, lane speeds) and the
    SUMO worker's view (`worker_surface`)."""

    plan: SurfacePlan
    profile: dict
    net_text: str
    additional_text: str
    worker: dict

    def summary(self) -> dict:
        return {"plan": self.plan.as_dict(), "profile": self.profile}


ADDITIONAL_FILE = "surface.add.xml"


def lap_surface(built, vehicle, plan: SurfacePlan | None = None) -> LapSurface | None:
    """The surface of one lap of `built` (its scenario's own, or `plan`: `--surface`) for the car
    `vehicle`; None for a dry lap. InputError for a stretch off the route or a climb the car cannot
    make on its surface (`check_climbs`)."""
    info = built.route_info()
    scenario = built.scenario
    where = str(scenario.sources.get("surface") or scenario.directory / "scenario.toml")
    if plan is None:
        plan = scenario.surface
        profile = (info.get("surface") or {}).get("profile") or surface_profile(plan, info, where)
    else:
        where = plan.source
        profile = surface_profile(plan, info, where)
    if profile_is_dry(profile):
        return None
    check_climbs(profile, info, vehicle, f"{scenario.name} with surface {plan.lap!r} ({where})")
    by_edge = edge_friction(profile, info)
    net_text = _friction_net_text(built, by_edge, plan.lap_friction)
    distributions = {mu: f"background@{surface_key(mu, profile)}" for mu in set(profile["friction"]) if mu != DRY}
    additional = surface_additional_xml(scenario.sources["vtypes"], profile, by_edge, plan.lap_friction,
                                        net_lanes(net_text), scenario.ego_vtype,
                                        error_factor=scenario.ego_style.driving_error_factor)
    worker = {**worker_surface(profile, vehicle, distributions), "ego_vtype": ego_type_id(scenario.ego_vtype, profile)}
    return LapSurface(plan, profile, net_text, additional, worker)


def _friction_net_text(built, by_edge: dict[str, float], default: float) -> str:
    """The built network with this lap's lane friction: netconvert's edge patch over the build's
    dry network (`pipeline.sumo.netconvert.patch_friction`), in a temporary folder."""
    import tempfile

    from evtorque.pipeline.sumo.netconvert import DRY_NET_STEM, patch_friction

    dry = built.net_path.with_name(f"{DRY_NET_STEM}.net.xml")
    base = dry if dry.is_file() else built.net_path
    with tempfile.TemporaryDirectory(prefix="evtorque-friction-") as tmp:
        return patch_friction(base, Path(tmp), by_edge, default, built.scenario.directory / "scenario.toml").read_text()
