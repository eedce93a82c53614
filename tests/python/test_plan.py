"""riskplan.plan against independent results: the MovingAI optimal costs, a Dijkstra written here,
and the riskplan command line on the same map files."""
import heapq
import math
import threading
import time

import numpy as np
import pytest

import riskplan
from conftest import cli_cost, cli_error, run_cli

SQRT2 = math.sqrt(2.0)


def dijkstra_8(occupied, start, goal):
    """Shortest 8-connected path cost on a 2-D grid [x, y]; a diagonal needs both side cells free
    (the MovingAI rule, design.md section 2). math.inf when there is none."""
    nx, ny = occupied.shape
    dist = {start: 0.0}
    heap = [(0.0, start)]
    while heap:
        d, (x, y) = heapq.heappop(heap)
        if (x, y) == goal:
            return d
        if d > dist[(x, y)]:
            continue
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                if dx == dy == 0:
                    continue
                u, v = x + dx, y + dy
                if not (0 <= u < nx and 0 <= v < ny) or occupied[u, v]:
                    continue
                if dx and dy and (occupied[x + dx, y] or occupied[x, y + dy]):
                    continue
                nd = d + (SQRT2 if dx and dy else 1.0)
                if nd < dist.get((u, v), math.inf):
                    dist[(u, v)] = nd
                    heapq.heappush(heap, (nd, (u, v)))
    return math.inf


def random_grid(seed, nx=30, ny=24, density=0.25):
    rng = np.random.default_rng(seed)
    grid = rng.random((nx, ny)) < density
    grid[0, 0] = grid[nx - 1, ny - 1] = False
    return grid


def read_scen(path, limit):
    rows = []
    with open(path) as f:
        next(f)
        for line in f:
            p = line.split()
            rows.append(((int(p[4]), int(p[5])), (int(p[6]), int(p[7])), p[8]))
    return rows[:limit]


@pytest.mark.parametrize("planner", ["dijkstra", "astar", "bidirectional"])
def test_exact_planners_match_the_movingai_optimal_costs(data, planner):
    m = riskplan.Map.load(str(data / "movingai/2d/arena.map"))
    for start, goal, optimal in read_scen(data / "movingai/2d/arena.map.scen", 60):
        path, s = riskplan.plan(m, start, goal, planner=planner)
        assert s.solved and s.quality == "exact"
        # Equal within the precision the .scen file prints (half a unit of its last digit).
        decimals = len(optimal.partition(".")[2])
        assert s.cost == pytest.approx(float(optimal), abs=0.5 * 10.0**-decimals + 1e-12), \
            (start, goal)
        assert tuple(path[0][:2]) == start and tuple(path[-1][:2]) == goal


@pytest.mark.parametrize("seed", range(6))
def test_every_static_planner_against_a_dijkstra_on_a_numpy_grid(seed):
    grid = random_grid(seed)
    m = riskplan.Map.from_occupancy(grid)
    start, goal = (0, 0), (grid.shape[0] - 1, grid.shape[1] - 1)
    optimal = dijkstra_8(grid, start, goal)
    for planner in riskplan.planner_names():
        if planner == "safest":
            continue  # another objective; checked against the command line below
        _, s = riskplan.plan(m, start, goal, planner=planner, alpha=2.0)
        if optimal == math.inf:
            assert s.status == "no-path", planner
            continue
        assert s.solved, (planner, s.status, s.message)
        assert s.cost >= optimal - 1e-9, planner
        if s.quality == "exact":
            assert s.cost == pytest.approx(optimal, rel=1e-12), planner
        if s.quality == "bounded":
            assert s.cost <= s.suboptimality_bound * optimal + 1e-9, planner
        assert s.breakdown["total"] == pytest.approx(s.cost, rel=1e-12)
        # A 2-D path's distance is its length: 1 per straight and sqrt 2 per diagonal step.
        steps = np.abs(np.diff(s.path, axis=0)).sum(axis=1)
        assert s.breakdown["horizontal_meters"] == pytest.approx(
            np.sum(np.where(steps == 2, SQRT2, 1.0)), rel=1e-12)


