"""Calibration of the BEV model to measured logs of one car: pure numerics on arrays.

``segments`` holds the record a log segment is given as; ``pedal_map`` fits the VCU (the pedal
map over pedal and speed with its lift-off regeneration, the pedal delay and the torque path's
filters) from the logs' pedal, speed and torque; ``road_load`` fits mass, rolling resistance and
drag from the logs' own driving; ``losses`` fits the motor and inverter losses and the
auxiliary load from the measured battery power. Each returns the fitted values with their
uncertainty (jackknife over the logs) and the figures that show the fit.
"""

from evtorque.vehicle.calibration.segments import LogSegment

__all__ = ["LogSegment"]
