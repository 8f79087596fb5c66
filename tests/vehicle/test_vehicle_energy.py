"""Energy balance over a hilly trace with stops: battery energy = wheel work + losses +
potential energy change, computed from the output columns by hand."""

import numpy as np
import pytest
from tests.vehicle.vehicle_hand_calc import G, aero_n, equivalent_mass_kg, wheel_radius_m

from evtorque import vehicle
from evtorque.vehicle.simulate import ENERGY_TERMS, simulate_drive_energy
from evtorque.vehicle.synthetic import synthetic_route, synthetic_speed_trace

DT = 0.1


@pytest.fixture(scope="module")
def drive():
    t, v_target = synthetic_speed_trace(1500.0, dt_s=DT, seed=3)
    return t, v_target, synthetic_route(60000.0, seed=3)


def _trapezoid(y):
    return float(np.sum(0.5 * (y[1:] + y[:-1])) * DT)


def _terms_from_columns(p, cols):
    """Every energy term recomputed from the sampled columns with textbook formulas, J."""
    v, torque, omega = cols["vx_mps"], cols["torque_nm"], cols["omega_radps"]
    theta = np.arctan(cols["grade_pct"] / 100.0)
    r, i, eta = wheel_radius_m(p), p.gear_ratio, p.gear_efficiency
    mech = torque * omega
    loss = (p.motor_loss_torque2_w_per_nm2 * torque**2 + p.motor_loss_speed_w_per_radps * omega
            + p.motor_loss_speed2_w_per_radps2 * omega**2 + p.motor_loss_const_w)
    shaft = np.where(torque >= 0.0, eta * mech, mech / eta)
    wheel_force = np.where(torque >= 0.0, torque * i * eta / r, torque * i / (eta * r))
    return {
        "kinetic": 0.5 * equivalent_mass_kg(p) * (v[-1] ** 2 - v[0] ** 2),
        "potential": p.mass_kg * G * (cols["elevation_m"][-1] - cols["elevation_m"][0]),
        "aero": _trapezoid(aero_n(p, v) * v),
        "rolling": _trapezoid(p.mass_kg * G * p.rolling_resist_coef * np.cos(theta) * v),
        "brake": _trapezoid(cols["brake_pct"] / 100.0 * p.mass_kg * p.brake_decel_max_mps2 * v),
        "motor_loss": _trapezoid(loss),
        "gear_loss": _trapezoid(mech - shaft),
        "slip_loss": _trapezoid(shaft - wheel_force * v),
        "aux": p.aux_power_w * (cols["t_s"][-1] - cols["t_s"][0]),
    }


def test_battery_energy_equals_wheel_work_losses_and_potential_energy(leaf, drive):
    t, v_target, route = drive
    cols, ledger = simulate_drive_energy(t, v_target, route, vehicle=leaf)
    battery_j = float(np.sum(cols["battery_power_w"][:-1]) * DT)  # each row's power holds for a step
    terms = _terms_from_columns(leaf, cols)
    assert terms["potential"] < -1e5 or terms["potential"] > 1e5  # the trace does change elevation
    assert terms["brake"] > 1e5 and terms["slip_loss"] > 0.0
    assert sum(terms.values()) == pytest.approx(battery_j, rel=0.005)
    # the kernel's own ledger agrees term by term with the hand calculation
    for name in ("kinetic", "potential", "aero", "rolling", "brake", "motor_loss", "gear_loss"):
        assert ledger[f"{name}_j"] == pytest.approx(terms[name], rel=0.01, abs=2e3), name


def test_regen_balance_with_blended_friction_brakes(leaf, drive):
    t, v_target, route = drive
    cols, ledger = simulate_drive_energy(t, v_target, route, vehicle=leaf, regen=True)
    battery_j = float(np.sum(cols["battery_power_w"][:-1]) * DT)
    terms = _terms_from_columns(leaf, cols)
    terms["brake"] = ledger["brake_j"]  # friction share after blending is not a column
    assert sum(terms.values()) == pytest.approx(battery_j, rel=0.005)
    plain = simulate_drive_energy(t, v_target, route, vehicle=leaf)[1]
    assert ledger["terminal_j"] < 0.85 * plain["terminal_j"]  # regen saves energy
    assert ledger["brake_j"] < 0.5 * plain["brake_j"]


