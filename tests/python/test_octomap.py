"""Planning on a flight's OctoMap (map.bt) from Python, against the command line on the same file,
from the flight's start to the goal it reached."""
import numpy as np
import pytest

import riskplan
from conftest import cli_cost


def endpoints(flight):
    log = riskplan.read_flight_log(flight / "flight.log")
    state = log["state"]
    start = [state[k][0] for k in ("x_m", "y_m", "z_m")]
    events = log["goal_event"]
    reached = [i for i, o in enumerate(events["outcome"]) if o == "reached"]
    assert reached, "the flight reached no goal"
    goal_index = events["goal"][reached[0]]
    goals = log["goal"]
    row = int(np.nonzero(goals["goal"] == goal_index)[0][0])
    goal = [goals[k][row] for k in ("x_m", "y_m", "z_m")]
    return start, goal


@pytest.mark.parametrize("cost", ["distance", "reference"])
def test_plan_on_a_flights_map_matches_the_command_line(cli, flight, cost):
    start, goal = endpoints(flight)
    bt = flight / "map.bt"
    m = riskplan.Map.load(str(bt), include_points=[start, goal])
    assert m.description.startswith("octomap .bt")
    path, s = riskplan.plan(m, start, goal, units="m", cost=cost)
    assert s.solved
    assert tuple(path[0]) == m.cell_of(start) and tuple(path[-1]) == m.cell_of(goal)
    assert np.all(m.risk()[tuple(path.T)] <= (0.5 if cost == "distance" else 0.2) + 1e-6)
    fmt = lambda p: ",".join(repr(float(v)) for v in p)
    assert s.cost == pytest.approx(
        cli_cost(cli, "--map", bt, "--start-m", fmt(start), "--goal-m", fmt(goal), "--cost", cost),
        rel=1e-5)