@pytest.mark.parametrize("planner", ["dijkstra", "astar", "weighted-astar", "greedy",
                                     "bidirectional", "safest", "staged"])
@pytest.mark.parametrize("cost", ["distance", "reference"])
def test_costs_equal_the_command_line_on_a_3d_map(cli, data, planner, cost):
    path = data / "movingai/3d/Simple.3dmap"
    m = riskplan.Map.load(str(path))
    start, goal = (10, 10, 10), (60, 50, 20)
    args = ["--map", path, "--start", "10,10,10", "--goal", "60,50,20", "--planner", planner,
            "--cost", cost, "--alpha", "1.5", "--connectivity", "10"]
    _, s = riskplan.plan(m, start, goal, planner=planner, cost=cost, alpha=1.5, connectivity=10)
    assert s.solved
    assert s.cost == pytest.approx(cli_cost(cli, *args), rel=1e-5)


def test_risk_presets_and_overrides_reach_the_search(cli, data):
    path = data / "cli/small.voxmap"
    m = riskplan.Map.load(str(path))
    out, _ = run_cli(cli, "plan", "--map", path, "--start", "0,0,0", "--goal", "3,2,1")
    _, plain = riskplan.plan(m, (0, 0, 0), (3, 2, 1), risk="occupancy")
    assert plain.cost == pytest.approx(cli_cost(cli, "--map", path, "--start", "0,0,0",
                                                "--goal", "3,2,1"), rel=1e-5)
    args = ["--map", path, "--start", "0,0,0", "--goal", "3,2,1", "--cost", "reference",
            "--lambda", "50", "--p-n", "0.2", "--height-prior", "thesis"]
    _, s = riskplan.plan(m, (0, 0, 0), (3, 2, 1),
                         cost={"preset": "reference", "risk_weight": 50},
                         risk={"neighbour_risk": 0.2, "height_prior": "thesis"})
    assert s.cost == pytest.approx(cli_cost(cli, *args), rel=1e-5)


def test_map_risk_is_occupancy_plus_the_neighbourhood_term():
    # Thesis ch. 5.1.3: r = occupancy + p_n * (sum of the 6 face neighbours' occupancy); cells
    # beyond the map contribute nothing (the ground is not occupied here).
    rng = np.random.default_rng(1)
    occ = rng.random((6, 5, 4)) * 0.4
    m = riskplan.Map.from_occupancy(occ)
    padded = np.pad(occ, 1)
    neighbours = sum(np.roll(padded, shift, axis)[1:-1, 1:-1, 1:-1]
                     for axis in range(3) for shift in (1, -1))
    np.testing.assert_allclose(m.risk({"neighbour_risk": 0.2}), occ + 0.2 * neighbours,
                               rtol=0, atol=1e-6)
    np.testing.assert_allclose(m.risk(), occ, rtol=0, atol=1e-7)


def test_a_risk_array_is_the_cells_risk():
    rng = np.random.default_rng(4)
    risk = rng.random((12, 9, 3)) * 0.3
    m = riskplan.Map.from_risk(risk, resolution=0.5)
    np.testing.assert_allclose(m.risk(), risk.astype(np.float32))
    _, s = riskplan.plan(m, (0, 0, 0), (11, 8, 2), cost={"risk_weight": 10})
    # R_E is the sum of the entered cells' risks (eq. 3.12): the start's is not counted.
    entered = [risk[tuple(c)] for c in s.path[1:]]
    assert s.breakdown["expected_failures"] == pytest.approx(sum(entered), rel=1e-5)
    with pytest.raises(ValueError, match="risk is fixed"):
        riskplan.plan(m, (0, 0, 0), (1, 1, 0), risk={"neighbour_risk": 0.1})


