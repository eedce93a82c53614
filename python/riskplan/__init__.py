"""riskplan from Python: risk-aware path planning on occupancy grids and OctoMaps.

    import numpy as np, riskplan
    grid = np.zeros((40, 30)); grid[10:30, 15] = 1          # indexed [x, y], 1 = occupied
    m = riskplan.Map.from_occupancy(grid)
    path, summary = riskplan.plan(m, (2, 2), (35, 25), planner="astar")
    print(summary.cost, summary.breakdown["distance_cost"])

Maps come from numpy arrays (`Map.from_occupancy`, `Map.from_risk`) or files (`Map.load`: MovingAI,
.voxmap, OctoMap .bt / .ot, worlds). `plan` runs one static query with any planner of
`planner_names()`; `IncrementalPlanner` repairs its path after `update(changed_cells)`.
`read_experiment_csv` and `read_flight_log` read the CLI's results. Invalid input raises
ValueError with the message the `riskplan` command line prints. Searches release the GIL.
"""
from dataclasses import dataclass, field
from typing import Any, Dict, List

import numpy as np

from . import _core
from ._results import Table, read_experiment_csv, read_flight_log

Map = _core.Map

__all__ = [
    "Map", "plan", "Summary", "IncrementalPlanner", "planner_names",
    "incremental_planner_names", "read_experiment_csv", "read_flight_log", "Table",
]


def planner_names() -> List[str]:
    """The static planners (`riskplan plan --planner`)."""
    return list(_core._planner_names())


def incremental_planner_names() -> List[str]:
    """The replanning searches of IncrementalPlanner."""
    return list(_core._incremental_planner_names())


@dataclass
class Summary:
    """What a search returned (planners/search_summary.h).

    status: "solved", "no-path", "budget-exhausted", "time-limit", ...; quality: "exact",
    "bounded", "heuristic" or "none". cost is the objective value; breakdown splits it
    (horizontal_meters, up_meters, down_meters, distance_cost, turn_cost, expected_failures,
    failure_probability, risk_cost, total). path holds the cells (N, 3), path_m their centres
    in metres. time_in_seconds is the search's own time."""
    status: str
    message: str
    quality: str
    suboptimality_bound: float
    cost: float
    breakdown: Dict[str, float]
    expansions: int
    generated: int
    heap_pushes: int
    heap_pops: int
    reopened: int
    heap_updates: int
    key_updates: int
    rhs_updates: int
    changed_cells: int
    reinitialized: bool
    note: str
    time_in_seconds: float
    stages: List[Dict[str, Any]]
    path: np.ndarray = field(repr=False)
    path_m: np.ndarray = field(repr=False)
    report: str = field(repr=False)

    @property
    def solved(self) -> bool:
        return self.status == "solved"


def _units(units: str) -> bool:
    if units not in ("cells", "m"):
        raise ValueError(f"units must be 'cells' or 'm', not {units!r}")
    return units == "m"


def plan(map, start, goal, planner="astar", cost="distance", risk="occupancy", *, graph="auto",
         connectivity=26, alpha=1.0, risk_heuristic=False, max_expansions=0, max_time=0.0,
         units="cells"):
    """Plans one query; returns (path, summary): path is an (N, 3) array of cells (x, y, z).

    start, goal: cells (integers) or, with units="m", points in metres in the map's frame.
    planner: one of planner_names(). cost: "distance" or "reference", or a dict
    {"preset": name, "risk_weight": 100, ...} overriding single fields. risk: "occupancy" or a
    dict {"preset": name, "neighbour_risk": 0.1, "height_prior": "thesis", ...}. graph: "auto"
    (2d for one-layer maps, else cell), "2d", "cell" or "pose". A path that is not found is a
    summary with its status (no exception); invalid options, start or goal raise ValueError."""
    d = _core._plan(map, start, goal, _units(units), planner, graph, connectivity, cost, risk,
                    alpha, risk_heuristic, max_expansions, max_time)
    s = Summary(**d)
    return s.path, s


class IncrementalPlanner:
    """A replanning search (default D* Lite) on its own copy of `map`.

        p = IncrementalPlanner(m, start, goal)
        path, s = p.replan()
        p.update([(5, 7, 0), (5, 8, 0)], occupancy=1.0)      # cells became occupied
        path, s = p.replan(start=path[3])                     # moved on, then repaired

    replan() continues the previous search (Summary.changed_cells, expansions show the repair)."""

    def __init__(self, map, start, goal, planner="dstar-lite", cost="distance",
                 risk="occupancy", *, graph="auto", connectivity=26, max_expansions=0,
                 max_time=0.0, units="cells"):
        self._units = units
        self._p = _core._IncrementalPlanner(map, start, goal, _units(units), planner, graph,
                                            connectivity, cost, risk, max_expansions, max_time)

    def update(self, changed_cells, occupancy=1.0) -> int:
        """Sets the occupancy of changed_cells ((N, 3) or (N, 2) cells) to `occupancy` (one value
        or one per cell); returns how many cells' risk changed."""
        cells = np.asarray(changed_cells, dtype=np.int64)
        if cells.ndim == 1:
            cells = cells.reshape(1, -1)
        return self._p.update(cells, np.atleast_1d(np.asarray(occupancy, dtype=np.float64)))

    def replan(self, start=None):
        """Solves again, from `start` when given (the vehicle moved); returns (path, summary)."""
        s = Summary(**self._p.replan(start, _units(self._units)))
        return s.path, s

    @property
    def map(self):
        """A copy of the planner's map with every update applied."""
        return self._p.map