@pytest.mark.parametrize("regen", [False, True])
def test_ledger_terms_against_hand_calculations(leaf, drive, regen):
    """Each ledger term against an independent calculation from the route and the output columns.

    (The ledger's sums, chemical = battery_loss + terminal and so on, hold by construction and
    are not tested: they cannot fail.)
    """
    t, v_target, route = drive
    cols, e = simulate_drive_energy(t, v_target, route, vehicle=leaf, regen=regen)
    assert set(e) == set(ENERGY_TERMS)
    v, soc, power = cols["vx_mps"], cols["soc_pct"], cols["battery_power_w"]
    meq = equivalent_mass_kg(leaf)
    # potential = m g dh from the route's elevation profile (the kernel integrates m g sin(theta)
    # over distance with the grade profile; on the 10 m grid of hills >= 600 m long the two
    # differ by well under 0.2 %; measured 4e-5)
    dh = float(route.elevation_at(cols["distance_m"][-1]) - route.elevation_at(0.0))
    assert abs(dh) > 50.0  # the trace does climb or descend
    assert e["potential_j"] == pytest.approx(leaf.mass_kg * G * dh, rel=2e-3)
    # kinetic = 1/2 m_eq (v_end^2 - v_start^2); the ledger runs one internal step past the last
    # sample: m_eq v a h < 1 kJ at most
    assert e["kinetic_j"] == pytest.approx(0.5 * meq * (v[-1] ** 2 - v[0] ** 2), abs=1e3)
    # aero = integral of 1/2 rho c_d A v^3 dt (trapezoid over the samples against the kernel's
    # sub-step midpoints: 1e-4 is ample for a smooth speed; measured 6e-7)
    assert e["aero_j"] == pytest.approx(_trapezoid(aero_n(leaf, v) * v), rel=1e-4)
    # chemical = sum OCV(SOC) I dt with I solving OCV I - R I^2 = P from the sampled power; each
    # row holds the first of ten sub-steps, so 1e-3 (measured 4e-5 with regen, 1e-6 without)
    ocv = leaf.battery_cells_series * np.interp(soc, leaf.battery_ocv_soc_pct, leaf.battery_ocv_cell_v)
    r = leaf.battery_resistance_ohm
    current = 2.0 * power / (ocv + np.sqrt(ocv**2 - 4.0 * r * power))
    assert e["chemical_j"] == pytest.approx(float(np.sum((ocv * current)[:-1]) * DT), rel=1e-3)
    assert e["battery_loss_j"] == pytest.approx(float(np.sum((current**2 * r)[:-1]) * DT), rel=1e-3)
    # aux over the run: the last sample's internal step (0.01 s) counts too
    assert e["aux_j"] == pytest.approx(leaf.aux_power_w * (t[-1] - t[0] + 0.01), rel=1e-9)
    for name in ("battery_loss_j", "motor_loss_j", "gear_loss_j", "slip_loss_j", "aero_j", "rolling_j", "brake_j"):
        assert e[name] >= 0.0, name
    # charge drawn x open-circuit voltage = chemical energy (SOC in %, capacity in Ah); the OCV
    # at the mean SOC stands for its average over the run, 1 %
    charge_as = (soc[0] - soc[-1]) / 100.0 * leaf.battery_capacity_ah * 3600.0
    ocv_mid = np.interp(0.5 * (soc[0] + soc[-1]), leaf.battery_ocv_soc_pct, leaf.battery_ocv_cell_v)
    assert charge_as * ocv_mid * leaf.battery_cells_series == pytest.approx(e["chemical_j"], rel=0.01)


def test_finer_internal_step_gives_the_same_trace(leaf, drive):
    t, v_target, route = drive
    coarse = vehicle.simulate_drive(t[:3000], v_target[:3000], route, vehicle=leaf, internal_step_s=0.01)
    fine = vehicle.simulate_drive(t[:3000], v_target[:3000], route, vehicle=leaf, internal_step_s=0.0025)
    assert np.sqrt(np.mean((coarse["vx_mps"] - fine["vx_mps"]) ** 2)) < 0.02
    assert np.sqrt(np.mean((coarse["torque_nm"] - fine["torque_nm"]) ** 2)) < 2.0
    assert fine["distance_m"][-1] == pytest.approx(coarse["distance_m"][-1], rel=1e-3)
