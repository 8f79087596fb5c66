"""The dataset's column contract (SPEC.md "Dataset contract"): names, units, categories."""

DATASET_COLUMNS = {  # name: unit, meaning (SPEC.md "Dataset contract")
    "t_s": "s, time from run start",
    "vx_mps": "m/s, vehicle speed V_x (BEV model)",
    "pedal_pct": "%, accelerator pedal S_D",
    "brake_pct": "%, brake pedal",
    "omega_radps": "rad/s, motor angular speed",
    "torque_nm": "Nm, motor moment M_e (achieved)",
    "torque_demand_nm": "Nm, VCU torque request before motor dynamics",
    "v_target_mps": "m/s, speed the driver tracks",
    "grade_pct": "%, road grade at the vehicle's own position",
    "elevation_m": "m, elevation at the vehicle's own position",
    "distance_m": "m, distance travelled by the BEV",
    "speed_limit_mps": "m/s, posted limit (NaN for drive cycles)",
    "road_class": "urban / suburban / highway / cycle",
    "soc_pct": "%, battery state of charge",
    "battery_power_w": "W, battery power (positive: discharge)",
    "road_friction": "1, peak tyre-road friction under the driven axle (the tyre's on dry asphalt: 1.0)",
    "wheel_slip_pct": "%, longitudinal slip of the driven axle's tyres",
    "tcs_active": "bool, traction control limiting the motor moment",
}
ROAD_CLASS_CATEGORIES = ["urban", "suburban", "highway", "cycle"]
