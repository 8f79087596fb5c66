"""Dataset figures (PNG): the paper's Figure 5 time series and Figure 6 V_x against omega."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from evtorque.vehicle.constants import KMH_PER_MPS


def dataset_figures(df: pd.DataFrame, out_dir: Path, *, title: str) -> list[str]:
    """Write timeseries.png (Fig. 5) and vx_omega.png (Fig. 6); returns the file names."""
    from evtorque.pipeline.figures import agg_figure

    t = df["t_s"].to_numpy()
    fig = agg_figure(figsize=(11, 9))
    axes = fig.subplots(4, 1, sharex=True)
    axes[0].plot(t, df["v_target_mps"] * KMH_PER_MPS, color="0.6", lw=0.8, label="target")
    axes[0].plot(t, df["vx_mps"] * KMH_PER_MPS, color="C0", lw=0.8, label="V_x")
    axes[0].set_ylabel("speed (km/h)")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[1].plot(t, df["pedal_pct"], color="C1", lw=0.6, label="accelerator S_D")
    axes[1].plot(t, -df["brake_pct"], color="C3", lw=0.6, label="brake (negative)")
    axes[1].set_ylabel("pedal (%)")
    axes[1].legend(loc="upper right", fontsize=8)
    axes[2].plot(t, df["omega_radps"], color="C2", lw=0.6)
    axes[2].set_ylabel("ω (rad/s)")
    axes[3].plot(t, df["torque_nm"], color="C4", lw=0.6)
    axes[3].set_ylabel("M_e (Nm)")
    axes[3].set_xlabel("time (s)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(f"{title}: speed, pedal, motor speed and moment")
    fig.tight_layout()
    fig.savefig(out_dir / "timeseries.png", dpi=110)

    fig = agg_figure(figsize=(6.5, 5))
    ax = fig.subplots()
    sc = ax.scatter(df["vx_mps"] * KMH_PER_MPS, df["omega_radps"], c=df["torque_nm"], s=1.5, cmap="viridis",
                    rasterized=True)
    v = np.linspace(0.0, float(df["vx_mps"].max()) * KMH_PER_MPS, 50)
    moving = df["vx_mps"] > 1.0
    if moving.any():
        ratio = float(np.median(df.loc[moving, "omega_radps"] / df.loc[moving, "vx_mps"]))
        ax.plot(v, v / KMH_PER_MPS * ratio, color="k", lw=0.8, ls="--", label="no slip")
        ax.legend(loc="upper left", fontsize=8)
    fig.colorbar(sc, ax=ax, label="M_e (Nm)")
    ax.set_xlabel("V_x (km/h)")
    ax.set_ylabel("ω (rad/s)")
    ax.set_title(f"{title}: V_x against ω (tyre slip under traction)")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out_dir / "vx_omega.png", dpi=110)
    return ["timeseries.png", "vx_omega.png"]
