"""The built-in scenarios: package data (evtorque.sumo_scenarios), one folder each."""
