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

# Columns that carry the motor moment in another form. A model of one of them given another as an
# input is handed its answer (`evtorque train --inputs ... torque_demand_nm` fits 100 %), so train
# refuses that (pipeline.jobs.identify.check_channels). torque_demand_nm is the VCU's request: the
# motor follows it with a first-order lag of 0.03 s (leaf_2011 motor_time_constant_s), so at 0.1 s
# samples torque_nm is torque_demand_nm of the same row within a few percent, held to the envelope.
# The request is no input a test bench or an FMU's user has either: it is what the model predicts.
MOMENT_COLUMNS = {
    "torque_nm": "the motor moment itself",
    "torque_demand_nm": "the VCU's request, which the motor follows within 0.03 s",
    "battery_power_w": "the battery's power: the moment times the motor speed, over the efficiencies",
    "soc_pct": "the battery's charge, whose change from one sample to the next is that power",
    "wheel_slip_pct": "the driven tyres' slip, which the moment's wheel force makes",
}

# What made each row of a batch's datasets/ (pipeline.batch.jobs.publish_dataset): written into
# every file as real columns, so every reader (pandas, pyarrow with or without partitioning,
# polars, DuckDB, dask) reads them with the file's own types; the folders only mirror them.
PROVENANCE_COLUMNS = {  # name: Arrow type name, meaning
    "source": ("string", "scenario or cycle that made the row"),
    "seed": ("int64", "seed of the run"),
    "vehicle": ("string", "vehicle parameter set (its name)"),
    "regen": ("bool", "regenerative braking on"),
    "job": ("string", "the batch file's [[job]] entry"),
}


def field_metadata(names) -> dict[str, dict[str, str]]:
    """Arrow field metadata of the contract's columns among `names`: ``unit`` (SI, ``1`` for a
    ratio; none for text and true/false columns) and ``description``, from `DATASET_COLUMNS` and
    `PROVENANCE_COLUMNS`; other names get none."""
    out = {}
    for name in names:
        if name in DATASET_COLUMNS:
            unit, sep, meaning = DATASET_COLUMNS[name].partition(", ")
            if not sep:  # "urban / suburban / highway / cycle": text, no unit
                unit, meaning = "", DATASET_COLUMNS[name]
            out[name] = ({"unit": unit} if unit and unit != "bool" else {}) | {"description": meaning}
        elif name in PROVENANCE_COLUMNS:
            out[name] = {"description": PROVENANCE_COLUMNS[name][1]}
    return out