def test_metres_and_cells_give_the_same_plan():
    grid = random_grid(11)
    m = riskplan.Map.from_occupancy(grid, resolution=0.25, origin=(10.0, -5.0, 2.0))
    cells, s1 = riskplan.plan(m, (0, 0), (29, 23))
    a, b = m.center((0, 0, 0)), m.center((29, 23, 0))
    _, s2 = riskplan.plan(m, a, b, units="m")
    assert s2.cost == s1.cost
    np.testing.assert_array_equal(s2.path, cells)
    np.testing.assert_allclose(s2.path_m[0], a)
    assert m.cell_of(a) == (0, 0, 0)


def test_bad_map_file_raises_the_command_lines_message(cli, data):
    for bad in ["cli/short_row.map", "cli/truncated.map", "cli/bad_character.map",
                "maps/truncated.bt"]:
        path = str(data / bad)
        expected = cli_error(cli, "plan", "--map", path, "--start", "0,0", "--goal", "1,1")
        with pytest.raises(ValueError) as e:
            riskplan.Map.load(path)
        assert str(e.value) == expected


def test_out_of_range_start_raises_the_command_lines_message(cli, data):
    path = str(data / "movingai/2d/arena.map")
    m = riskplan.Map.load(path)
    for start in ["500,3", "3,-1"]:
        expected = cli_error(cli, "plan", "--map", path, "--start", start, "--goal", "12,1",
                             expect=1)
        with pytest.raises(ValueError) as e:
            riskplan.plan(m, [int(v) for v in start.split(",")], (12, 1))
        assert str(e.value) == expected
    expected = cli_error(cli, "plan", "--map", str(data / "movingai/3d/Simple.3dmap"),
                         "--start", "10,10,900", "--goal", "60,50,20", expect=1)
    m3 = riskplan.Map.load(str(data / "movingai/3d/Simple.3dmap"))
    with pytest.raises(ValueError) as e:
        riskplan.plan(m3, (10, 10, 900), (60, 50, 20))
    assert str(e.value) == expected


def test_nan_raises_the_command_lines_message(cli, data):
    path = str(data / "movingai/2d/arena.map")
    m = riskplan.Map.load(path)
    # The CLI names the flag first ("--lambda: risk_weight = nan ...").
    expected = cli_error(cli, "plan", "--map", path, "--start", "1,12", "--goal", "12,1",
                         "--lambda", "nan")
    with pytest.raises(ValueError) as e:
        riskplan.plan(m, (1, 12), (12, 1), cost={"risk_weight": float("nan")})
    assert expected == "--lambda: " + str(e.value)
    with pytest.raises(ValueError, match=r"occupancy\[2, 1\] = nan is not a probability"):
        grid = np.zeros((4, 3))
        grid[2, 1] = np.nan
        riskplan.Map.from_occupancy(grid)
    with pytest.raises(ValueError, match="start nan,1,0 is not finite"):
        riskplan.plan(m, (float("nan"), 1.0), (12, 1))


def test_unknown_planner_lists_the_command_lines_names(cli, data):
    path = str(data / "movingai/2d/arena.map")
    expected = cli_error(cli, "plan", "--map", path, "--start", "1,12", "--goal", "12,1",
                         "--planner", "fastest", expect=105)
    with pytest.raises(ValueError) as e:
        riskplan.plan(riskplan.Map.load(path), (1, 12), (12, 1), planner="fastest")
    assert expected == "--planner: " + str(e.value)


def test_the_search_releases_the_gil():
    # A search of a few hundred milliseconds in a thread; the main thread counts the moments it
    # ran Python code while the search was inside C++. With the GIL held it could run none.
    grid = np.zeros((700, 700))
    m = riskplan.Map.from_occupancy(grid)
    window = {}

    def search():
        window["start"] = time.perf_counter()
        riskplan.plan(m, (0, 0), (699, 699), planner="dijkstra")
        window["end"] = time.perf_counter()

    t = threading.Thread(target=search)
    ticks = []
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    t.join()
    inside = [x for x in ticks if window["start"] < x < window["end"]]
    assert window["end"] - window["start"] > 0.02, "the search was too short to tell"
    assert len(inside) >= 3
