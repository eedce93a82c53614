"""IncrementalPlanner: after any sequence of map changes a repaired search equals a fresh one on
the changed map (design.md: D* Lite after any sequence of changes must match a fresh search)."""
import numpy as np
import pytest

import riskplan


def fresh_cost(map, start, goal, cost="distance", graph="auto"):
    _, s = riskplan.plan(map, start, goal, planner="dijkstra", cost=cost, graph=graph)
    return s


@pytest.mark.parametrize("planner", riskplan.incremental_planner_names())
def test_replan_after_changes_matches_a_fresh_search_2d(planner):
    rng = np.random.default_rng(7)
    grid = rng.random((40, 32)) < 0.15
    grid[0, 0] = grid[39, 31] = False
    m = riskplan.Map.from_occupancy(grid)
    start, goal = (0, 0), (39, 31)
    p = riskplan.IncrementalPlanner(m, start, goal, planner=planner)
    path, s = p.replan()
    assert s.solved
    assert s.cost == pytest.approx(fresh_cost(m, start, goal).cost, rel=1e-9)
    for step in range(6):
        # Block a few cells on the current path (not the start or goal), free a few others.
        interior = path[1:-1]
        blocked = interior[rng.choice(len(interior), size=min(3, len(interior)), replace=False)]
        freed = rng.integers(0, [40, 32], size=(4, 2))
        p.update(blocked, occupancy=1.0)
        p.update(freed, occupancy=0.0)
        start = tuple(path[min(2, len(path) - 1)][:2])
        path, s = p.replan(start=start)
        want = fresh_cost(p.map, start, goal)
        assert s.status == want.status, step
        if want.solved:
            assert s.cost == pytest.approx(want.cost, rel=1e-9), (planner, step)
            assert tuple(path[0][:2]) == start and tuple(path[-1][:2]) == goal
        else:
            break


def test_dstar_lite_repairs_a_pose_graph_with_turn_costs():
    rng = np.random.default_rng(3)
    occ = (rng.random((12, 10, 4)) < 0.1).astype(float)
    occ[0, 0, 0] = occ[11, 9, 3] = 0
    m = riskplan.Map.from_occupancy(occ)
    cost = {"preset": "reference", "risk_weight": 5.0}
    p = riskplan.IncrementalPlanner(m, (0, 0, 0), (11, 9, 3), cost=cost, graph="pose")
    path, s = p.replan()
    assert s.cost == pytest.approx(fresh_cost(m, (0, 0, 0), (11, 9, 3), cost, "pose").cost,
                                   rel=1e-9)
    changed = p.update(path[2:5], occupancy=0.3)
    assert changed >= 3
    path, s2 = p.replan()
    assert s2.changed_cells >= 3
    assert s2.cost == pytest.approx(
        fresh_cost(p.map, (0, 0, 0), (11, 9, 3), cost, "pose").cost, rel=1e-9)
    assert s2.cost >= s.cost - 1e-9


def test_updates_are_checked():
    m = riskplan.Map.from_occupancy(np.zeros((5, 5)))
    p = riskplan.IncrementalPlanner(m, (0, 0), (4, 4))
    with pytest.raises(ValueError, match=r"changed_cells\[0\] = \(9, 0, 0\) is outside the map"):
        p.update([(9, 0)], occupancy=1.0)
    with pytest.raises(ValueError, match=r"occupancy\[0\] = nan is not a probability"):
        p.update([(1, 1)], occupancy=float("nan"))
    with pytest.raises(ValueError, match="unknown incremental planner 'lpa'"):
        riskplan.IncrementalPlanner(m, (0, 0), (4, 4), planner="lpa")
