"""The numba kernel is cached on disk: a fresh interpreter loads it instead of compiling."""

import json
import os
import subprocess
import sys
from pathlib import Path

from evtorque import vehicle

_PROBE = """
import json, numpy as np
from evtorque import vehicle
import evtorque.vehicle._kernel as _kernel
p = vehicle.load_vehicle_params()
t = np.arange(20) * 0.1
vehicle.simulate_drive(t, np.full(20, 5.0), vehicle=p)
stats = _kernel.run.stats
print(json.dumps({"hits": sum(stats.cache_hits.values()), "misses": sum(stats.cache_misses.values()),
                  "path": str(stats.cache_path), "file": vehicle.__file__}))
"""


def _probe(tmp_path):
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    # run from a neutral directory, with this checkout's package first on the path: the editable
    # install may point at another worktree, whose kernel is not the one under test
    root = str(Path(vehicle.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([root] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    done = subprocess.run([sys.executable, "-c", _PROBE], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=300, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_a_fresh_interpreter_loads_the_cached_kernel(tmp_path):
    _probe(tmp_path)  # compiles and writes the cache if this checkout has none yet
    second = _probe(tmp_path)
    assert second["hits"] >= 1 and second["misses"] == 0, second
    assert Path(second["file"]).resolve() == Path(vehicle.__file__).resolve()
