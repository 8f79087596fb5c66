"""Hand calculations for the vehicle tests, written out from the parameter fields.

Deliberately independent of ``vehicle.physics``: each formula is typed again from the textbook
form, so a test compares the model against the physics, not against itself.
"""

import numpy as np

G = 9.80665


def aero_n(p, v):
    """Aerodynamic drag 0.5 rho Cd A v^2, N."""
    return 0.5 * p.air_density_kg_per_m3 * p.drag_coef * p.frontal_area_m2 * np.asarray(v, dtype=float) ** 2


def road_load_n(p, v, grade_pct):
    """Aero + rolling m g Crr cos(theta) + grade m g sin(theta), N."""
    theta = np.arctan(np.asarray(grade_pct, dtype=float) / 100.0)
    return aero_n(p, v) + p.mass_kg * G * (p.rolling_resist_coef * np.cos(theta) + np.sin(theta))


def wheel_radius_m(p):
    """Rolling radius from the ISO tyre size, m."""
    unloaded = p.rim_diameter_in * 0.0254 / 2 + p.tyre_width_mm / 1000 * p.tyre_aspect_pct / 100
    return unloaded * p.rolling_radius_factor


def equivalent_mass_kg(p):
    """Mass plus rotor (through the gear) and four wheels over r^2, kg."""
    inertia = p.motor_rotor_inertia_kg_m2 * p.gear_ratio**2 + 4 * p.wheel_inertia_kg_m2
    return p.mass_kg + inertia / wheel_radius_m(p) ** 2


def envelope_nm(p, omega):
    """min(T_peak, P_max / omega), zero above the maximum motor speed, Nm."""
    w = np.abs(np.asarray(omega, dtype=float))
    with np.errstate(divide="ignore"):
        t = np.minimum(p.motor_torque_peak_nm, p.motor_power_max_w / w)
    return np.where(w > p.motor_speed_max_rpm * np.pi / 30, 0.0, t)


def motor_torque_for_road_load(p, v, grade_pct):
    """Motor torque holding speed v on a grade: F r / (i eta), Nm."""
    return road_load_n(p, v, grade_pct) * wheel_radius_m(p) / (p.gear_ratio * p.gear_efficiency)


def fit_pct(y, y_hat):
    """MATLAB-style NRMSE fit, %."""
    return 100.0 * (1.0 - np.linalg.norm(y - y_hat) / np.linalg.norm(y - np.mean(y)))


def launch_accel_limit_mps2(p, mu, grade_pct=0.0):
    """Highest acceleration of a launch held by traction control on a road of peak friction mu.

    The driven tyres give u mu Fz (u: the controller's share, vcu_tcs_friction_use), Fz the
    driven axle's load with the load transfer: Fz = m g (s cos - h/L sin) - m a h/L for a
    front-driven car (s: its static share); the tyre force moves the car and the non-driven
    wheels (the motor turns its own rotor and the driven wheels):
    (m + J_nd / r^2) a = u mu Fz - m g (Crr cos + sin), solved for a.
    """
    theta = np.arctan(grade_pct / 100.0)
    s = p.front_axle_share if p.driven_axle == "front" else 1.0 - p.front_axle_share
    t = p.cg_height_m / p.wheelbase_m * (-1.0 if p.driven_axle == "front" else 1.0)
    u = p.vcu_tcs_friction_use
    m_nd = p.mass_kg + 2 * p.wheel_inertia_kg_m2 / wheel_radius_m(p) ** 2
    num = u * mu * p.mass_kg * G * (s * np.cos(theta) + t * np.sin(theta)) \
        - p.mass_kg * G * (p.rolling_resist_coef * np.cos(theta) + np.sin(theta))
    return num / (m_nd - u * mu * p.mass_kg * t)


def driven_axle_load_n(p, grade_pct, accel_mps2=0.0):
    """Static share of the weight plus the load transfer of grade and acceleration, N."""
    theta = np.arctan(grade_pct / 100.0)
    s = p.front_axle_share if p.driven_axle == "front" else 1.0 - p.front_axle_share
    sign = -1.0 if p.driven_axle == "front" else 1.0
    return p.mass_kg * G * s * np.cos(theta) + sign * p.mass_kg * (accel_mps2 + G * np.sin(theta)) \
        * p.cg_height_m / p.wheelbase_m


def tyre_slip_for_force(p, fx_n, fz_n, mu):
    """Slip of the Pacejka curve Fx = D sin(C atan(B s)), D = mu Fz, B C D = K Fz (K the slip
    stiffness per unit load, which the road does not change): s = tan(asin(Fx / D) / C) / B."""
    c = p.tyre_shape_coef
    b = p.tyre_slip_stiffness_coef / (c * mu)
    return np.tan(np.arcsin(fx_n / (mu * fz_n)) / c) / b
